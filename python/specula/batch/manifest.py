"""The batch manifest: one JSON object per line, one frame each. Blank lines and lines starting
with '#' are skipped.

    {"scene": "models/duck.glb", "out": "duck.png", "width": 640, "height": 480, "camera": 0}
    {"scene": "sphere:20000", "model": "phong", "n": 64, "cosn": "exact", "ssaa": 2}

Keys: scene (required: a glTF file, relative to the manifest's folder, or a built-in scene name:
default, large, sphere:N[:L]); out (a .png name inside --out; default frame_LLLLL.png, L the line
number); width, height (default 1280 x 720); camera (-1: the first); scene_index (glTF scene, -1:
the file's own); model ("phong", "blinn"); cosn (a method, "exact", "auto"); tolerance; n (every
material's exponent); ssaa (1, 2, 4); exposure; threads (render threads of this frame; default:
the worker's share of its machine, see run.py). The image is 8-bit sRGB RGB, as `specula render`
writes a PNG.

A file scene is shipped with the files its buffers and images name (relative URIs), so workers
need no shared filesystem.
"""
import dataclasses
import hashlib
import json
import os
import re

_BUILTIN = re.compile(r"^(default|large|sphere:\d+(:\d+)?)$")
# Render options and their defaults (those of specula.render); `threads` is not one of them: the
# bytes do not depend on it, so it is not part of a frame's key.
RENDER_DEFAULTS = {"width": 1280, "height": 720, "camera": -1, "model": None, "cosn": "auto",
                   "tolerance": 1.0, "n": None, "ssaa": 1, "exposure": 1.0}
_KEYS = set(RENDER_DEFAULTS) | {"scene", "out", "scene_index", "threads"}


class ManifestError(ValueError):
    """A manifest line that cannot be a frame (bad JSON, unknown key, unreadable scene file)."""


@dataclasses.dataclass
class Frame:
    line: int                 # 1-based line number in the manifest
    out: str                  # file name inside the output folder
    scene: str                # built-in name, or the file's path as the manifest gives it
    scene_path: str | None    # the file's full path; None for a built-in scene
    scene_index: int
    options: dict             # RENDER_DEFAULTS, overridden by the line
    threads: int | None       # render threads; None: the worker's rule


def parse_line(text, line, folder):
    """The Frame of manifest line `line`; raises ManifestError naming the problem."""
    try:
        entry = json.loads(text)
    except json.JSONDecodeError as e:
        raise ManifestError(f"not JSON: {e}") from None
    if not isinstance(entry, dict):
        raise ManifestError("not a JSON object")
    unknown = sorted(set(entry) - _KEYS)
    if unknown:
        raise ManifestError(f"unknown key(s) {', '.join(unknown)} "
                            f"(known: {', '.join(sorted(_KEYS))})")
    scene = entry.get("scene")
    if not isinstance(scene, str) or not scene:
        raise ManifestError("'scene' must name a glTF file or a built-in scene")
    out = entry.get("out", f"frame_{line:05d}.png")
    if (not isinstance(out, str) or not out.endswith(".png") or os.path.isabs(out)
            or ".." in out.replace("\\", "/").split("/")):
        raise ManifestError("'out' must be a relative .png name inside --out")
    options = dict(RENDER_DEFAULTS)
    options.update({k: entry[k] for k in RENDER_DEFAULTS if k in entry})
    builtin = _BUILTIN.match(scene) is not None
    return Frame(line=line, out=out, scene=scene,
                 scene_path=None if builtin else os.path.join(folder, scene),
                 scene_index=int(entry.get("scene_index", -1)), options=options,
                 threads=entry.get("threads"))


def read_manifest(path):
    """(frames, errors): the frames of a manifest and a ManifestError for each bad line."""
    folder = os.path.dirname(os.path.abspath(path))
    frames, errors, outs = [], [], {}
    with open(path, encoding="utf-8") as f:
        for line, text in enumerate(f, start=1):
            if not text.strip() or text.lstrip().startswith("#"):
                continue
            try:
                frame = parse_line(text, line, folder)
                if frame.out in outs:
                    raise ManifestError(f"'out' {frame.out} is already line "
                                        f"{outs[frame.out]}'s")
                outs[frame.out] = line
                frames.append(frame)
            except ManifestError as e:
                errors.append((line, e))
    return frames, errors


def _relative_uris(main_bytes):
    """The relative URIs a .gltf's buffers and images name (none for a .glb's binary header)."""
    if main_bytes[:4] == b"glTF":
        try:
            length = int.from_bytes(main_bytes[12:16], "little")
            document = json.loads(main_bytes[20:20 + length])
        except ValueError:
            return []
    else:
        try:
            document = json.loads(main_bytes)
        except ValueError:
            return []  # the worker's load_gltf names the problem
    uris = [item.get("uri") for key in ("buffers", "images") for item in document.get(key, [])
            if isinstance(item, dict)]
    return sorted({u for u in uris if isinstance(u, str) and u and ":" not in u.split("/")[0]})


def scene_payload(path):
    """(content hash, payload) of a glTF file: its bytes and those of the files it names,
    relative to its folder. A missing or unreadable file raises ManifestError."""
    from urllib.parse import unquote
    try:
        with open(path, "rb") as f:
            main = f.read()
    except OSError as e:
        raise ManifestError(f"{path}: {e.strerror}") from None
    folder = os.path.dirname(path)
    files = {}
    for uri in _relative_uris(main):
        name = unquote(uri)
        try:
            with open(os.path.join(folder, name), "rb") as f:
                files[name] = f.read()
        except OSError:
            pass  # the worker's load_gltf reports the missing buffer or image by name
    digest = hashlib.sha256(main)
    for name in sorted(files):
        digest.update(b"\0" + name.encode() + b"\0" + hashlib.sha256(files[name]).digest())
    payload = {"name": os.path.basename(path), "main": main, "files": files}
    return digest.hexdigest(), payload


def frame_key(scene_hash, frame, version, lane_path):
    """The hash stored beside a finished frame: scene content, options, specula version and the
    lane path (specula.lane_path()) of the worker that rendered it."""
    canonical = json.dumps({"scene": scene_hash, "scene_index": frame.scene_index,
                            "options": frame.options, "version": version, "lanes": lane_path,
                            "format": "png-rgb8"},
                           sort_keys=True)
    return hashlib.sha256(canonical.encode()).hexdigest()

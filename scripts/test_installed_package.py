#!/usr/bin/env python3
"""Installs a specula build into a temporary prefix and uses it as an embedder would:

  1. cmake --install BUILD --prefix PREFIX
  2. builds examples/ against PREFIX with find_package(specula), once on the shared and once on
     the static library, and runs both programs of each
  3. compiles the README's embedding example (between <!-- embed-example:begin/end -->) with the
     flags `pkg-config --cflags --libs specula` gives, and runs it
  4. checks that a program defining GLM_FORCE_DEPTH_ZERO_TO_ONE does not compile
  5. checks: load_gltf's image equals `specula render` of the same file, pixel for pixel; each
     program's image is the same on the shared and the static library; the README example runs.

Usage: test_installed_package.py BUILD_DIR SPECULA_CLI   (exit 0 on success; stdlib only)
"""
import base64
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(*args, env=None, cwd=None):
    print("+", " ".join(args), flush=True)
    subprocess.run(args, check=True, env=env, cwd=cwd)


def read_ppm(path):
    """(width, height, RGB bytes) of a binary PPM as examples/ppm.h writes it."""
    with open(path, "rb") as f:
        data = f.read()
    magic, width, height, maxval, pixels = data.split(maxsplit=4)
    assert magic == b"P6" and maxval == b"255", path
    return int(width), int(height), pixels


def read_png_rgb(path):
    """(width, height, RGB bytes) of an 8-bit RGB or RGBA PNG (non-interlaced), decoded here."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, (path, depth, colour)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    channels = 4 if colour == 6 else 3
    raw = zlib.decompress(idat)
    stride = width * channels
    out, prev = bytearray(), bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        for x in range(width):
            out += line[x * channels:x * channels + 3]
    return width, height, bytes(out)


def write_sphere_on_floor(path):
    """A small glTF built here: a smooth UV sphere (24 x 12) above a floor quad, a point light and a
    camera, buffers as a data URI (the test needs no model folder)."""
    positions, normals, indices = [], [], []
    segments, rings = 24, 12
    for r in range(rings + 1):
        for s in range(segments + 1):
            theta, phi = math.pi * r / rings, 2 * math.pi * s / segments
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
            positions.append((n[0], n[1] + 1.0, n[2]))
            normals.append(n)
    for r in range(rings):
        for s in range(segments):
            a = r * (segments + 1) + s
            b = a + segments + 1
            indices += [a, a + 1, b, a + 1, b + 1, b]
    base = len(positions)
    for x, z in [(-3, -3), (3, -3), (3, 3), (-3, 3)]:
        positions.append((x, 0.0, z))
        normals.append((0.0, 1.0, 0.0))
    indices += [base, base + 3, base + 2, base, base + 2, base + 1]
    pos = b"".join(struct.pack("<3f", *p) for p in positions)
    nrm = b"".join(struct.pack("<3f", *n) for n in normals)
    idx = b"".join(struct.pack("<I", i) for i in indices)
    data = pos + nrm + idx
    gltf = {
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "point", "color": [1, 0.95, 0.9], "intensity": 60}]}},
        "scene": 0, "scenes": [{"nodes": [0, 1, 2]}],
        "nodes": [{"mesh": 0},
                  {"camera": 0, "translation": [0, 2.2, 6], "rotation": [-0.17364818, 0, 0, 0.98480775]},
                  {"translation": [3, 5, 4], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2,
                                    "material": 0}]}],
        "materials": [{"name": "glossy red", "pbrMetallicRoughness": {
            "baseColorFactor": [0.8, 0.1, 0.1, 1], "metallicFactor": 0.0, "roughnessFactor": 0.35}}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(nrm), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos) + len(nrm), "byteLength": len(idx),
                         "target": 34963}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
             "min": [min(p[i] for p in positions) for i in range(3)],
             "max": [max(p[i] for p in positions) for i in range(3)]},
            {"bufferView": 1, "componentType": 5126, "count": len(normals), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": len(indices), "type": "SCALAR"}],
    }
    with open(path, "w") as f:
        json.dump(gltf, f)


def readme_example():
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    begin, end = "<!-- embed-example:begin -->", "<!-- embed-example:end -->"
    block = text[text.index(begin) + len(begin):text.index(end)]
    code = block[block.index("```cpp") + len("```cpp"):block.rindex("```")]
    return code


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    build, cli = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    with tempfile.TemporaryDirectory(prefix="specula-install-") as tmp:
        prefix = os.path.join(tmp, "prefix")
        run("cmake", "--install", build, "--prefix", prefix)
        scene_file = os.path.join(tmp, "sphere_on_floor.gltf")
        write_sphere_on_floor(scene_file)
        width, height = 480, 320
        images = {}
        for kind in ("shared", "static"):
            out = os.path.join(tmp, "examples-" + kind)
            run("cmake", "-S", os.path.join(ROOT, "examples"), "-B", out, "-G", "Ninja",
                "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_PREFIX_PATH=" + prefix,
                "-DSPECULA_EXAMPLES_STATIC=" + ("ON" if kind == "static" else "OFF"))
            run("cmake", "--build", out)
            run(os.path.join(out, "scene_in_code"), os.path.join(tmp, "code-" + kind + ".ppm"))
            run(os.path.join(out, "load_gltf"), scene_file, os.path.join(tmp, "gltf-" + kind + ".ppm"),
                str(width), str(height))
            images[kind] = (read_ppm(os.path.join(tmp, "code-" + kind + ".ppm")),
                            read_ppm(os.path.join(tmp, "gltf-" + kind + ".ppm")))
        failures = []
        if images["shared"] != images["static"]:
            failures.append("the examples' images differ between the shared and the static library")
        cli_png = os.path.join(tmp, "cli.png")
        run(cli, "render", scene_file, "-o", cli_png, "--width", str(width), "--height", str(height))
        if read_png_rgb(cli_png) != images["shared"][1]:
            failures.append("load_gltf's image differs from `specula render` of the same file")
        code_w, code_h, code_rgb = images["shared"][0]
        if (code_w, code_h) != (640, 480) or max(code_rgb) < 128:
            failures.append("scene_in_code's image is not a lit 640x480 picture")

        snippet = os.path.join(tmp, "readme_example.cpp")
        with open(snippet, "w") as f:
            f.write(readme_example())
        env = dict(os.environ, PKG_CONFIG_PATH=os.path.join(prefix, "lib", "pkgconfig"))
        flags = subprocess.run(["pkg-config", "--cflags", "--libs", "specula"], env=env, check=True,
                               capture_output=True, text=True).stdout.split()
        exe = os.path.join(tmp, "readme_example")
        run("c++", "-std=c++20", "-Wall", "-Wextra", "-Werror", snippet, "-o", exe, *flags,
            "-Wl,-rpath," + os.path.join(prefix, "lib"))
        run(exe, cwd=tmp)
        readme_w, readme_h, readme_rgb = read_ppm(os.path.join(tmp, "default.ppm"))
        if (readme_w, readme_h) != (1280, 720) or max(readme_rgb) < 128:
            failures.append("the README example did not write a lit 1280x720 default.ppm")
        # A GLM setting that would change a type's layout or the clip conventions is refused.
        probe = os.path.join(tmp, "glm_force.cpp")
        with open(probe, "w") as f:
            f.write("#include <specula/specula.h>\n")
        refused = subprocess.run(["c++", "-std=c++20", "-fsyntax-only", "-DGLM_FORCE_DEPTH_ZERO_TO_ONE",
                                  probe, *[x for x in flags if x.startswith("-I")]],
                                 capture_output=True, text=True)
        if refused.returncode == 0 or "GLM_FORCE_DEPTH_ZERO_TO_ONE" not in refused.stderr:
            failures.append("a program defining GLM_FORCE_DEPTH_ZERO_TO_ONE compiled against specula")
        for f in failures:
            print("FAILED:", f)
        if failures:
            return 1
        print("installed package: examples (shared and static) and the README example pass")
        return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

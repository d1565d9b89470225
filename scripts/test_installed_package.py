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
        scene_file = os.path.join(ROOT, "examples", "data", "sphere_on_floor.gltf")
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

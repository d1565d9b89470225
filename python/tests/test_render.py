"""specula.render: the same pixels as the C++ renderer behind `specula render`, into an array
that owns its memory, with the library's errors raised as specula.Error."""
import threading
import time

import numpy as np
import pytest

import specula
from conftest import cli_render


@pytest.mark.parametrize("options, cli_options", [
    (dict(), []),
    (dict(ssaa=2, model="phong", n=64.0, cosn="exact"),
     ["--ssaa", "2", "--model", "phong", "--shininess", "64", "--cosn", "exact"]),
    (dict(cosn="schlick", tolerance=0.5, exposure=1.5),
     ["--cosn", "schlick", "--tolerance", "0.5", "--exposure", "1.5"]),
])
def test_builtin_scene_equals_cli_render(cli, tmp_path, options, cli_options):
    image = specula.render(specula.builtin_scene("default"), width=320, height=180, threads=2,
                           **options)
    expected = cli_render(cli, tmp_path, "default", "--width", "320", "--height", "180",
                          "--threads", "2", *cli_options)
    assert image.shape == (180, 320, 4) and image.dtype == np.uint8
    assert np.array_equal(image[:, :, :3], expected)
    assert (image[:, :, 3] == 255).all()  # the opaque black background


def test_gltf_file_and_bytes_equal_cli_render(cli, models, tmp_path):
    path = models / "Duck" / "glTF" / "Duck.gltf"
    from_file = specula.load_gltf(path)
    from_bytes = specula.load_gltf(path.read_bytes(), name="Duck.gltf", base_folder=path.parent)
    assert from_file.triangles == from_bytes.triangles > 0
    a = specula.render(from_file, width=200, height=150)
    b = specula.render(from_bytes, width=200, height=150)
    assert np.array_equal(a, b)
    expected = cli_render(cli, tmp_path, path, "--width", "200", "--height", "150")
    assert np.array_equal(a[:, :, :3], expected)


def test_image_array_owns_its_memory():
    image = specula.render(specula.builtin_scene("sphere:200"), width=64, height=48)
    assert image.base is None and image.flags.owndata
    assert image.flags.c_contiguous and image.flags.writeable
    linear = specula.render(specula.builtin_scene("sphere:200"), width=64, height=48, linear=True)
    assert linear.base is None and linear.flags.owndata and linear.dtype == np.float32
    assert linear.shape == (48, 64, 4)


def test_linear_image_encodes_to_the_srgb_image():
    scene = specula.builtin_scene("default")
    srgb = specula.render(scene, width=160, height=90).astype(np.int32)
    linear = specula.render(scene, width=160, height=90, linear=True).astype(np.float64)
    c = np.clip(linear[:, :, :3], 0.0, 1.0)
    encoded = np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055) * 255
    assert np.abs(np.rint(encoded) - srgb[:, :, :3]).max() <= 1
    assert linear[:, :, :3].max() > 0.5  # something lit was drawn


def test_bytes_do_not_depend_on_threads_or_reuse():
    scene = specula.builtin_scene("default")
    renderer = specula.Renderer(threads=1)
    first = renderer.render(scene, width=160, height=90)
    again = renderer.render(scene, width=160, height=90)
    two = specula.render(scene, width=160, height=90, threads=2)
    assert np.array_equal(first, again) and np.array_equal(first, two)
    report = renderer.last_report
    assert report["threads"] == 1 and report["triangles_in"] == scene.triangles
    assert [m["material"] for m in report["materials"]] == scene.materials


def test_library_errors_carry_its_message():
    scene = specula.builtin_scene("default")
    with pytest.raises(specula.Error, match="width 20000 is outside 1..16384"):
        specula.render(scene, width=20000)
    with pytest.raises(specula.Error, match="ssaa 3"):
        specula.render(scene, ssaa=3)
    with pytest.raises(specula.Error, match="camera 5 does not exist"):
        specula.render(scene, camera=5)
    with pytest.raises(specula.Error, match="unknown cos\\^n method 'nope'"):
        specula.render(scene, cosn="nope")
    with pytest.raises(specula.Error, match="^/no/such.gltf: "):
        specula.load_gltf("/no/such.gltf")
    with pytest.raises(specula.Error, match="^broken.glb: "):
        specula.load_gltf(b"{not json", name="broken.glb")
    with pytest.raises(specula.Error, match="sphere"):
        specula.builtin_scene("sphere:x")
    assert issubclass(specula.Error, RuntimeError)


def test_bad_arguments_raise_value_error():
    scene = specula.builtin_scene("sphere:200")
    with pytest.raises(ValueError, match="model 'lambert'"):
        specula.render(scene, model="lambert")
    with pytest.raises(ValueError, match="threads -1"):
        specula.Renderer(threads=-1)
    with pytest.raises(ValueError, match="name and base_folder go with bytes"):
        specula.load_gltf("scene.gltf", name="x")


def test_gil_is_released_while_rendering():
    scene = specula.builtin_scene("sphere:300000")
    window = {}

    def render():
        window["start"] = time.perf_counter()
        specula.render(scene, width=1920, height=1080, threads=1, ssaa=4)
        window["end"] = time.perf_counter()

    thread = threading.Thread(target=render)
    ticks = []
    thread.start()
    while thread.is_alive():
        ticks.append(time.perf_counter())
    thread.join()
    start, end = window["start"] + 0.02, window["end"] - 0.02
    assert end - start > 0.1, "the render was too short to tell"
    during = sum(1 for t in ticks if start < t < end)
    # With the GIL held through the render this loop could not run at all inside the window.
    assert during > 1000, f"only {during} iterations ran while rendering"


def test_version_is_the_library_version():
    major, minor, patch = (int(p) for p in specula.version().split("."))
    assert specula.__version__ == specula.version() and (major, minor, patch) >= (0, 1, 0)

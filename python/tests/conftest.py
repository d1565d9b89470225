"""Shared fixtures: the specula command line (to compare with) and the glTF sample models.

ctest sets SPECULA_CLI and SPECULA_MODELS_DIR; run by hand, the CLI is looked for in the build
tree the package was imported from (<build>/bin/specula beside <build>/python/specula).
"""
import os
import pathlib
import subprocess

import pytest

import specula
from specula import png


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SPECULA_CLI") or str(
        pathlib.Path(specula.__file__).resolve().parents[2] / "bin" / "specula")
    if not os.path.isfile(path):
        pytest.skip(f"the specula command line is not built ({path}): build target specula_cli")
    return path


@pytest.fixture(scope="session")
def models():
    path = pathlib.Path(os.environ.get("SPECULA_MODELS_DIR") or
                        pathlib.Path(__file__).resolve().parents[3] / "shared" / "models")
    if not (path / "Box").is_dir():
        pytest.skip(f"glTF sample models not found in {path}: set SPECULA_MODELS_DIR")
    return path


def cli_render(cli, tmp_path, scene, *options):
    """The RGB image (H x W x 3 uint8) `specula render SCENE OPTIONS` writes as PNG."""
    out = tmp_path / "cli.png"
    subprocess.run([cli, "render", str(scene), "-o", str(out), *options], check=True,
                   stdout=subprocess.DEVNULL)
    return png.decode(out.read_bytes())

"""specula: a CPU software rasterizer with Phong/Blinn shading in SIMD lanes and a library of
fast cos^n approximations, over its public C++ API (the extension specula._core).

    import specula
    scene = specula.builtin_scene("default")          # or specula.load_gltf("model.glb")
    image = specula.render(scene, width=640, height=360)   # H x W x 4 uint8, sRGB
    specula.cosn.eval("schlick", xs, 64.0)             # cos^n on arrays

Errors from the library raise specula.Error (a RuntimeError) with its message.
"""
from ._core import (Error, Renderer, Scene, builtin_scene, builtin_scene_names, lane_path,
                    load_gltf, render, version)
from . import cosn

__version__ = version()
__all__ = ["Error", "Renderer", "Scene", "builtin_scene", "builtin_scene_names", "lane_path",
           "load_gltf", "render", "version", "cosn"]

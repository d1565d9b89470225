// The SCENE argument shared by `specula render` and `specula profile`: a built-in scene name
// (default, large, sphere:N[:LIGHTS]) or a glTF file (.gltf / .glb).
#pragma once

#include <string>

#include "scene/scene.h"

namespace specula::cli {

// Loads `argument`; `scene_index` selects a scene inside a glTF file (-1: the file's own).
// glTF warnings go to stderr; `strict` makes a violation of the glTF specification an error.
// Throws Failure naming the file or value and the problem.
Scene load_scene_argument(const std::string& argument, int scene_index, bool strict = false);

}  // namespace specula::cli

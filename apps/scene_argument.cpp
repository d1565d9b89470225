#include "apps/scene_argument.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "apps/command.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_import.h"
#include "scene/scene_load_error.h"

namespace specula::cli {

Scene load_scene_argument(const std::string& argument, int scene_index, bool strict) {
  if (is_builtin_scene_name(argument)) {
    if (scene_index != -1)
      throw Failure("--scene selects a scene inside a glTF file; built-in scene '" + argument +
                    "' has only one");
    try {
      return make_builtin_scene(argument);
    } catch (const std::invalid_argument& e) {
      throw Failure(e.what());
    }
  }
  GltfImportOptions gltf;
  gltf.scene = scene_index;
  gltf.strict = strict;
  std::vector<std::string> warnings;
  try {
    Scene scene = import_gltf(argument, gltf, warnings);
    for (const std::string& w : warnings) std::fprintf(stderr, "specula: warning: %s\n", w.c_str());
    return scene;
  } catch (const SceneLoadError& e) {
    throw Failure(std::string(e.what()) + " (" + builtin_scene_help() + ")");
  }
}

}  // namespace specula::cli

// The public scene entry points (include/specula/scene.h): the importer and the built-in scenes,
// with their exceptions turned into error values.
#include <new>
#include <stdexcept>

#include "scene/builtin_scenes.h"
#include "scene/gltf_import.h"
#include "specula/scene.h"

namespace specula {
namespace {

// import(warnings) -> Scene, with every exception an error value whose message starts with `file`.
template <class Import>
Result<LoadedScene> loaded_or_error(const std::filesystem::path& file, Import&& import) {
  try {
    LoadedScene loaded;
    loaded.scene = import(loaded.warnings);
    return loaded;
  } catch (const SceneLoadError& e) {
    return Error{e.what()};
  } catch (const std::bad_alloc&) {
    return Error{file.string() + ": out of memory"};
  } catch (const std::exception& e) {
    return Error{file.string() + ": " + e.what()};
  }
}

GltfImportOptions import_options(const GltfLoadOptions& options) {
  GltfImportOptions o;
  o.scene = options.scene;
  o.strict = options.strict;
  return o;
}

}  // namespace

Result<LoadedScene> load_gltf(const std::filesystem::path& file, const GltfLoadOptions& options) {
  return loaded_or_error(file, [&](std::vector<std::string>& warnings) {
    return import_gltf(file, import_options(options), warnings);
  });
}

Result<LoadedScene> load_gltf(std::span<const std::byte> bytes, std::string_view name,
                              const std::filesystem::path& base_folder,
                              const GltfLoadOptions& options) {
  const std::filesystem::path file(name);
  const std::span<const unsigned char> data(reinterpret_cast<const unsigned char*>(bytes.data()),
                                            bytes.size());
  return loaded_or_error(file, [&](std::vector<std::string>& warnings) {
    return import_gltf(data, file, base_folder, import_options(options), warnings);
  });
}

Result<Scene> builtin_scene(std::string_view name) {
  try {
    return make_builtin_scene(name);
  } catch (const std::invalid_argument& e) {
    return Error{e.what()};
  } catch (const std::bad_alloc&) {
    return Error{"built-in scene '" + std::string(name) + "': out of memory"};
  }
}

std::vector<std::string> builtin_scene_names() { return {"default", "large", "sphere:N[:L]"}; }

}  // namespace specula

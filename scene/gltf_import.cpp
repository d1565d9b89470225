// The glTF importer's entry point (contract in gltf_import.h): reads the file (gltf_file.h),
// refuses extensions it cannot honour (glTF 2.0 §3.12: a file may not be drawn without every
// entry of extensionsRequired), picks the scene to draw (§3.5.1: `scene`, else scene 0, else
// every root node), walks its nodes (gltf_nodes.h), checks the world bounds against
// kMaxCoordinate and lights the result (gltf_lights.h). The warnings of the stages are appended
// in a fixed order: tinygltf's, the specification's rules (gltf_validation.h; refused under
// GltfImportOptions::strict), "the file defines no scene", primitives without POSITION, point
// and line primitives, BLEND, textures, the default light rig.
//
// Errors: an unsupported required extension, a scene index out of range (given or the file's
// default), and world coordinates beyond kMaxCoordinate throw SceneLoadError, as does every
// stage (see each stage's header). Sources: The Khronos Group, "glTF 2.0 Specification", 2021
// (https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html); "KHR_lights_punctual".
#include "scene/gltf_import.h"

#include "scene/gltf_file.h"
#include "scene/gltf_import_context.h"
#include "scene/gltf_lights.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_nodes.h"
#include "scene/gltf_primitives.h"
#include "scene/gltf_validation.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace specula {
namespace {

using gltf::GltfSource;

// The extensions in extensionsRequired we honour.
const char* const kSupportedRequired[] = {"KHR_lights_punctual", "KHR_texture_transform"};

// The glTF scene to draw, or -1 when the file has none.
int choose_scene(const GltfSource& source, const GltfImportOptions& options) {
  const int count = int(source.model.scenes.size());
  if (options.scene >= 0) {
    if (options.scene >= count)
      source.fail("scene " + std::to_string(options.scene) + " does not exist (the file has " +
                  std::to_string(count) + " scene" + (count == 1 ? "" : "s") + ")");
    return options.scene;
  }
  if (options.scene != -1)
    source.fail("scene index " + std::to_string(options.scene) + " is negative");
  if (source.model.defaultScene >= count)
    source.fail("the file's default scene " + std::to_string(source.model.defaultScene) +
                " does not exist (the file has " + std::to_string(count) + " scenes)");
  if (source.model.defaultScene >= 0) return source.model.defaultScene;
  return count > 0 ? 0 : -1;
}

// Every node that no node lists as a child, in index order.
std::vector<int> root_nodes(const tinygltf::Model& model) {
  std::vector<bool> is_child(model.nodes.size(), false);
  for (const tinygltf::Node& n : model.nodes)
    for (int c : n.children)
      if (c >= 0 && size_t(c) < is_child.size()) is_child[size_t(c)] = true;
  std::vector<int> roots;
  for (size_t i = 0; i < model.nodes.size(); ++i)
    if (!is_child[i]) roots.push_back(int(i));
  return roots;
}

Scene import_model(const GltfSource& source, const GltfImportOptions& options,
                   std::vector<std::string>& warnings) {
  for (const std::string& ext : source.model.extensionsRequired) {
    if (std::find(std::begin(kSupportedRequired), std::end(kSupportedRequired), ext) ==
        std::end(kSupportedRequired))
      source.fail("requires the unsupported extension " + ext);
  }
  const std::vector<std::string> violations = gltf::specification_violations(source);
  if (options.strict && !violations.empty()) source.fail(violations.front() + " (strict loading)");
  warnings.insert(warnings.end(), violations.begin(), violations.end());
  Scene scene;
  gltf::GltfTextures textures(source, scene.textures);
  gltf::GltfMaterials materials(source, scene.materials, textures);
  gltf::GltfPrimitives primitives(source, materials, scene.meshes, warnings);
  const int scene_index = choose_scene(source, options);
  if (scene_index >= 0) {
    gltf::walk_nodes(source, source.model.scenes[size_t(scene_index)].nodes, primitives, scene);
  } else {
    const std::vector<int> roots = root_nodes(source.model);
    if (!roots.empty()) warnings.push_back("the file defines no scene: drawing all root nodes");
    gltf::walk_nodes(source, roots, primitives, scene);
  }
  primitives.add_warnings(warnings);
  materials.add_warnings(warnings);

  const Bounds bounds = world_bounds(scene);
  if (!bounds.empty()) {
    double largest = 0.0;
    for (int i = 0; i < 3; ++i)
      largest = std::max({largest, std::abs(double(bounds.min[i])), std::abs(double(bounds.max[i]))});
    if (!(largest <= gltf::kMaxCoordinate))
      source.fail("world coordinates reach " + std::to_string(largest) + ", beyond the supported " +
                  std::to_string(gltf::kMaxCoordinate));
  }
  if (scene.lights.empty()) {
    gltf::add_default_light_rig(scene);
    warnings.push_back("the file has no lights: added the default light rig (3 directional lights)");
  } else {
    scene.exposure = gltf::balanced_exposure(scene);
  }
  return scene;
}

}  // namespace

Scene import_gltf(const std::filesystem::path& file, const GltfImportOptions& options,
                  std::vector<std::string>& warnings) {
  const tinygltf::Model model = gltf::read_gltf_file(file, warnings);
  return import_model(GltfSource{file, model}, options, warnings);
}

Scene import_gltf(std::span<const unsigned char> bytes, const std::filesystem::path& name,
                  const std::filesystem::path& base_folder, const GltfImportOptions& options,
                  std::vector<std::string>& warnings) {
  const tinygltf::Model model = gltf::parse_gltf_bytes(name, bytes, base_folder, warnings);
  return import_model(GltfSource{name, model}, options, warnings);
}

}  // namespace specula

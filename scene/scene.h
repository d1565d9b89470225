// The scene model is the public one (include/specula/scene.h: meshes, instances, materials,
// lights, cameras, textures); filled by the glTF importer (scene/gltf_import.h), the built-in
// scenes (scene/builtin_scenes.h) or an embedder, and walked by renderer/. Here: what the
// library computes from a scene.
#pragma once

#include <glm/glm.hpp>

#include "specula/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace specula {

// World-space axis-aligned bounds of all instances (min > max when the scene is empty).
struct Bounds {
  glm::vec3 min{1e30f}, max{-1e30f};
  bool empty() const { return min.x > max.x; }
};
Bounds world_bounds(const Scene& scene);

// Triangle count over all instances.
uint64_t triangle_count(const Scene& scene);

}  // namespace specula

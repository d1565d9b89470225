// The scene model: what the renderer needs to draw a Phong/Blinn image, and nothing more.
// Filled by the glTF importer (scene/gltf_import.h) or by the built-in scenes
// (scene/builtin_scenes.h); walked only by raster/pipeline.cpp.
//
// Conventions: right-handed world space, metres, +Y up (glTF). Colours are linear RGB.
#pragma once

#include <glm/glm.hpp>

#include "shading/light.h"
#include "shading/material.h"

#include <cstdint>
#include <string>
#include <vector>

namespace specula {

// One triangle list with per-vertex attributes. `normals` always has one entry per position
// (importers compute flat normals when a file has none); `colors` and `uvs` are empty or have one
// entry per position.
struct Mesh {
  std::vector<glm::vec3> positions;  // object space
  std::vector<glm::vec3> normals;    // object space, not necessarily unit length
  std::vector<glm::vec4> colors;     // linear RGBA vertex colour (glTF COLOR_0), multiplies kd and ka
  std::vector<glm::vec2> uvs;        // TEXCOORD_0, glTF convention (origin top-left)
  std::vector<uint32_t> indices;     // 3 per triangle, counter-clockwise front faces
  uint32_t material = 0;             // index into Scene::materials
};

// A mesh placed in the world.
struct Instance {
  uint32_t mesh = 0;             // index into Scene::meshes
  glm::mat4 world{1.0f};         // object to world; normals use its inverse-transpose
};

struct Camera {
  enum class Type : uint8_t { perspective, orthographic };
  std::string name;
  Type type = Type::perspective;
  glm::mat4 world{1.0f};  // camera to world; the camera looks down its -Z with +Y up
  float yfov = 0.8f;      // radians, perspective
  float aspect = 0.0f;    // width/height; 0: use the image's
  float znear = 0.1f;
  float zfar = 0.0f;      // 0: infinite far plane (perspective only)
  float xmag = 1.0f, ymag = 1.0f;  // orthographic half extents
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Instance> instances;
  std::vector<Light> lights;
  std::vector<Camera> cameras;  // may be empty: the renderer frames the bounding sphere
  glm::vec3 ambient{0.05f};     // Ia, linear RGB
  float exposure = 1.0f;        // multiplies every light's contribution (not ambient or emissive)
};

// World-space axis-aligned bounds of all instances (min > max when the scene is empty).
struct Bounds {
  glm::vec3 min{1e30f}, max{-1e30f};
  bool empty() const { return min.x > max.x; }
};
Bounds world_bounds(const Scene& scene);

// Triangle count over all instances.
uint64_t triangle_count(const Scene& scene);

}  // namespace specula

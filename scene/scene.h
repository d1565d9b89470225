// The scene model: what the renderer needs to draw a Phong/Blinn image, and nothing more.
// Filled by the glTF importer (scene/gltf_import.h) or by the built-in scenes
// (scene/builtin_scenes.h); walked only by raster/pipeline.cpp.
//
// Conventions: right-handed world space, metres, +Y up (glTF). Colours are linear RGB.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace specula {

enum class ShadingModel : uint8_t { phong, blinn };

enum class AlphaMode : uint8_t { opaque, mask, blend };  // blend is drawn opaque (DESIGN.md)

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

// Phong/Blinn parameters (DESIGN.md eq. 4/5). `shininess` is the exponent n of the material's own
// model: a Blinn exponent is about 4x the Phong exponent that gives the same highlight size.
struct Material {
  std::string name;
  glm::vec3 ka{0.2f};       // ambient reflectance, multiplies Scene::ambient
  glm::vec3 kd{0.8f};       // diffuse reflectance
  glm::vec3 ks{0.04f};      // specular reflectance
  float shininess = 32.0f;  // n in [0, 10000]
  ShadingModel model = ShadingModel::blinn;
  glm::vec3 emissive{0.0f};  // linear radiance added to the result
  bool double_sided = false;  // no culling; the normal flips on back faces
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha = 1.0f;          // base alpha (glTF baseColorFactor.a)
  float alpha_cutoff = 0.5f;   // for AlphaMode::mask: fragments with alpha < cutoff are discarded
};

// A mesh placed in the world.
struct Instance {
  uint32_t mesh = 0;             // index into Scene::meshes
  glm::mat4 world{1.0f};         // object to world; normals use its inverse-transpose
};

enum class LightType : uint8_t { point, directional, spot };

// KHR_lights_punctual semantics: point and spot intensity in candela (falloff 1/d^2, with the
// spec's smooth range window when range > 0), directional in lux.
struct Light {
  LightType type = LightType::point;
  glm::vec3 color{1.0f};       // linear RGB
  float intensity = 1.0f;      // candela (point, spot) or lux (directional)
  glm::vec3 position{0.0f};    // world space (point, spot)
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // world space, unit, the way the light travels (directional, spot)
  float range = 0.0f;          // 0: infinite
  float inner_cone = 0.0f;     // radians, spot only
  float outer_cone = 0.7853982f;  // radians, spot only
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

// Phong/Blinn material parameters as the scene stores them (glTF mapping: scene/gltf_import.cpp).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>

namespace specula {

enum class ShadingModel : uint8_t { phong, blinn };

enum class AlphaMode : uint8_t { opaque, mask, blend };  // blend is drawn opaque (DESIGN.md)

// Phong/Blinn parameters (DESIGN.md eq. 4/5). `shininess` is the exponent n of the material's own
// model: a Blinn exponent is about 4x the Phong exponent that gives the same highlight size.
struct Material {
  std::string name;
  glm::vec3 ka{0.2f};       // ambient reflectance, multiplies Scene::ambient
  glm::vec3 kd{0.8f};       // diffuse reflectance
  glm::vec3 ks{0.04f};      // specular reflectance
  // The part of ks that the vertex colour multiplies, like kd and ka: the shaded ks is
  // ks + ks_tinted * (colour - 1). glTF: metallic * base (COLOR_0 multiplies the base colour,
  // which a metal reflects specularly), so vertex colours show on metals too.
  glm::vec3 ks_tinted{0.0f};
  float shininess = 32.0f;  // n in [0, 10000]
  ShadingModel model = ShadingModel::blinn;
  glm::vec3 emissive{0.0f};  // linear radiance added to the result
  bool double_sided = false;  // no culling; the normal flips on back faces
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha = 1.0f;          // base alpha (glTF baseColorFactor.a)
  float alpha_cutoff = 0.5f;   // for AlphaMode::mask: fragments with alpha < cutoff are discarded
};

}  // namespace specula

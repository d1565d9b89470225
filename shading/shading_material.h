// Per-frame form of a material: what the eight-lane shader (shading/phong_blinn.h) reads for one
// draw. Built once per material per frame, after the command line's overrides.
#pragma once

#include <glm/glm.hpp>

#include "shading/cosn/cosn.h"
#include "shading/material.h"

namespace specula {

struct ShadingMaterial {
  ShadingModel model = ShadingModel::blinn;
  glm::vec3 ambient{0.0f};   // Ia * ka, linear RGB (multiplied by the vertex colour per pixel)
  glm::vec3 kd{0.8f};        // diffuse reflectance (multiplied by the vertex colour per pixel)
  glm::vec3 ks{0.04f};       // specular reflectance
  glm::vec3 ks_tinted{0.0f};  // part of ks multiplied by the vertex colour (Material::ks_tinted)
  glm::vec3 emissive{0.0f};  // added as is
  bool double_sided = false;
  cosn::Prepared cosn;       // cos^n method prepared for cosn_exponent(model, n)
  // The shader sets S = 0 without evaluating cos^n for a light whose lit lanes (of eight) all
  // have their cos^n input at or below this (shading/phong_blinn.h). Set through
  // skip_specular_at_or_below.
  float skip_specular_below = 0.0f;
};

// Lets the shader skip cos^n for inputs x <= below (in [0, 1]): the method's zero region
// cosn.zero_below (prepare_material: the same bits as evaluating), or under --cosn auto a larger
// x whose highlight tail the tolerance cannot show. Stored lowered by 2^-21 relative: the Blinn
// shader tests (N·H)^2 > below * |N|^2 |H|^2 without the division that gives x, and the margin
// covers its roundings, so no lane whose x exceeds `below` is skipped.
void skip_specular_at_or_below(ShadingMaterial& m, double below);

// Overrides from the command line / FrameOptions; unset fields keep the material's values.
struct MaterialOverrides {
  bool has_model = false;
  ShadingModel model = ShadingModel::blinn;
  bool has_shininess = false;
  float shininess = 32.0f;
};

// The exponent the material is shaded with after overrides, clamped to [0, 10000] (docs/design.md).
float effective_shininess(const Material& m, const MaterialOverrides& o);
ShadingModel effective_model(const Material& m, const MaterialOverrides& o);

// The exponent the shader's cos^n method is prepared for, given the model's exponent n: Phong
// evaluates cosn(R·V, n); Blinn evaluates cosn((N·H)^2, n/2) = (N·H)^n, which spares the square
// root of |H| per light (shading/phong_blinn.h). A method's bound (of its kind) for this exponent,
// over inputs in [0, 1], is the bound of the specular term S.
double cosn_exponent(ShadingModel model, double n);

// `ambient_light` is the scene's Ia; `method` is the cos^n method for this material.
ShadingMaterial prepare_material(const Material& m, glm::vec3 ambient_light,
                                 const MaterialOverrides& o, const cosn::Method& method);
// The same with the method already prepared for cosn_exponent(effective_model, effective n).
ShadingMaterial prepare_material(const Material& m, glm::vec3 ambient_light,
                                 const MaterialOverrides& o, const cosn::Prepared& prepared);

}  // namespace specula

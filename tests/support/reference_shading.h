// The double-precision reference of the Phong/Blinn equations (docs/design.md "The shading model"),
// written from the scene-facing Light and Material, independently of shading/phong_blinn.h and
// shading/shading_light.cpp: exact std::pow through cosn::reference, the same guards.
#pragma once

#include <glm/glm.hpp>

#include <span>

#include "shading/light.h"
#include "shading/material.h"

namespace specula::test {

struct ReferenceSurface {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  // any length; renormalised (a zero normal becomes V)
  glm::dvec3 color{1.0};             // vertex colour
};

struct ReferenceLighting {
  std::span<const Light> lights;
  glm::dvec3 ambient{0.0};  // Ia
  double exposure = 1.0;    // multiplies the lights
  glm::dvec3 eye{0.0};      // viewer position (perspective)
  bool orthographic = false;
  glm::dvec3 to_viewer{0.0, 0.0, 1.0};  // unit, for an orthographic viewer
};

// Linear RGB of one point of `material`, shaded with `model` and exponent `n` (the caller
// applies overrides).
glm::dvec3 reference_shade(const Material& material, ShadingModel model, double n,
                           const ReferenceLighting& lighting, const ReferenceSurface& surface);

// Exact linear -> sRGB encoding (IEC 61966-2-1) of a value clamped to [0, 1], as a real number
// in [0, 255] before rounding.
double srgb_encode_255(double linear);

}  // namespace specula::test

// Per-frame form of a punctual light, precomputed once from the scene's Light (shading/light.h)
// so that the eight-lane shader (shading/phong_blinn.h) does no per-pixel setup work.
//
// Units: `radiance` is the light's colour x intensity x exposure, linear RGB; for point and spot
// lights it is in candela and is divided by d^2 (metres) per pixel, for directional lights it is
// lux and used as is (KHR_lights_punctual).
#pragma once

#include <glm/glm.hpp>

#include "shading/light.h"

namespace specula {

struct ShadingLight {
  LightType type = LightType::point;
  glm::vec3 radiance{0.0f};      // IP per channel, exposure applied
  glm::vec3 position{0.0f};      // world space (point, spot)
  glm::vec3 to_light{0.0f, 0.0f, 1.0f};  // unit, towards the light (directional); -spot axis (spot)
  // KHR_lights_punctual range window clamp(1 - (d/range)^4, 0, 1): 1/range^4 in m^-4, 0 = none.
  float inv_range4 = 0.0f;
  // Spot cone: attenuation = clamp(cos_angle * cone_scale + cone_offset, 0, 1)^2 (the spec's
  // smooth cone), with cos_angle = dot(-L, spot axis).
  float cone_scale = 0.0f, cone_offset = 1.0f;
};

// `exposure` multiplies the light's contribution (docs/design.md: not ambient, not emissive).
ShadingLight prepare_light(const Light& light, float exposure);

// Largest per-channel IP this light can deliver to a point at distance >= `min_distance` metres
// (point/spot: radiance / d^2; directional: radiance). Infinite when min_distance is 0 for a
// point or spot light. Used for the cos^n tolerance bound (docs/design.md).
float max_irradiance(const ShadingLight& light, float min_distance);

}  // namespace specula

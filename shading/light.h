// Punctual lights as the scene stores them (KHR_lights_punctual units).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace specula {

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

}  // namespace specula

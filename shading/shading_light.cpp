// Light preparation for the shader. Spot cone and range window after the KHR_lights_punctual
// specification (Khronos, 2018), "Range property" and "Inner and Outer Cone Angles".
#include "shading/shading_light.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace specula {

ShadingLight prepare_light(const Light& light, float exposure) {
  ShadingLight s;
  s.type = light.type;
  s.radiance = light.color * (light.intensity * exposure);
  s.position = light.position;
  const float len = glm::length(light.direction);
  const glm::vec3 axis = len > 0.0f ? light.direction / len : glm::vec3(0.0f, 0.0f, -1.0f);
  s.to_light = -axis;
  if (light.range > 0.0f) {
    const float r2 = light.range * light.range;
    s.inv_range4 = 1.0f / (r2 * r2);
  }
  if (light.type == LightType::spot) {
    // The spec's formulation; the 0.001 floor keeps inner == outer finite.
    const float cos_outer = std::cos(light.outer_cone);
    const float cos_inner = std::cos(std::min(light.inner_cone, light.outer_cone));
    s.cone_scale = 1.0f / std::max(0.001f, cos_inner - cos_outer);
    s.cone_offset = -cos_outer * s.cone_scale;
  }
  return s;
}

float max_irradiance(const ShadingLight& light, float min_distance) {
  const float peak = std::max({light.radiance.x, light.radiance.y, light.radiance.z, 0.0f});
  if (light.type == LightType::directional) return peak;
  if (min_distance <= 0.0f) return std::numeric_limits<float>::infinity();
  return peak / (min_distance * min_distance);
}

}  // namespace specula

// Phong 1975 (eq. 2, 4), Blinn 1977 (eq. 3, 5), KHR_lights_punctual falloff, range window and
// spot cone; in double precision, for the image tests.
#include "tests/support/reference_shading.h"

#include <algorithm>
#include <cmath>

#include "shading/cosn/cosn.h"

namespace specula::test {
namespace {

// The guard of shading/phong_blinn.h: squared lengths at or below this are zero vectors.
constexpr double kGuard = 1e-20;

glm::dvec3 normalized_or_zero(glm::dvec3 v) {
  const double len2 = glm::dot(v, v);
  return len2 > kGuard ? v / std::sqrt(len2) : glm::dvec3(0.0);
}

}  // namespace

glm::dvec3 reference_shade(const Material& material, ShadingModel model, double n,
                           const ReferenceLighting& lighting, const ReferenceSurface& surface) {
  const glm::dvec3 v = lighting.orthographic ? lighting.to_viewer
                                             : normalized_or_zero(lighting.eye - surface.position);
  glm::dvec3 normal = surface.normal;
  const double n2 = glm::dot(normal, normal);
  normal = n2 > kGuard ? normal / std::sqrt(n2) : v;

  glm::dvec3 diffuse(0.0), specular(0.0);
  for (const Light& light : lighting.lights) {
    glm::dvec3 l;
    double attenuation = 1.0;
    const glm::dvec3 axis = glm::length(glm::dvec3(light.direction)) > 0.0
                                ? glm::normalize(glm::dvec3(light.direction))
                                : glm::dvec3(0.0, 0.0, -1.0);
    if (light.type == LightType::directional) {
      l = -axis;
    } else {
      const glm::dvec3 to_light = glm::dvec3(light.position) - surface.position;
      const double d2 = glm::dot(to_light, to_light);
      if (!(d2 > kGuard)) continue;  // a light at the point lights nothing
      l = to_light / std::sqrt(d2);
      attenuation = 1.0 / d2;
      if (light.range > 0.0f) {
        const double ratio = std::sqrt(d2) / light.range;
        attenuation *= std::clamp(1.0 - std::pow(ratio, 4.0), 0.0, 1.0);
      }
      if (light.type == LightType::spot) {
        const double cos_outer = std::cos(double(light.outer_cone));
        const double cos_inner = std::cos(double(std::min(light.inner_cone, light.outer_cone)));
        const double scale = 1.0 / std::max(0.001, cos_inner - cos_outer);
        const double t = std::clamp((glm::dot(-l, axis) - cos_outer) * scale, 0.0, 1.0);
        attenuation *= t * t;
      }
    }
    const double ndl = glm::dot(normal, l);
    if (!(ndl > 0.0)) continue;
    double x;
    if (model == ShadingModel::phong) {
      const glm::dvec3 r = 2.0 * ndl * normal - l;
      x = glm::dot(r, v);
    } else {
      const glm::dvec3 h = normalized_or_zero(l + v);
      x = glm::dot(normal, h);
    }
    const glm::dvec3 ip = glm::dvec3(light.color) * (double(light.intensity) * lighting.exposure);
    diffuse += ip * (attenuation * ndl);
    specular += ip * (attenuation * cosn::reference(x, n));
  }
  return surface.color * (lighting.ambient * glm::dvec3(material.ka) + glm::dvec3(material.kd) * diffuse) +
         (glm::dvec3(material.ks) + glm::dvec3(material.ks_tinted) * (surface.color - 1.0)) * specular +
         glm::dvec3(material.emissive);
}

double srgb_encode_255(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  const double e = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return 255.0 * e;
}

}  // namespace specula::test

#include "tests/support/reference_texturing.h"

#include <algorithm>
#include <cmath>

namespace specula::test {
namespace {

struct Level {
  int width, height;
  const std::vector<uint16_t>* texels;
};

double wrap(double i, double size, Sampler::Wrap mode) {
  switch (mode) {
    case Sampler::Wrap::clamp_to_edge: return std::clamp(i, 0.0, size - 1.0);
    case Sampler::Wrap::mirrored_repeat: {
      const double t = i - 2.0 * size * std::floor(i / (2.0 * size));
      return t >= size ? 2.0 * size - 1.0 - t : t;
    }
    default: return i - size * std::floor(i / size);
  }
}

glm::dvec4 texel(const Texture& t, const Level& l, double x, double y) {
  const int xi = int(wrap(x, l.width, t.sampler.wrap_s)), yi = int(wrap(y, l.height, t.sampler.wrap_t));
  const uint16_t* p = l.texels->data() + (size_t(yi) * l.width + xi) * t.channels;
  const int c = t.channels;
  const double g = p[0] / 65535.0;
  glm::dvec4 out(g, c >= 3 ? p[1] / 65535.0 : g, c >= 3 ? p[2] / 65535.0 : g, 1.0);
  if (c == 2) out.a = p[1] / 65535.0;
  if (c == 4) out.a = p[3] / 65535.0;
  return out;
}

glm::dvec4 sample_level(const Texture& t, const Level& l, glm::dvec2 uv, bool linear) {
  const double su = uv.x * l.width, sv = uv.y * l.height;
  if (!linear) return texel(t, l, std::floor(su), std::floor(sv));
  const double x = su - 0.5, y = sv - 0.5, x0 = std::floor(x), y0 = std::floor(y);
  const double fx = x - x0, fy = y - y0;
  const glm::dvec4 a = glm::mix(texel(t, l, x0, y0), texel(t, l, x0 + 1, y0), fx);
  const glm::dvec4 b = glm::mix(texel(t, l, x0, y0 + 1), texel(t, l, x0 + 1, y0 + 1), fx);
  return glm::mix(a, b, fy);
}

}  // namespace

glm::dvec4 reference_sample(const Texture& t, glm::dvec2 uv, glm::dvec2 ddx, glm::dvec2 ddy) {
  std::vector<Level> levels{{t.width, t.height, &t.texels}};
  if (t.sampler.mipmaps)
    for (const TextureLevel& l : t.mip_levels) levels.push_back({l.width, l.height, &l.texels});
  const glm::dvec2 size(t.width, t.height);
  const double rho = std::max(glm::length(ddx * size), glm::length(ddy * size));
  const double lambda = rho > 0.0 ? std::log2(rho) : -1e9;
  using Filter = Sampler::Filter;
  const bool minify = lambda > 0.0;
  const bool linear = minify ? t.sampler.min_filter == Filter::linear : t.sampler.mag_filter == Filter::linear;
  if (levels.size() == 1) return sample_level(t, levels[0], uv, linear);
  const double last = double(levels.size() - 1);
  const double l = std::clamp(lambda, 0.0, last);
  if (t.sampler.mip_filter == Filter::nearest)
    return sample_level(t, levels[size_t(std::max(0.0, std::ceil(l + 0.5) - 1.0))], uv, linear);
  const double l0 = std::floor(l), f = l - l0;
  const glm::dvec4 a = sample_level(t, levels[size_t(l0)], uv, linear);
  if (f <= 0.0) return a;
  return glm::mix(a, sample_level(t, levels[std::min(size_t(l0) + 1, levels.size() - 1)], uv, linear), f);
}

glm::dvec4 reference_sample_slot(const Scene& scene, const TextureSlot& slot, const ReferenceUv uv[2]) {
  const Texture& t = scene.textures[size_t(slot.texture)];
  const ReferenceUv& u = uv[slot.texcoord];
  if (!u.present) return reference_sample(t, glm::dvec2(0.0), glm::dvec2(0.0), glm::dvec2(0.0));
  const double c = std::cos(double(slot.rotation)), s = std::sin(double(slot.rotation));
  const glm::dvec2 sc(slot.uv_scale);
  auto map = [&](glm::dvec2 a) {
    return glm::dvec2(c * sc.x * a.x + s * sc.y * a.y, -s * sc.x * a.x + c * sc.y * a.y);
  };
  return reference_sample(t, map(u.uv) + glm::dvec2(slot.offset), map(u.ddx), map(u.ddy));
}

ReferenceTexturedPoint reference_textured_point(const Scene& scene, const Material& m,
                                                const ReferenceUv uv[2], glm::dvec3 normal,
                                                glm::dvec4 tangent, bool has_tangent,
                                                glm::dvec4 color, bool has_shininess,
                                                double shininess) {
  ReferenceTexturedPoint p;
  glm::dvec4 base = glm::dvec4(m.base_color) * color;
  if (m.base_color_texture.used()) base *= reference_sample_slot(scene, m.base_color_texture, uv);
  double metallic = m.metallic, roughness = m.roughness;
  if (m.metallic_roughness_texture.used()) {
    const glm::dvec4 t = reference_sample_slot(scene, m.metallic_roughness_texture, uv);
    metallic *= t.b;
    roughness *= t.g;
  }
  const double a2 = std::pow(roughness, 4.0);
  double n = has_shininess ? shininess : (a2 > 2.0 / 10002.0 ? std::clamp(2.0 / a2 - 2.0, 0.0, 10000.0) : 10000.0);
  p.normal = normal;
  if (m.normal_texture.used() && has_tangent) {
    const glm::dvec4 t = reference_sample_slot(scene, m.normal_texture, uv);
    const double s = m.normal_texture.scale;
    const glm::dvec3 local((2.0 * t.r - 1.0) * s, (2.0 * t.g - 1.0) * s, 2.0 * t.b - 1.0);
    const glm::dvec3 nn = glm::length(normal) > 0.0 ? glm::normalize(normal) : normal;
    glm::dvec3 tt = glm::dvec3(tangent) - glm::dot(glm::dvec3(tangent), nn) * nn;
    if (glm::length(tt) > 0.0) tt = glm::normalize(tt);
    const glm::dvec3 bb = (tangent.w < 0.0 ? -1.0 : 1.0) * glm::cross(nn, tt);
    p.normal = tt * local.x + bb * local.y + nn * local.z;
    const double len = std::clamp(t.a, 1e-3, 1.0);
    n *= len / (len + n * (1.0 - len));
  }
  p.n = n;
  double occlusion = 1.0;
  if (m.occlusion_texture.used())
    occlusion = 1.0 + m.occlusion_texture.scale * (reference_sample_slot(scene, m.occlusion_texture, uv).r - 1.0);
  const glm::dvec3 b(base);
  const glm::dvec3 kd = b * (1.0 - metallic), ks = glm::mix(glm::dvec3(0.04), b, metallic);
  p.material = m;
  p.material.kd = glm::vec3(kd);
  p.material.ks = glm::vec3(ks);
  p.material.ks_tinted = glm::vec3(0.0f);
  p.material.ka = glm::vec3(glm::min(kd + ks, glm::dvec3(1.0)) * occlusion);
  glm::dvec3 emissive(m.emissive);
  if (m.emissive_texture.used()) emissive *= glm::dvec3(reference_sample_slot(scene, m.emissive_texture, uv));
  p.material.emissive = glm::vec3(emissive);
  p.alpha = base.a;
  return p;
}

}  // namespace specula::test

#include "shading/shading_material.h"

#include <algorithm>
#include <cmath>

namespace specula {

float effective_shininess(const Material& m, const MaterialOverrides& o) {
  const float n = o.has_shininess ? o.shininess : m.shininess;
  if (!(n > 0.0f)) return 0.0f;  // also NaN
  return std::min(n, 10000.0f);
}

ShadingModel effective_model(const Material& m, const MaterialOverrides& o) {
  return o.has_model ? o.model : m.model;
}

double cosn_exponent(ShadingModel model, double n) {
  return model == ShadingModel::blinn ? 0.5 * n : n;
}

ShadingMaterial prepare_material(const Material& m, glm::vec3 ambient_light,
                                 const MaterialOverrides& o, const cosn::Method& method) {
  const ShadingModel model = effective_model(m, o);
  return prepare_material(m, ambient_light, o,
                          cosn::prepare(method, cosn_exponent(model, effective_shininess(m, o))));
}

ShadingMaterial prepare_material(const Material& m, glm::vec3 ambient_light,
                                 const MaterialOverrides& o, const cosn::Prepared& prepared) {
  ShadingMaterial s;
  s.model = effective_model(m, o);
  s.ambient = ambient_light * m.ka;
  s.kd = m.kd;
  s.ks = m.ks;
  s.ks_tinted = m.ks_tinted;
  s.emissive = m.emissive;
  s.double_sided = m.double_sided;
  s.cosn = prepared;
  skip_specular_at_or_below(s, s.cosn.zero_below);
  return s;
}

void skip_specular_at_or_below(ShadingMaterial& m, double below) {
  const double clamped = std::clamp(below, 0.0, 1.0);  // NaN passes std::clamp and fails > 0: 0
  m.skip_specular_below = clamped > 0.0 ? static_cast<float>(clamped * (1.0 - 0x1p-21)) : 0.0f;
}

}  // namespace specula

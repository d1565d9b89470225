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
  ShadingMaterial s;
  s.model = effective_model(m, o);
  s.ambient = ambient_light * m.ka;
  s.kd = m.kd;
  s.ks = m.ks;
  s.ks_tinted = m.ks_tinted;
  s.emissive = m.emissive;
  s.double_sided = m.double_sided;
  s.cosn = cosn::prepare(method, cosn_exponent(s.model, effective_shininess(m, o)));
  return s;
}

}  // namespace specula

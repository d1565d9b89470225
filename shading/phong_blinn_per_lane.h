// Phong and Blinn shading of eight samples whose material varies per lane (textured materials):
// the equations of shading/phong_blinn.h, with kd, ks, the ambient term, the emissive term and n
// given per lane, cos^n evaluated with n per lane (cosn::eval of a PreparedRange), N, V, L and H normalised
// explicitly. Guards as in phong_blinn.h: a normal without length faces the viewer, a light at the
// shaded point or H = 0 gives no highlight, a non-finite channel is written as 0.
#pragma once

#include <span>

#include "shading/cosn/cosn.h"
#include "shading/lanes.h"
#include "shading/phong_blinn.h"
#include "shading/shading_light.h"

namespace specula {

// A material per lane, vertex colour and textures already applied.
struct MaterialLanes {
  F8 ambient[3];   // Ia·ka·occlusion
  F8 kd[3], ks[3];
  F8 emissive[3];
  F8 n;            // the model's exponent, in [0, 10000]
};

// `cosn` is prepared for the range of the shader's exponent (cosn_exponent): Phong cosn(R·V, n),
// Blinn cosn((N·H)^2, n/2) as in phong_blinn.h, so that the range bound is the bound of S.
// `uniform` (when not null) replaces `cosn` for a material whose n is the same in every lane.
inline void shade_phong_blinn_per_lane(ShadingModel model, const cosn::PreparedRange& cosn,
                                       const cosn::Prepared* uniform, const MaterialLanes& m,
                                       std::span<const ShadingLight> lights, const Viewer& viewer,
                                       const SurfaceLanes& s, F8 rgb[3]) {
  using shading_detail::Vec8;
  using shading_detail::dot;
  auto normalise = [](Vec8 a, F8 len2, Vec8 fallback) {
    const M8 ok = len2 > F8(kGuardLength2);
    const F8 inv = F8(1.0f) / sqrt(select(ok, len2, F8(1.0f)));
    return Vec8{select(ok, a.x * inv, fallback.x), select(ok, a.y * inv, fallback.y),
                select(ok, a.z * inv, fallback.z)};
  };
  Vec8 v;
  if (viewer.orthographic) {
    v = {F8(viewer.to_viewer.x), F8(viewer.to_viewer.y), F8(viewer.to_viewer.z)};
  } else {
    const Vec8 e{F8(viewer.position.x) - s.position[0], F8(viewer.position.y) - s.position[1],
                 F8(viewer.position.z) - s.position[2]};
    v = normalise(e, dot(e, e), Vec8{F8::zero(), F8::zero(), F8::zero()});
  }
  const Vec8 n0{s.normal[0], s.normal[1], s.normal[2]};
  const Vec8 n = normalise(n0, dot(n0, n0), v);
  const F8 ndv = dot(n, v);
  const F8 exponent = model == ShadingModel::blinn ? m.n * F8(0.5f) : m.n;
  F8 diffuse[3] = {F8::zero(), F8::zero(), F8::zero()};
  F8 specular[3] = {F8::zero(), F8::zero(), F8::zero()};
  for (const ShadingLight& light : lights) {
    Vec8 l;
    F8 attenuation = F8(1.0f);
    M8 lit = M8(true);
    if (light.type == LightType::directional) {
      l = {F8(light.to_light.x), F8(light.to_light.y), F8(light.to_light.z)};
    } else {
      const Vec8 d{F8(light.position.x) - s.position[0], F8(light.position.y) - s.position[1],
                   F8(light.position.z) - s.position[2]};
      const F8 d2 = dot(d, d);
      lit = d2 > F8(kGuardLength2);
      const F8 safe = select(lit, d2, F8(1.0f));
      const F8 inv_d = F8(1.0f) / sqrt(safe);
      l = {d.x * inv_d, d.y * inv_d, d.z * inv_d};
      attenuation = inv_d * inv_d;
      if (light.inv_range4 > 0.0f) {
        const F8 window = F8(1.0f) - safe * safe * F8(light.inv_range4);
        attenuation *= min(max(window, F8::zero()), F8(1.0f));
      }
      if (light.type == LightType::spot) {
        const F8 cos_angle = dot(l, Vec8{F8(light.to_light.x), F8(light.to_light.y), F8(light.to_light.z)});
        F8 cone = fma(cos_angle, F8(light.cone_scale), F8(light.cone_offset));
        cone = min(max(cone, F8::zero()), F8(1.0f));
        attenuation *= cone * cone;
      }
    }
    const F8 ndl = dot(n, l);
    lit &= ndl > F8::zero();
    if (none(lit)) continue;
    const F8 weight = mask_to_zero(lit, attenuation);
    const F8 diff = ndl * weight;
    for (int c = 0; c < 3; ++c) diffuse[c] = fma(F8(light.radiance[c]), diff, diffuse[c]);
    F8 x;
    if (model == ShadingModel::blinn) {
      const Vec8 h0{l.x + v.x, l.y + v.y, l.z + v.z};
      const Vec8 h = normalise(h0, dot(h0, h0), Vec8{F8::zero(), F8::zero(), F8::zero()});
      const F8 nh = max(dot(n, h), F8::zero());
      x = nh * nh;
    } else {
      x = fms(F8(2.0f) * ndl, ndv, dot(l, v));
    }
    const F8 spec = (uniform ? cosn::eval(*uniform, x) : cosn::eval(cosn, x, exponent)) * weight;
    for (int c = 0; c < 3; ++c) specular[c] = fma(F8(light.radiance[c]), spec, specular[c]);
  }
  for (int c = 0; c < 3; ++c) {
    const F8 value = fma(m.kd[c], diffuse[c], fma(m.ks[c], specular[c], m.ambient[c] + m.emissive[c]));
    rgb[c] = mask_to_zero(is_finite(value), value);
  }
}

}  // namespace specula

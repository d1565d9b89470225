// Phong and Blinn shading of eight samples at once (DESIGN.md "The shading model").
//
// Source: Bui Tuong Phong, "Illumination for Computer Generated Pictures", CACM 18(6), 1975
// (eq. 2, 4) and James F. Blinn, "Models of Light Reflection for Computer Synthesized Pictures",
// SIGGRAPH 1977 (the half vector, eq. 3, 5):
//
//     I = Ia·ka + Σi IPi·( kd·max(N·Li, 0) + ks·S_i ) + emissive
//     Phong: S_i = cosn(Ri·V, n) with Ri·V = 2(N·Li)(N·V) − Li·V     (no R vector needed)
//     Blinn: S_i = cosn(N·Hi, n) with N·Hi = (N·Li + N·V) / |Li + V|
//     S_i = 0 where N·Li <= 0; ka, kd and ks_tinted are multiplied by the vertex colour.
//
// Guards (all lanes get a defined, finite colour; tests/test_shading_guards.cpp):
//  - a normal of squared length <= kGuardLength2 (or NaN) is replaced by V (the surface faces
//    the viewer);
//  - a light at the shaded point (d^2 <= kGuardLength2) gives L = 0: no diffuse, no specular;
//  - L = −V gives H = 0: N·H = 0, no Blinn highlight;
//  - the eye at the shaded point gives V = 0;
//  - any non-finite channel that remains (absurd inputs) is written as 0.
// The double-precision reference (tests/support/reference_renderer.cpp) follows the same rules.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <span>

#include "shading/cosn/cosn.h"
#include "shading/lanes.h"
#include "shading/shading_light.h"
#include "shading/shading_material.h"

namespace specula {

// Squared lengths (m^2) at or below this are treated as zero vectors.
inline constexpr float kGuardLength2 = 1e-20f;

// Where the viewer is: a point (perspective camera) or a direction (orthographic camera).
struct Viewer {
  glm::vec3 position{0.0f};                  // world space, perspective
  bool orthographic = false;
  glm::vec3 to_viewer{0.0f, 0.0f, 1.0f};     // unit, world space, orthographic
};

// Eight samples of a surface, world space.
struct SurfaceLanes {
  F8 position[3];
  F8 normal[3];                   // interpolated; any length (renormalised here)
  F8 color[3] = {1.0f, 1.0f, 1.0f};  // vertex colour, linear; 1 when the mesh has none
};

namespace shading_detail {

struct Vec8 {
  F8 x, y, z;
};
inline F8 dot(const Vec8& a, const Vec8& b) { return fma(a.x, b.x, fma(a.y, b.y, a.z * b.z)); }
// 1/sqrt(len2), or 0 where len2 <= kGuardLength2 (or NaN). Exact sqrt and division: no
// approximate rsqrt on a pixel path (DESIGN.md determinism).
inline F8 inverse_length(F8 len2) {
  const M8 ok = len2 > F8(kGuardLength2);
  return mask_to_zero(ok, F8(1.0f) / sqrt(select(ok, len2, F8(1.0f))));
}

// Lights shaded per pass: their cos^n inputs are collected, then evaluated by one span call
// (cosn.h: the kernel runs inlined in one loop; no call, no register spills per light).
inline constexpr int kLightsPerPass = 8;

// Exact sqrt and division are the dearest operations here (about 2 and 1 ns per eight lanes on
// the reference VM, with long latencies): N and V are normalised once per pixel; per light, L
// only enters dot products, which are scaled by 1/d instead of normalising L; Blinn's N·H is
// taken from d·H = L·d + V·d, so it waits for d = sqrt(d^2) but not for 1/d. The sign of N·L
// is known before d, so a light that lights no lane costs no sqrt.
template <ShadingModel kModel>
inline void shade_lanes(const ShadingMaterial& m, std::span<const ShadingLight> lights,
                        const Viewer& viewer, const SurfaceLanes& s, F8 rgb[3]) {
  // V: towards the viewer.
  Vec8 v;
  if (viewer.orthographic) {
    v = {F8(viewer.to_viewer.x), F8(viewer.to_viewer.y), F8(viewer.to_viewer.z)};
  } else {
    const glm::vec3 eye = viewer.position;
    v = {F8(eye.x) - s.position[0], F8(eye.y) - s.position[1], F8(eye.z) - s.position[2]};
    const F8 inv_v = inverse_length(dot(v, v));
    v = {v.x * inv_v, v.y * inv_v, v.z * inv_v};
  }
  // N: renormalised, or V where it has no length.
  Vec8 n{s.normal[0], s.normal[1], s.normal[2]};
  const F8 n2 = dot(n, n);
  const M8 n_ok = n2 > F8(kGuardLength2);
  const F8 inv_n = F8(1.0f) / sqrt(select(n_ok, n2, F8(1.0f)));
  n = {select(n_ok, n.x * inv_n, v.x), select(n_ok, n.y * inv_n, v.y),
       select(n_ok, n.z * inv_n, v.z)};
  const F8 ndv = dot(n, v);

  F8 diffuse[3] = {F8::zero(), F8::zero(), F8::zero()};   // Σ IP·max(N·L, 0)
  F8 specular[3] = {F8::zero(), F8::zero(), F8::zero()};  // Σ IP·S
  for (size_t first = 0; first < lights.size(); first += kLightsPerPass) {
    const size_t last = std::min(lights.size(), first + kLightsPerPass);
    // Lights with a lit lane: cos^n input (8 floats each) and the lanes' weight.
    alignas(32) float x_lanes[kLightsPerPass * 8];
    F8 weight[kLightsPerPass];
    const ShadingLight* lit_light[kLightsPerPass];
    int num_lit = 0;
    for (size_t i = first; i < last; ++i) {
      const ShadingLight& light = lights[i];
      Vec8 l;                // towards the light; length d (point, spot) or 1 (directional)
      F8 d2 = F8(1.0f);      // d^2, m^2
      F8 d = F8(1.0f), inv_d = F8(1.0f);  // d (m) and 1/d; garbage in lanes that are not lit
      if (light.type == LightType::directional) {
        l = {F8(light.to_light.x), F8(light.to_light.y), F8(light.to_light.z)};
      } else {
        l = {F8(light.position.x) - s.position[0], F8(light.position.y) - s.position[1],
             F8(light.position.z) - s.position[2]};
        d2 = dot(l, l);
      }
      const F8 nl = dot(n, l);  // N·L·d
      const M8 lit = (nl > F8::zero()) & (d2 > F8(kGuardLength2));
      if (none(lit)) continue;
      F8 attenuation = F8(1.0f);
      if (light.type != LightType::directional) {
        d = sqrt(d2);  // lit lanes have d2 > kGuardLength2; the others are masked below
        inv_d = F8(1.0f) / d;
        attenuation = inv_d * inv_d;  // 1/d^2
        if (light.inv_range4 > 0.0f) {
          const F8 window = F8(1.0f) - d2 * d2 * F8(light.inv_range4);
          attenuation *= min(max(window, F8::zero()), F8(1.0f));
        }
        if (light.type == LightType::spot) {
          const F8 cos_angle =
              dot(l, Vec8{F8(light.to_light.x), F8(light.to_light.y), F8(light.to_light.z)}) * inv_d;
          F8 cone = fma(cos_angle, F8(light.cone_scale), F8(light.cone_offset));
          cone = min(max(cone, F8::zero()), F8(1.0f));
          attenuation *= cone * cone;
        }
      }
      const F8 ndl = nl * inv_d;
      F8 x;
      if constexpr (kModel == ShadingModel::phong) {
        x = fms(F8(2.0f) * ndl, ndv, dot(l, v) * inv_d);  // R·V
      } else {
        // d·H = L·d + V·d: N·H = N·(d·H) / |d·H| needs d but not 1/d (a shorter chain).
        const Vec8 hd{fma(v.x, d, l.x), fma(v.y, d, l.y), fma(v.z, d, l.z)};
        const F8 hd2 = dot(hd, hd);
        const M8 h_ok = hd2 > F8(kGuardLength2) * d2;  // |H|^2 > kGuardLength2
        x = mask_to_zero(h_ok, dot(n, hd) / sqrt(select(h_ok, hd2, F8(1.0f))));  // N·H, 0 where H = 0
      }
      const F8 lit_attenuation = mask_to_zero(lit, attenuation);
      const F8 diff = mask_to_zero(lit, ndl * attenuation);
      for (int c = 0; c < 3; ++c) diffuse[c] = fma(F8(light.radiance[c]), diff, diffuse[c]);
      x.store(x_lanes + 8 * num_lit);
      weight[num_lit] = lit_attenuation;
      lit_light[num_lit] = &light;
      ++num_lit;
    }
    if (num_lit == 0) continue;
    const std::span<float> xs(x_lanes, 8 * static_cast<size_t>(num_lit));
    cosn::eval(m.cosn, xs, xs);  // in place: x_lanes now holds cos^n
    for (int k = 0; k < num_lit; ++k) {
      const F8 spec = F8::load(x_lanes + 8 * k) * weight[k];
      for (int c = 0; c < 3; ++c)
        specular[c] = fma(F8(lit_light[k]->radiance[c]), spec, specular[c]);
    }
  }
  for (int c = 0; c < 3; ++c) {
    const F8 body = fma(F8(m.kd[c]), diffuse[c], F8(m.ambient[c]));
    const F8 ks = fma(F8(m.ks_tinted[c]), s.color[c] - F8(1.0f), F8(m.ks[c]));
    const F8 value = fma(s.color[c], body, fma(ks, specular[c], F8(m.emissive[c])));
    rgb[c] = mask_to_zero(is_finite(value), value);
  }
}

}  // namespace shading_detail

// Linear RGB of eight samples lit by `lights`, seen by `viewer` (world space).
inline void shade_phong_blinn(const ShadingMaterial& m, std::span<const ShadingLight> lights,
                              const Viewer& viewer, const SurfaceLanes& s, F8 rgb[3]) {
  if (m.model == ShadingModel::phong)
    shading_detail::shade_lanes<ShadingModel::phong>(m, lights, viewer, s, rgb);
  else
    shading_detail::shade_lanes<ShadingModel::blinn>(m, lights, viewer, s, rgb);
}

}  // namespace specula

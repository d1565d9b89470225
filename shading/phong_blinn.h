// Phong and Blinn shading of eight samples at once (docs/design.md "The shading model").
//
// Source: Bui Tuong Phong, "Illumination for Computer Generated Pictures", CACM 18(6), 1975
// (eq. 2, 4) and James F. Blinn, "Models of Light Reflection for Computer Synthesized Pictures",
// SIGGRAPH 1977 (the half vector, eq. 3, 5):
//
//     I = Ia·ka + Σi IPi·( kd·max(N·Li, 0) + ks·S_i ) + emissive
//     Phong: S_i = cosn(Ri·V, n) with Ri·V = 2(N·Li)(N·V) − Li·V     (no R vector needed)
//     Blinn: S_i = cosn(N·Hi, n) = cosn((N·Hi)^2, n/2), Hi = (Li + V) / |Li + V|
//            (the square needs no sqrt of |Hi|; see shade_lanes)
//     S_i = 0 where N·Li <= 0; ka, kd and ks_tinted are multiplied by the vertex colour.
//
// Guards (all lanes get a defined, finite colour; tests/test_shading_guards.cpp):
//  - a normal of squared length <= kGuardLength2 (or NaN) is replaced by V (the surface faces
//    the viewer);
//  - a light at the shaded point (d^2 <= kGuardLength2) gives L = 0: no diffuse, no specular;
//  - L = −V gives H = 0: N·H = 0, no Blinn highlight;
//  - the eye at the shaded point (|V|^2 <= kGuardLength2) gives V = 0;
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
  F8 normal[3];                   // interpolated; any length (the shader divides by it)
  F8 color[3] = {1.0f, 1.0f, 1.0f};  // vertex colour, linear; IGNORED unless has_color is set
  bool has_color = false;            // false: colour 1 (the shader skips its arithmetic)
};

namespace shading_detail {

struct Vec8 {
  F8 x, y, z;
};
inline F8 dot(const Vec8& a, const Vec8& b) { return fma(a.x, b.x, fma(a.y, b.y, a.z * b.z)); }

// Lights whose cos^n is evaluated by one span call (cosn.h: the kernel runs inlined in one
// loop; no call, no register spills per light). Lights are collected while the per-light work
// runs; the call comes after the light loop (or, beyond kLightsPerPass lit lights, each time the
// batch is full), so that nothing of the per-pixel state lives across it.
inline constexpr int kLightsPerPass = 8;

struct LitLights {
  alignas(32) float x[kLightsPerPass * 8];  // cos^n input per lit light, eight lanes each
  F8 weight[kLightsPerPass];                // the lanes' attenuation, 0 where not lit
  const ShadingLight* light[kLightsPerPass];
  int count = 0;
};

// specular += Σ IP·weight·cosn(x) over the collected lights; empties `lit`.
inline void add_specular(const ShadingMaterial& m, LitLights& lit, F8 specular[3]) {
  const std::span<float> xs(lit.x, 8 * static_cast<size_t>(lit.count));
  cosn::eval(m.cosn, xs, xs);  // in place: lit.x now holds cos^n
  for (int k = 0; k < lit.count; ++k) {
    const F8 spec = F8::load(lit.x + 8 * k) * lit.weight[k];
    for (int c = 0; c < 3; ++c) specular[c] = fma(F8(lit.light[k]->radiance[c]), spec, specular[c]);
  }
  lit.count = 0;
}

// Exact sqrt and division are the dearest operations here (one shared unit, long latencies), and
// the chain from the sample to the cos^n input sets the latency of a batch, so both are kept
// short:
//  - Phong: N and V normalised per pixel (two sqrt, one division for both reciprocals); per
//    point or spot light d = sqrt(d^2) and 1/d (L only enters dot products, scaled by 1/d).
//  - Blinn: N and V stay unnormalised (N', V'). Per light, with dH = L·|V'| + V'·d (the half
//    vector times d·|V'|, no division on its way), the cos^n input is
//        (N·H)^2 = (N'·dH)^2 / (|N'|^2 |dH|^2)
//    and the material's method is prepared for n/2 (cosn_exponent): (x^2)^(n/2) = x^n, and the
//    method's bound for n/2 over inputs in [0, 1] is the bound of this S. No sqrt for
//    |H|; N·L = N'·L / (|N'| d) with one division. |N'|^2 |dH|^2 is about 4 |N'|^2 d^2 |V'|^2:
//    in float range while 1e-19 < |N'|·d·|V'| < 1e19 (e.g. unit normals and d, |V'| between
//    1e-19 and 3e9 m; below, the product flushes to 0 under FTZ); outside it that light's
//    highlight reads as 0 (never NaN: cos^n maps NaN to 0).
// The sign of N·L is known before d, so a light that lights no lane costs no sqrt.
template <ShadingModel kModel>
inline void shade_lanes(const ShadingMaterial& m, std::span<const ShadingLight> lights,
                        const Viewer& viewer, const SurfaceLanes& s, F8 rgb[3]) {
  constexpr bool kBlinn = kModel == ShadingModel::blinn;
  // V: towards the viewer; 0 where the eye is at the shaded point. N: the interpolated normal,
  // or V where it has no length.
  Vec8 v, n{s.normal[0], s.normal[1], s.normal[2]};
  F8 n2 = dot(n, n);
  const M8 n_ok = n2 > F8(kGuardLength2);
  F8 v2 = F8(1.0f), len_v = F8(1.0f);  // Blinn: |V'|^2 and |V'| (1 where V = 0)
  if (viewer.orthographic) {
    v = {F8(viewer.to_viewer.x), F8(viewer.to_viewer.y), F8(viewer.to_viewer.z)};
  } else {
    const glm::vec3 eye = viewer.position;
    v = {F8(eye.x) - s.position[0], F8(eye.y) - s.position[1], F8(eye.z) - s.position[2]};
    v2 = dot(v, v);
    const M8 v_ok = v2 > F8(kGuardLength2);
    len_v = sqrt(select(v_ok, v2, F8(1.0f)));
    if constexpr (kBlinn) {
      v = {mask_to_zero(v_ok, v.x), mask_to_zero(v_ok, v.y), mask_to_zero(v_ok, v.z)};
      v2 = mask_to_zero(v_ok, v2);
    } else {
      // One division for both reciprocals: 1/|V| = |N|/(|V||N|), 1/|N| = |V|/(|V||N|).
      const F8 len_n = sqrt(select(n_ok, n2, F8(1.0f)));
      const F8 inv_vn = F8(1.0f) / (len_v * len_n);
      const F8 inv_v = mask_to_zero(v_ok, len_n * inv_vn), inv_n = len_v * inv_vn;
      v = {v.x * inv_v, v.y * inv_v, v.z * inv_v};
      n = {n.x * inv_n, n.y * inv_n, n.z * inv_n};
    }
  }
  if (!kBlinn && viewer.orthographic) {
    const F8 inv_n = F8(1.0f) / sqrt(select(n_ok, n2, F8(1.0f)));
    n = {n.x * inv_n, n.y * inv_n, n.z * inv_n};
  }
  n = {select(n_ok, n.x, v.x), select(n_ok, n.y, v.y), select(n_ok, n.z, v.z)};
  [[maybe_unused]] F8 ndv, len_n;
  if constexpr (kBlinn) {
    n2 = select(n_ok, n2, v2);  // |N'|^2
    len_n = sqrt(n2);
  } else {
    ndv = dot(n, v);
  }

  F8 diffuse[3] = {F8::zero(), F8::zero(), F8::zero()};   // Σ IP·max(N·L, 0)
  F8 specular[3] = {F8::zero(), F8::zero(), F8::zero()};  // Σ IP·S
  LitLights lit_lights;
  F8 x_first = F8::zero();  // the first collected light's x
  for (const ShadingLight& light : lights) {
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
    const F8 nl = dot(n, l);  // N·L·d (Blinn: times |N'|)
    const M8 lit = (nl > F8::zero()) & (d2 > F8(kGuardLength2));
    if (none(lit)) continue;
    F8 attenuation = F8(1.0f), ndl;
    if (light.type != LightType::directional) {
      d = sqrt(d2);  // lit lanes have d2 > kGuardLength2; the others are masked below
      if constexpr (kBlinn) {
        const F8 inv_nd = F8(1.0f) / (len_n * d);  // 1/(|N'| d)
        inv_d = len_n * inv_nd;
        ndl = nl * inv_nd;
      } else {
        inv_d = F8(1.0f) / d;
        ndl = nl * inv_d;
      }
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
    } else {
      if constexpr (kBlinn) ndl = nl / len_n;
      else ndl = nl;
    }
    const F8 diff = mask_to_zero(lit, ndl * attenuation);
    for (int c = 0; c < 3; ++c) diffuse[c] = fma(F8(light.radiance[c]), diff, diffuse[c]);
    // The specular input x; a light none of whose lit lanes has x above m.skip_specular_below
    // adds S = 0 without the cos^n (and for Blinn without the division).
    const F8 skip_below = F8(m.skip_specular_below);
    F8 x;
    if constexpr (kBlinn) {
      // (N·H)^2; 0 where N·H <= 0 or H = 0 (|dH|^2 <= kGuardLength2 (d |V'|)^2).
      const Vec8 hd{fma(v.x, d, l.x * len_v), fma(v.y, d, l.y * len_v), fma(v.z, d, l.z * len_v)};
      const F8 hd2 = dot(hd, hd);
      const F8 nh = dot(n, hd);
      const M8 h_ok = (hd2 > F8(kGuardLength2) * (d2 * v2)) & (nh > F8::zero());
      const F8 nh2 = nh * nh, den = n2 * hd2;  // x = nh2 / den
      if (none(lit & h_ok & (nh2 > skip_below * den))) continue;
      x = mask_to_zero(h_ok, nh2 / select(h_ok, den, F8(1.0f)));
    } else {
      x = fms(F8(2.0f) * ndl, ndv, dot(l, v) * inv_d);  // R·V
      if (none(lit & (x > skip_below))) continue;
    }
    const F8 lit_attenuation = mask_to_zero(lit, attenuation);
    if (lit_lights.count == 0) x_first = x;
    x.store(lit_lights.x + 8 * lit_lights.count);
    lit_lights.weight[lit_lights.count] = lit_attenuation;
    lit_lights.light[lit_lights.count] = &light;
    if (++lit_lights.count == kLightsPerPass) add_specular(m, lit_lights, specular);
  }
  if (lit_lights.count == 1) {
    // One lit light: cos^n of its input straight from a register (Method::eval gives the same
    // bits as eval_span), no store and reload around the call.
    const F8 spec = m.cosn.method->eval(m.cosn, x_first) * lit_lights.weight[0];
    for (int c = 0; c < 3; ++c) specular[c] = fma(F8(lit_lights.light[0]->radiance[c]), spec, specular[c]);
  } else if (lit_lights.count > 0) {
    add_specular(m, lit_lights, specular);
  }
  for (int c = 0; c < 3; ++c) {
    const F8 body = fma(F8(m.kd[c]), diffuse[c], F8(m.ambient[c]));
    F8 value;
    if (s.has_color) {
      const F8 ks = fma(F8(m.ks_tinted[c]), s.color[c] - F8(1.0f), F8(m.ks[c]));
      value = fma(s.color[c], body, fma(ks, specular[c], F8(m.emissive[c])));
    } else {  // colour 1: the same value, bit for bit
      value = body + fma(F8(m.ks[c]), specular[c], F8(m.emissive[c]));
    }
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

// A glTF metallic-roughness material evaluated per lane from its textures (docs/design.md
// "Lights and materials"):
//   base  = baseColorFactor x baseColorTexture x COLOR_0 (alpha too: MASK's alpha)
//   m     = metallicFactor x texture.B,  r = roughnessFactor x texture.G
//   kd    = base (1 - m),  ks = mix(0.04, base, m),  ka = min(kd + ks, 1)
//   n     = clamp(2 / r^4 - 2, 0, 10000), narrowed by Toksvig's factor of the normal map,
//           f = |Na| / (|Na| + n (1 - |Na|)) with |Na| the filtered normal's length
//   ambient = Ia ka (1 + strength (occlusion.R - 1)),  emissive = factor x texture.rgb
//   N     = normalize(T x s + B y s + N z) from the normal map (x, y, z) = 2 rgb - 1, scale s,
//           T the interpolated tangent, B = w (N x T) (glTF 2.0 §3.9.3).
// Textures are read with KHR_texture_transform's uv' = offset + R(rotation) (scale uv), the same
// linear map applied to the uv derivatives for the level of detail.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <vector>

#include "shading/phong_blinn_per_lane.h"
#include "shading/texture_sampling.h"

namespace specula {

// One texture slot for the frame: uv' = offset + M uv on uv set `texcoord`.
struct TexturedSlot {
  int view = -1;  // index into the frame's TextureViews; -1: none
  int texcoord = 0;
  float scale = 1.0f;
  float offset[2] = {0.0f, 0.0f};
  float m[4] = {1.0f, 0.0f, 0.0f, 1.0f};  // u' = m0 u + m1 v, v' = m2 u + m3 v
};

inline TexturedSlot textured_slot(const TextureSlot& s, int view) {
  TexturedSlot t;
  if (!s.used()) return t;
  t.view = view;
  t.texcoord = s.texcoord;
  t.scale = s.scale;
  t.offset[0] = s.offset.x, t.offset[1] = s.offset.y;
  // KHR_texture_transform: T · R · S with R = [cos sin; -sin cos] in uv (v down), i.e. a
  // counter-clockwise rotation as seen in the image.
  const float c = std::cos(s.rotation), sn = std::sin(s.rotation);
  t.m[0] = c * s.uv_scale.x, t.m[1] = sn * s.uv_scale.y;
  t.m[2] = -sn * s.uv_scale.x, t.m[3] = c * s.uv_scale.y;
  return t;
}

struct TexturedMaterial {
  TexturedSlot base, metallic_roughness, normal, occlusion, emissive;
  glm::vec4 base_color{1.0f};
  float metallic = 1.0f, roughness = 1.0f;
  glm::vec3 emissive_factor{0.0f};
  glm::vec3 ambient_light{0.0f};  // Ia
  ShadingModel model = ShadingModel::blinn;
  bool has_shininess = false;     // --shininess overrides the texture's n
  float shininess = 32.0f;
  cosn::PreparedRange cosn;       // for every n the material's pixels can have (varying n)
  bool uniform_n = false;         // n is the same everywhere (--shininess): `uniform` is used
  cosn::Prepared uniform;         // prepared for cosn_exponent(model, shininess)
};

// uv sets of eight samples with their derivatives per pixel.
struct UvLanes {
  F8 u, v, dudx, dvdx, dudy, dvdy;
  bool present = false;
};

// Samples `slot` (which must be used) from the uv set it names.
inline void sample_slot(const std::vector<TextureView>& views, const TexturedSlot& slot,
                        const UvLanes uv[2], M8 active, F8 out[4]) {
  const UvLanes& t = uv[slot.texcoord];
  const TextureView& view = views[size_t(slot.view)];
  if (!t.present) {  // no uv set: the texel at uv (0, 0)
    sample_texture(view, F8::zero(), F8::zero(), F8::zero(), active, out);
    return;
  }
  auto map = [&](F8 a, F8 b, int row) { return fma(F8(slot.m[2 * row]), a, F8(slot.m[2 * row + 1]) * b); };
  const F8 u = map(t.u, t.v, 0) + F8(slot.offset[0]), v = map(t.u, t.v, 1) + F8(slot.offset[1]);
  const F8 lod = texture_lod(view, map(t.dudx, t.dvdx, 0), map(t.dudx, t.dvdx, 1),
                             map(t.dudy, t.dvdy, 0), map(t.dudy, t.dvdy, 1));
  sample_texture(view, u, v, lod, active, out);
}

// Base colour alpha per lane (MASK), vertex alpha `color_alpha` included.
inline F8 textured_alpha(const std::vector<TextureView>& views, const TexturedMaterial& tm,
                         const UvLanes uv[2], F8 color_alpha, M8 active) {
  F8 alpha = F8(tm.base_color.a) * color_alpha;
  if (tm.base.view >= 0) {
    F8 texel[4];
    sample_slot(views, tm.base, uv, active, texel);
    alpha *= texel[3];
  }
  return alpha;
}

// The per-lane material and the normal-mapped normal (written into s.normal) of eight samples.
// `tangent` (xyz, w) is the interpolated tangent when the mesh has one (has_tangent).
inline void evaluate_textured_material(const std::vector<TextureView>& views,
                                       const TexturedMaterial& tm, const UvLanes uv[2],
                                       const F8 tangent[4], bool has_tangent, M8 active,
                                       SurfaceLanes& s, MaterialLanes& out) {
  F8 base[3] = {F8(tm.base_color.r), F8(tm.base_color.g), F8(tm.base_color.b)};
  if (s.has_color)
    for (int c = 0; c < 3; ++c) base[c] *= s.color[c];
  F8 texel[4];
  if (tm.base.view >= 0) {
    sample_slot(views, tm.base, uv, active, texel);
    for (int c = 0; c < 3; ++c) base[c] *= texel[c];
  }
  F8 metallic(tm.metallic), roughness(tm.roughness);
  if (tm.metallic_roughness.view >= 0) {
    sample_slot(views, tm.metallic_roughness, uv, active, texel);
    metallic *= texel[2];
    roughness *= texel[1];
  }
  F8 n;
  if (tm.has_shininess) {
    n = F8(tm.shininess);
  } else {
    const F8 r2 = roughness * roughness, a2 = r2 * r2;
    const M8 rough = a2 > F8(2.0f / 10002.0f);
    n = select(rough, F8(2.0f) / select(rough, a2, F8(1.0f)) - F8(2.0f), F8(10000.0f));
    n = min(max(n, F8::zero()), F8(10000.0f));
  }
  if (tm.normal.view >= 0 && has_tangent) {
    sample_slot(views, tm.normal, uv, active, texel);
    const F8 x = fms(texel[0], F8(2.0f), F8(1.0f)) * F8(tm.normal.scale);
    const F8 y = fms(texel[1], F8(2.0f), F8(1.0f)) * F8(tm.normal.scale);
    const F8 z = fms(texel[2], F8(2.0f), F8(1.0f));
    // Gram-Schmidt: T made orthogonal to N (both interpolated), B = w (N x T).
    const F8 nx = s.normal[0], ny = s.normal[1], nz = s.normal[2];
    const F8 nn = fma(nx, nx, fma(ny, ny, nz * nz));
    const F8 inv_n = F8(1.0f) / sqrt(select(nn > F8(kGuardLength2), nn, F8(1.0f)));
    const F8 ux = nx * inv_n, uy = ny * inv_n, uz = nz * inv_n;
    const F8 tn = fma(tangent[0], ux, fma(tangent[1], uy, tangent[2] * uz));
    F8 tx = fnma(tn, ux, tangent[0]), ty = fnma(tn, uy, tangent[1]), tz = fnma(tn, uz, tangent[2]);
    const F8 tt = fma(tx, tx, fma(ty, ty, tz * tz));
    const F8 inv_t = F8(1.0f) / sqrt(select(tt > F8(kGuardLength2), tt, F8(1.0f)));
    tx *= inv_t, ty *= inv_t, tz *= inv_t;
    const F8 w = select(tangent[3] < F8::zero(), F8(-1.0f), F8(1.0f));
    const F8 bx = w * fms(uy, tz, uz * ty), by = w * fms(uz, tx, ux * tz), bz = w * fms(ux, ty, uy * tx);
    s.normal[0] = fma(tx, x, fma(bx, y, ux * z));
    s.normal[1] = fma(ty, x, fma(by, y, uy * z));
    s.normal[2] = fma(tz, x, fma(bz, y, uz * z));
    // Toksvig: the filtered normal's length (alpha of the mip levels) widens the lobe.
    const F8 len = min(max(texel[3], F8(1e-3f)), F8(1.0f));
    n = n * (len / fma(n, F8(1.0f) - len, len));
  }
  out.n = n;
  const F8 one(1.0f), dielectric(0.04f);
  F8 occlusion = one;
  if (tm.occlusion.view >= 0) {
    sample_slot(views, tm.occlusion, uv, active, texel);
    occlusion = fma(F8(tm.occlusion.scale), texel[0] - one, one);
  }
  for (int c = 0; c < 3; ++c) {
    out.kd[c] = base[c] * (one - metallic);
    out.ks[c] = fma(metallic, base[c] - dielectric, dielectric);
    out.ambient[c] = F8(tm.ambient_light[c]) * min(out.kd[c] + out.ks[c], one) * occlusion;
    out.emissive[c] = F8(tm.emissive_factor[c]);
  }
  if (tm.emissive.view >= 0) {
    sample_slot(views, tm.emissive, uv, active, texel);
    for (int c = 0; c < 3; ++c) out.emissive[c] *= texel[c];
  }
}

}  // namespace specula

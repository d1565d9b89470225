// Texture sampling in eight lanes (glTF 2.0 §3.8.4 "Samplers", after OpenGL 4.6 §8.14 "Texture
// Minification" and §8.15 "Texture Magnification"):
//
//   level of detail  lambda = log2(rho), rho = max(|d(uv)/dx|, |d(uv)/dy|) in level-0 texels
//                    (uv derivatives per pixel, from the rasterizer's planes);
//   lambda <= 0      magnification: mag_filter on level 0;
//   lambda > 0       minification: min_filter, on level 0 without mipmaps; with mipmaps, level
//                    round(lambda) (mip_filter nearest) or levels floor(lambda) and the next,
//                    blended by the fraction (mip_filter linear: trilinear), lambda clamped to the
//                    last level;
//   nearest          the texel containing (u W, v H); linear: the 2x2 texels around
//                    (u W - 1/2, v H - 1/2), weighted by the fractions;
//   wrap             per axis on integer texel coordinates: repeat (i mod W), clamp_to_edge
//                    (clamp to [0, W-1]), mirrored_repeat (period 2W, reflected).
//
// Texels are unorm16 (Texture), returned as floats in [0, 1]. Texel reads are scalar loads per lane
// into lane arrays (AVX2 has no 16-bit gather; one texel is up to four adjacent uint16).
#pragma once

#include <cstdint>

#include "shading/lanes.h"
#include "shading/material.h"

namespace specula {

inline constexpr int kMaxTextureLevels = 16;  // 16384 -> 1 is 15 levels

struct TextureView {
  const uint16_t* texels[kMaxTextureLevels] = {};
  alignas(32) float width[kMaxTextureLevels] = {}, height[kMaxTextureLevels] = {};
  int num_levels = 0;
  int channels = 4;  // 1..4 (Texture::channels)
  Sampler sampler;
};

// A view of `t` (level 0 and its mip levels); `t` must outlive it.
inline TextureView texture_view(const Texture& t) {
  TextureView v;
  v.channels = t.channels;
  v.sampler = t.sampler;
  v.texels[0] = t.texels.data();
  v.width[0] = float(t.width), v.height[0] = float(t.height);
  v.num_levels = 1;
  if (t.sampler.mipmaps)
    for (const TextureLevel& l : t.mip_levels) {
      if (v.num_levels == kMaxTextureLevels) break;
      v.texels[v.num_levels] = l.texels.data();
      v.width[v.num_levels] = float(l.width), v.height[v.num_levels] = float(l.height);
      ++v.num_levels;
    }
  return v;
}

namespace texture_detail {

// log2 for positive normal x within 1.2e-4 (it only chooses mip levels): the exponent plus
// r Q(r), r = m - 1 for the mantissa m in [1, 2), Q a degree-4 Chebyshev fit of log2(1 + r)/r.
inline F8 log2_approx(F8 x) {
  const I8 bits = as_int(x);
  const F8 e = to_float(srl(bits, 23) - I8(127));
  const F8 r = as_float((bits & I8(0x007fffff)) | I8(0x3f800000)) - F8(1.0f);
  F8 q = fma(F8(0.059243467f), r, F8(-0.22510122f));
  q = fma(q, r, F8(0.43954915f));
  q = fma(q, r, F8(-0.71610802f));
  q = fma(q, r, F8(1.4425334f));
  return fma(r, q, e);
}

// Integer texel coordinate i (a float holding an integer) wrapped into [0, size).
inline F8 wrap(F8 i, F8 size, Sampler::Wrap mode) {
  switch (mode) {
    case Sampler::Wrap::clamp_to_edge: return min(max(i, F8::zero()), size - F8(1.0f));
    case Sampler::Wrap::mirrored_repeat: {
      const F8 period = size + size;
      F8 t = i - period * floor(i / period);
      t = min(max(t, F8::zero()), period - F8(1.0f));
      return select(t >= size, period - F8(1.0f) - t, t);
    }
    case Sampler::Wrap::repeat:
    default: {
      const F8 t = i - size * floor(i / size);
      return min(max(t, F8::zero()), size - F8(1.0f));
    }
  }
}

// Texels at integer coordinates (x, y) of each lane's `level`, into out[4] (RGBA; fewer stored
// channels expand as grey, grey+alpha, RGB with alpha 1). Inactive lanes read texel 0.
inline void fetch(const TextureView& t, I8 level, F8 x, F8 y, F8 width, M8 active, F8 out[4]) {
  alignas(32) int32_t index[8], lv[8];
  const I8 texel = to_int(y) * to_int(width) + to_int(x);  // < 2^28
  select(active, texel, I8::zero()).store(index);
  select(active, level, I8::zero()).store(lv);
  alignas(32) float c[4][8];
  const int channels = t.channels;
  for (int k = 0; k < 8; ++k) {
    const uint16_t* p = t.texels[lv[k]] + static_cast<std::ptrdiff_t>(index[k]) * channels;
    if (channels == 4) {
      c[0][k] = p[0], c[1][k] = p[1], c[2][k] = p[2], c[3][k] = p[3];
    } else {
      const float g = p[0];
      c[0][k] = g;
      c[1][k] = channels >= 3 ? float(p[1]) : g;
      c[2][k] = channels >= 3 ? float(p[2]) : g;
      c[3][k] = channels == 2 ? float(p[1]) : 65535.0f;
    }
  }
  for (int i = 0; i < 4; ++i) out[i] = F8::load(c[i]) * F8(1.0f / 65535.0f);
}

inline F8 lerp(F8 a, F8 b, F8 f) { return fma(f, b - a, a); }

// Nearest or bilinear sample of each lane's `level` at uv; `linear` selects bilinear per lane.
inline void sample_level(const TextureView& t, I8 level, F8 u, F8 v, M8 linear, M8 active,
                         F8 out[4]) {
  const F8 w = gather(t.width, level), h = gather(t.height, level);
  const F8 su = u * w, sv = v * h;
  const F8 xl = su - F8(0.5f), yl = sv - F8(0.5f);
  const F8 x0 = floor(select(linear, xl, su)), y0 = floor(select(linear, yl, sv));
  const F8 fx = mask_to_zero(linear, xl - x0), fy = mask_to_zero(linear, yl - y0);
  const Sampler& s = t.sampler;
  const F8 xa = wrap(x0, w, s.wrap_s), ya = wrap(y0, h, s.wrap_t);
  fetch(t, level, xa, ya, w, active, out);
  if (none(linear & active)) return;
  const F8 xb = wrap(x0 + F8(1.0f), w, s.wrap_s), yb = wrap(y0 + F8(1.0f), h, s.wrap_t);
  F8 t10[4], t01[4], t11[4];
  fetch(t, level, xb, ya, w, active, t10);
  fetch(t, level, xa, yb, w, active, t01);
  fetch(t, level, xb, yb, w, active, t11);
  for (int c = 0; c < 4; ++c) out[c] = lerp(lerp(out[c], t10[c], fx), lerp(t01[c], t11[c], fx), fy);
}

}  // namespace texture_detail

// The level of detail lambda per lane from the uv derivatives per pixel (in uv units); -inf-like
// (-126) where the derivatives vanish.
inline F8 texture_lod(const TextureView& t, F8 dudx, F8 dvdx, F8 dudy, F8 dvdy) {
  const F8 w(t.width[0]), h(t.height[0]);
  const F8 ax = dudx * w, bx = dvdx * h, ay = dudy * w, by = dvdy * h;
  const F8 rho2 = max(fma(ax, ax, bx * bx), fma(ay, ay, by * by));
  const F8 safe = select(rho2 > F8(0x1p-120f), min(rho2, F8(0x1p120f)), F8(0x1p-120f));
  return F8(0.5f) * texture_detail::log2_approx(safe);
}

// Samples `t` at uv (glTF convention: origin top-left) with level of detail `lod` (texture_lod)
// for the lanes in `active`; out = RGBA in [0, 1].
inline void sample_texture(const TextureView& t, F8 u, F8 v, F8 lod, M8 active, F8 out[4]) {
  using namespace texture_detail;
  using Filter = Sampler::Filter;
  const Sampler& s = t.sampler;
  const M8 minify = lod > F8::zero();
  const M8 mag_linear = M8(s.mag_filter == Filter::linear);
  const M8 min_linear = M8(s.min_filter == Filter::linear);
  const M8 linear = (minify & min_linear) | andnot(mag_linear, minify);
  if (t.num_levels <= 1) {
    sample_level(t, I8::zero(), u, v, linear, active, out);
    return;
  }
  const F8 last = F8(float(t.num_levels - 1));
  const F8 lambda = min(max(lod, F8::zero()), last);
  if (s.mip_filter == Filter::nearest) {
    // GL: level ceil(lambda + 1/2) - 1, i.e. round half down.
    const I8 level = to_int(ceil(lambda + F8(0.5f)) - F8(1.0f));
    sample_level(t, max(level, I8::zero()), u, v, linear, active, out);
    return;
  }
  const F8 l0 = floor(lambda);
  const F8 f = lambda - l0;
  const I8 level0 = to_int(l0);
  sample_level(t, level0, u, v, linear, active, out);
  const M8 blend = active & (f > F8::zero());
  if (none(blend)) return;
  F8 next[4];
  sample_level(t, min(level0 + I8(1), I8(t.num_levels - 1)), u, v, linear, blend, next);
  for (int c = 0; c < 4; ++c) out[c] = select(blend, texture_detail::lerp(out[c], next[c], f), out[c]);
}

}  // namespace specula

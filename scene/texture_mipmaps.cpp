// Mip levels (contract in texture_mipmaps.h and at Texture::mip_levels).
//
// Each level is computed from the stored unorm16 texels of the level above it, exactly in
// integers: a source texel's weight under a destination footprint is an integer W_x * W_y (see
// Footprint), so a destination texel is N / D with D the product of the per-axis weight totals;
// it is rounded to nearest, ties up: floor((N + floor(D / 2)) / D).
#include "scene/texture_mipmaps.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numeric>

namespace specula {
namespace {

// Integer weights of source texels [first, first + count) under destination texel i when `from`
// texels shrink to `to` = max(1, from / 2): the overlaps of the footprint [i from, (i + 1) from)
// with source texel s = [s to, (s + 1) to), divided by g = gcd(from, to) (every boundary is a
// multiple of g). The weights sum to from / g; count <= 3 (a footprint is at most 3 texels long).
struct Footprint {
  int first = 0, count = 0;
  std::array<uint32_t, 3> weights{};
};
struct Footprints {
  std::vector<Footprint> texels;
  uint32_t total = 0;  // from / g, the sum of each footprint's weights
};
Footprints footprints(int from, int to) {
  const int64_t g = std::gcd(from, to);
  Footprints out{std::vector<Footprint>(static_cast<size_t>(to)), uint32_t(from / g)};
  for (int i = 0; i < to; ++i) {
    const int64_t a = int64_t(i) * from, b = int64_t(i + 1) * from;
    Footprint& f = out.texels[size_t(i)];
    f.first = int(a / to);
    for (int64_t s = f.first; s < from && s * to < b && f.count < 3; ++s, ++f.count)
      f.weights[size_t(f.count)] = uint32_t((std::min(b, (s + 1) * to) - std::max(a, s * to)) / g);
  }
  return out;
}

// Row sums of source row `in` (c channels) under the footprints fx: at most 16384 * 65535.
void sum_row(const uint16_t* in, int c, const std::vector<Footprint>& fx, uint32_t* out) {
  for (size_t x = 0; x < fx.size(); ++x) {
    const Footprint& f = fx[x];
    const uint16_t* s = in + size_t(f.first) * c;
    for (int ch = 0; ch < c; ++ch) {
      uint32_t sum = 0;
      for (int k = 0; k < f.count; ++k) sum += f.weights[size_t(k)] * s[k * c + ch];
      out[x * c + ch] = sum;
    }
  }
}

// N / D rounded to nearest, ties up, by a shift where D is a power of two.
void store_rounded(const uint64_t* sums, size_t count, uint64_t den, uint16_t* out) {
  if (std::has_single_bit(den)) {
    const int shift = std::countr_zero(den);
    for (size_t i = 0; i < count; ++i) out[i] = uint16_t((sums[i] + den / 2) >> shift);
  } else {
    for (size_t i = 0; i < count; ++i) out[i] = uint16_t((sums[i] + den / 2) / den);
  }
}

// The area average of `src` (width x height, `c` channels) at max(1, width/2) x
// max(1, height/2), separably: per destination row, the row sums of its (at most 3) source rows,
// then their weighted sum in uint64.
TextureLevel downsample(int width, int height, int c, const std::vector<uint16_t>& src) {
  const int w = std::max(1, width / 2), h = std::max(1, height / 2);
  const Footprints fx = footprints(width, w), fy = footprints(height, h);
  const uint64_t den = uint64_t(fx.total) * fy.total;
  const size_t row = size_t(w) * c;
  TextureLevel level{w, h, std::vector<uint16_t>(size_t(w) * h * c)};
  std::vector<uint32_t> rows(3 * row);
  std::vector<uint64_t> sums(row);
  for (int y = 0; y < h; ++y) {
    const Footprint& f = fy.texels[size_t(y)];
    for (int k = 0; k < f.count; ++k)
      sum_row(src.data() + size_t(f.first + k) * width * c, c, fx.texels, rows.data() + size_t(k) * row);
    for (size_t i = 0; i < row; ++i) {
      uint64_t sum = 0;
      for (int k = 0; k < f.count; ++k) sum += uint64_t(f.weights[size_t(k)]) * rows[size_t(k) * row + i];
      sums[i] = sum;
    }
    store_rounded(sums.data(), row, den, level.texels.data() + size_t(y) * row);
  }
  return level;
}

uint16_t to_unorm16(float v) { return uint16_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 65535.0f)); }

// Renormalises xyz (stored as (n + 1) / 2) and writes |n| (at most 1) of the averaged normal into
// alpha, in float.
void renormalise_normals(std::vector<uint16_t>& texels) {
  constexpr float kToUnit = 2.0f / 65535.0f;
  for (size_t t = 0; t < texels.size(); t += 4) {
    float n[3];
    for (int i = 0; i < 3; ++i) n[i] = float(texels[t + size_t(i)]) * kToUnit - 1.0f;
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 1e-12f)
      for (int i = 0; i < 3; ++i) texels[t + size_t(i)] = to_unorm16((n[i] / len + 1.0f) * 0.5f);
    texels[t + 3] = to_unorm16(len);
  }
}

// Fraction of texels whose alpha (unorm16) times `scale` is at least `cutoff`.
double coverage(const std::vector<uint16_t>& texels, double scale, double cutoff) {
  size_t above = 0, count = 0;
  for (size_t t = 3; t < texels.size(); t += 4, ++count)
    if (texels[t] / 65535.0 * scale >= cutoff) ++above;
  return count ? double(above) / double(count) : 0.0;
}

// Scales alpha so that coverage matches `target` (bisection on the scale).
void preserve_coverage(std::vector<uint16_t>& texels, double target, double cutoff) {
  double lo = 0.0, hi = 4.0;
  for (int i = 0; i < 24; ++i) {
    const double mid = 0.5 * (lo + hi);
    (coverage(texels, mid, cutoff) < target ? lo : hi) = mid;
  }
  for (size_t t = 3; t < texels.size(); t += 4)
    texels[t] = uint16_t(std::lround(std::min(1.0, texels[t] / 65535.0 * hi) * 65535.0));
}

}  // namespace

void build_texture_mipmaps(Texture& texture, MipContent content, float alpha_cutoff) {
  texture.mip_levels.clear();
  if (texture.width <= 0 || texture.height <= 0) return;
  const bool normals = content == MipContent::normal_map && texture.channels == 4;
  const bool masked = content == MipContent::alpha_coverage && texture.channels == 4;
  if (normals)
    for (size_t t = 3; t < texture.texels.size(); t += 4) texture.texels[t] = 65535;
  const double target = masked ? coverage(texture.texels, 1.0, alpha_cutoff) : 0.0;
  int levels = 0;
  for (int w = texture.width, h = texture.height; w > 1 || h > 1; w = std::max(1, w / 2), h = std::max(1, h / 2))
    ++levels;
  texture.mip_levels.reserve(size_t(levels));
  const TextureLevel* above = nullptr;
  for (int l = 0; l < levels; ++l) {
    TextureLevel level = above ? downsample(above->width, above->height, texture.channels, above->texels)
                               : downsample(texture.width, texture.height, texture.channels, texture.texels);
    if (normals) renormalise_normals(level.texels);
    if (masked) preserve_coverage(level.texels, target, alpha_cutoff);
    texture.mip_levels.push_back(std::move(level));
    above = &texture.mip_levels.back();
  }
}

void build_mipmaps(Texture& texture) { build_texture_mipmaps(texture, MipContent::color); }

}  // namespace specula

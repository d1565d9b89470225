// Mip levels (contract in texture_mipmaps.h and at Texture::mip_levels).
//
// Each level is computed from the stored unorm16 texels of the level above it, exactly in
// integers: a source texel's weight under a destination footprint is an integer overlap W with
// sum W = source size per axis, so a destination texel is N / D with D = from_w * from_h; it is
// rounded to nearest, ties up: (N + D / 2) / D.
#include "scene/texture_mipmaps.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace specula {
namespace {

// Integer weights of source texels [first, first + 3) under destination texel i when `from`
// texels shrink to `to` = max(1, from / 2): the footprint [i from, (i + 1) from) measured in
// units where source texel s is [s to, (s + 1) to). The weights sum to `from`; at most 3 are
// non-zero (the footprint is at most 3 source texels long).
struct Footprint {
  int first = 0;
  std::array<uint32_t, 3> weights{};
};
std::vector<Footprint> footprints(int from, int to) {
  std::vector<Footprint> out(static_cast<size_t>(to));
  for (int i = 0; i < to; ++i) {
    const int64_t a = int64_t(i) * from, b = int64_t(i + 1) * from;
    Footprint& f = out[size_t(i)];
    f.first = int(a / to);
    for (int k = 0; k < 3; ++k) {
      const int64_t s = f.first + k;
      const int64_t lo = std::max(a, s * to), hi = std::min(b, (s + 1) * to);
      f.weights[size_t(k)] = s < from && hi > lo ? uint32_t(hi - lo) : 0u;
    }
  }
  return out;
}

// The area average of `src` (w x h, `c` channels) at max(1, w/2) x max(1, h/2), separably:
// rows first into uint32 sums (at most 16384 * 65535), then columns into uint64.
TextureLevel downsample(int width, int height, int c, const std::vector<uint16_t>& src) {
  const int w = std::max(1, width / 2), h = std::max(1, height / 2);
  const std::vector<Footprint> fx = footprints(width, w), fy = footprints(height, h);
  std::vector<uint32_t> rows(size_t(w) * height * c);
  for (int y = 0; y < height; ++y) {
    const uint16_t* in = src.data() + size_t(y) * width * c;
    uint32_t* out = rows.data() + size_t(y) * w * c;
    for (int x = 0; x < w; ++x) {
      const Footprint& f = fx[size_t(x)];
      const uint16_t* s = in + size_t(f.first) * c;
      const int count = f.first + 3 <= width ? 3 : width - f.first;
      for (int ch = 0; ch < c; ++ch) {
        uint32_t sum = 0;
        for (int k = 0; k < count; ++k) sum += f.weights[size_t(k)] * s[k * c + ch];
        out[size_t(x) * c + ch] = sum;
      }
    }
  }
  const uint64_t den = uint64_t(width) * uint64_t(height);
  TextureLevel level{w, h, std::vector<uint16_t>(size_t(w) * h * c)};
  const size_t row = size_t(w) * c;
  std::vector<uint64_t> sums(row);
  for (int y = 0; y < h; ++y) {
    const Footprint& f = fy[size_t(y)];
    std::fill(sums.begin(), sums.end(), 0);
    for (int k = 0; k < 3 && f.first + k < height; ++k) {
      const uint64_t weight = f.weights[size_t(k)];
      const uint32_t* in = rows.data() + size_t(f.first + k) * row;
      for (size_t i = 0; i < row; ++i) sums[i] += weight * in[i];
    }
    uint16_t* out = level.texels.data() + size_t(y) * row;
    for (size_t i = 0; i < row; ++i) out[i] = uint16_t((sums[i] + den / 2) / den);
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

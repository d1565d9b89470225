// Mip levels (contract in texture_mipmaps.h and at Texture::mip_levels).
#include "scene/texture_mipmaps.h"

#include <algorithm>
#include <cmath>

namespace specula {
namespace {

// One level in doubles, values in [0, 1].
struct LevelD {
  int width = 0, height = 0, channels = 0;
  std::vector<double> v;
};

LevelD to_double(int width, int height, int channels, const std::vector<uint16_t>& texels) {
  LevelD l{width, height, channels, std::vector<double>(texels.size())};
  for (size_t i = 0; i < texels.size(); ++i) l.v[i] = texels[i] / 65535.0;
  return l;
}

std::vector<uint16_t> to_unorm16(const LevelD& l) {
  std::vector<uint16_t> out(l.v.size());
  for (size_t i = 0; i < l.v.size(); ++i)
    out[i] = uint16_t(std::lround(std::clamp(l.v[i], 0.0, 1.0) * 65535.0));
  return out;
}

// Weights of source texels [first, first + count) under destination texel i when `from` texels
// shrink to `to` (to <= from): the footprint [i from/to, (i+1) from/to), normalised.
struct Footprint {
  int first = 0;
  std::vector<double> weights;
};
std::vector<Footprint> footprints(int from, int to) {
  std::vector<Footprint> out(static_cast<size_t>(to));
  const double scale = double(from) / to;
  for (int i = 0; i < to; ++i) {
    const double a = i * scale, b = (i + 1) * scale;
    Footprint& f = out[size_t(i)];
    f.first = int(std::floor(a));
    for (int s = f.first; s < from && s < b; ++s)
      f.weights.push_back((std::min<double>(s + 1, b) - std::max<double>(s, a)) / scale);
  }
  return out;
}

// The area average of `src` at half its size (rounded down, at least 1), separably.
LevelD downsample(const LevelD& src) {
  const int w = std::max(1, src.width / 2), h = std::max(1, src.height / 2), c = src.channels;
  const std::vector<Footprint> fx = footprints(src.width, w), fy = footprints(src.height, h);
  LevelD rows{w, src.height, c, std::vector<double>(size_t(w) * src.height * c, 0.0)};
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < w; ++x)
      for (size_t k = 0; k < fx[size_t(x)].weights.size(); ++k)
        for (int ch = 0; ch < c; ++ch)
          rows.v[(size_t(y) * w + x) * c + ch] +=
              fx[size_t(x)].weights[k] * src.v[(size_t(y) * src.width + fx[size_t(x)].first + k) * c + ch];
  LevelD out{w, h, c, std::vector<double>(size_t(w) * h * c, 0.0)};
  for (int y = 0; y < h; ++y)
    for (size_t k = 0; k < fy[size_t(y)].weights.size(); ++k)
      for (int x = 0; x < w; ++x)
        for (int ch = 0; ch < c; ++ch)
          out.v[(size_t(y) * w + x) * c + ch] +=
              fy[size_t(y)].weights[k] * rows.v[((fy[size_t(y)].first + k) * size_t(w) + x) * c + ch];
  return out;
}

// Renormalises xyz (stored as (n + 1) / 2) and writes |averaged n| (at most 1) into alpha.
void renormalise_normals(LevelD& l) {
  for (size_t t = 0; t < l.v.size(); t += size_t(l.channels)) {
    double n[3];
    for (int i = 0; i < 3; ++i) n[i] = 2.0 * l.v[t + i] - 1.0;
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 1e-12)
      for (int i = 0; i < 3; ++i) l.v[t + i] = (n[i] / len + 1.0) * 0.5;
    l.v[t + 3] = std::min(len, 1.0);
  }
}

double coverage(const LevelD& l, double scale, double cutoff) {
  size_t above = 0, count = 0;
  for (size_t t = 3; t < l.v.size(); t += size_t(l.channels), ++count)
    if (l.v[t] * scale >= cutoff) ++above;
  return count ? double(above) / double(count) : 0.0;
}

// Scales alpha so that coverage matches `target` (bisection on the scale).
void preserve_coverage(LevelD& l, double target, double cutoff) {
  double lo = 0.0, hi = 4.0;
  for (int i = 0; i < 24; ++i) {
    const double mid = 0.5 * (lo + hi);
    (coverage(l, mid, cutoff) < target ? lo : hi) = mid;
  }
  for (size_t t = 3; t < l.v.size(); t += size_t(l.channels)) l.v[t] = std::min(1.0, l.v[t] * hi);
}

}  // namespace

void build_texture_mipmaps(Texture& texture, MipContent content, float alpha_cutoff) {
  texture.mip_levels.clear();
  if (texture.width <= 0 || texture.height <= 0) return;
  LevelD level = to_double(texture.width, texture.height, texture.channels, texture.texels);
  const bool normals = content == MipContent::normal_map && texture.channels == 4;
  const bool masked = content == MipContent::alpha_coverage && texture.channels == 4;
  if (normals) {
    for (size_t t = 3; t < level.v.size(); t += 4) level.v[t] = 1.0;
    texture.texels = to_unorm16(level);
  }
  const double target = masked ? coverage(level, 1.0, alpha_cutoff) : 0.0;
  while (level.width > 1 || level.height > 1) {
    level = downsample(level);
    if (normals) renormalise_normals(level);
    if (masked) preserve_coverage(level, target, alpha_cutoff);
    texture.mip_levels.push_back({level.width, level.height, to_unorm16(level)});
  }
}

void build_mipmaps(Texture& texture) { build_texture_mipmaps(texture, MipContent::color); }

}  // namespace specula

// Viewport transform and snapping: clip space -> screen space, each vertex snapped ONCE to 24.8
// signed fixed point (8 sub-pixel bits) in sample units (docs/design.md "Rasterization").
//
// Screen space: origin at the top-left corner of the sample grid, +x right, +y DOWN (the y-flip
// happens here), sample centres at (x + 1/2, y + 1/2). Reversed-Z depth = (w - z) / (2w): 1 at
// the near plane, 0 at the far plane (or at infinity).
//
// This is the single definition of a snapped vertex: the fast path and the test oracle both call
// snap_vertex(), so both see bit-identical fixed-point vertices.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>

namespace specula::raster {

inline constexpr int kSubpixelBits = 8;                 // 24.8 fixed point
inline constexpr int kSubpixelOne = 1 << kSubpixelBits;  // 256 = one sample
inline constexpr int kGuardBand = 32768;  // |screen x|, |screen y| <= this many samples

// The sample grid a frame rasterizes: width x height samples (output pixels x ssaa).
struct Viewport {
  int width = 1, height = 1;
};

// A plain 16-byte record (no initialisers: arrays of them are left uninitialised until written;
// setup loads a vertex as one four-field record, lanes gather_records4).
struct SnappedVertex {
  int32_t x, y;  // 24.8 fixed point, sample units; |x|, |y| <= kGuardBand * 256 + 1
  float depth;   // reversed-Z, (w - z) / (2w)
  float inv_w;   // 1 / w, w > 0
};
static_assert(sizeof(SnappedVertex) == 16 && offsetof(SnappedVertex, y) == 4 &&
              offsetof(SnappedVertex, depth) == 8 && offsetof(SnappedVertex, inv_w) == 12);

// Screen position of a clip-space vertex with w > 0 inside the guard band (see raster/clip.h):
// X = round_half_even(256 * (x/w + 1) * width / 2), Y = round_half_even(256 * (1 - y/w) * height / 2),
// computed in double (exact enough that the rounding is the only error that matters).
inline SnappedVertex snap_vertex(const glm::dvec4& clip, const Viewport& viewport) {
  // Round half to even for |v| < 2^51 without a libm call: adding 1.5 * 2^52 leaves no fraction
  // bits, so the FPU's default rounding does the work (exact under -ffp-contract=off).
  auto round_to_int = [](double v) {
    constexpr double kMagic = 6755399441055744.0;
    return static_cast<int32_t>((v + kMagic) - kMagic);
  };
  const double inv_w = 1.0 / clip.w;
  // Sample units times 256: (ndc + 1) * width/2 * 256 = ndc * width*128 + width*128.
  const double half_x = 128.0 * viewport.width, half_y = 128.0 * viewport.height;
  SnappedVertex v;
  v.x = round_to_int(clip.x * inv_w * half_x + half_x);
  v.y = round_to_int(half_y - clip.y * inv_w * half_y);
  v.depth = static_cast<float>((clip.w - clip.z) * 0.5 * inv_w);
  v.inv_w = static_cast<float>(inv_w);
  return v;
}

}  // namespace specula::raster

// Viewport transform and snapping: clip space -> screen space, each vertex snapped ONCE to 24.8
// signed fixed point (8 sub-pixel bits) in sample units (DESIGN.md "Rasterization").
//
// Screen space: origin at the top-left corner of the sample grid, +x right, +y DOWN (the y-flip
// happens here), sample centres at (x + 1/2, y + 1/2). Reversed-Z depth = (w - z) / (2w): 1 at
// the near plane, 0 at the far plane (or at infinity).
//
// This is the single definition of a snapped vertex: the fast path and the test oracle both call
// snap_vertex(), so both see bit-identical fixed-point vertices.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace specula::raster {

inline constexpr int kSubpixelBits = 8;                 // 24.8 fixed point
inline constexpr int kSubpixelOne = 1 << kSubpixelBits;  // 256 = one sample
inline constexpr int kGuardBand = 32768;  // |screen x|, |screen y| <= this many samples

// The sample grid a frame rasterizes: width x height samples (output pixels x ssaa).
struct Viewport {
  int width = 1, height = 1;
};

struct SnappedVertex {
  int32_t x = 0, y = 0;  // 24.8 fixed point, sample units; |x|, |y| <= kGuardBand * 256 + 1
  float depth = 0;       // reversed-Z, (w - z) / (2w)
  float inv_w = 0;       // 1 / w, w > 0
};

// Screen position of a clip-space vertex with w > 0 inside the guard band (see raster/clip.h):
// X = round_half_even(256 * (x/w + 1) * width / 2), Y = round_half_even(256 * (1 - y/w) * height / 2),
// computed in double (exact enough that the rounding is the only error that matters).
SnappedVertex snap_vertex(const glm::dvec4& clip, const Viewport& viewport);

}  // namespace specula::raster

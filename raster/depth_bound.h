// Hierarchical depth for the rasterization pass: per 8x8 block of a tile, a lower bound of the
// depths the tile's visibility buffer holds there, so that the 8x8 and span paths skip blocks a
// triangle cannot pass in, without evaluating a sample.
// Reversed-Z with the test z >= stored: stored depths only increase, so a bound once true stays
// true; paths that write depth without raising the bound (the small-triangle path, draws that
// discard) leave it valid, only less tight.
// Rejection: a block is skipped when the triangle's greatest computed z over the block's 64
// centres is < the bound (then z <= greatest < bound <= stored at every sample: every test fails).
// Raising: when a triangle covers all 64 samples of a block (no discard), every stored value
// becomes max(old, z) >= max(bound, least z over the block), the new bound.
// Both extremes are exact, not estimates: the rasterizer computes z = fma(zx, dx, fma(zy, dy, z0))
// with dx, dy exact (samples, see tile_raster.cpp). The inner g(dy) = fma(zy, dy, z0) is the
// rounding of a value monotone in dy, and rounding to nearest is monotone, so g is monotone in dy
// (up with the sign of zy); the outer fma is likewise monotone in dx for each g and nondecreasing
// in g. So over a block the greatest computed z is the expression at the corner with dx at its end
// in the direction of zx and dy at its end in the direction of zy, and the least at the opposite
// corner (zx or zy = 0: either end). Flushing denormal results or inputs to zero (the benchmarks
// and renders run so) keeps each step monotone. A NaN plane gives NaN corners: no compare is
// true, nothing is skipped or raised.
// Source: N. Greene, M. Kass, G. Miller, "Hierarchical Z-buffer visibility", SIGGRAPH 1993; the
// per-tile form as in Intel's Masked Software Occlusion Culling (J. Hasselgren et al., 2016).
#pragma once

#include "raster/frame.h"
#include "raster/snap.h"
#include "raster/triangle_setup.h"
#include "shading/lanes.h"

namespace specula::raster {

inline constexpr int kBoundBlocksPerRow = kTileSize / 8;  // 8: one F8 per block row
inline constexpr int kBoundBlocks = kBoundBlocksPerRow * kBoundBlocksPerRow;

// The least and greatest z of one triangle's depth plane over 8x8 blocks.
struct BlockDepthRange {
  F8 zx, zy, z0;
  F8 x_hi, x_lo;     // offset (0 or 7 samples) of the corner of greatest / least z in x
  float y_hi, y_lo;  // the same in y
  BlockDepthRange(F8 plane_zx, F8 plane_zy, F8 plane_z0, float zx_scalar, float zy_scalar)
      : zx(plane_zx), zy(plane_zy), z0(plane_z0) {
    const float xh = zx_scalar > 0.0f ? 7.0f : 0.0f, yh = zy_scalar > 0.0f ? 7.0f : 0.0f;
    x_hi = F8(xh), x_lo = F8(7.0f - xh), y_hi = yh, y_lo = 7.0f - yh;
  }
  // dx: per lane, dx of a block's first sample column; dy: dy of the block row's first sample row.
  // The offsets keep dx, dy exact (integers + the same fraction), as the rasterizer's.
  F8 greatest(F8 dx, float dy) const { return fma(zx, dx + x_hi, fma(zy, F8(dy + y_hi), z0)); }
  F8 least(F8 dx, float dy) const { return fma(zx, dx + x_lo, fma(zy, F8(dy + y_lo), z0)); }
};

// The greatest z the rasterizer computes for t over the samples [x0, x1) x [y0, y1) (non-empty),
// in every lane: at the corner in the direction of zx and zy, dx and dy exact as in
// visibility_writer.h.
inline F8 greatest_z(const RasterTriangle& t, int x0, int x1, int y0, int y1) {
  const float x = static_cast<float>(t.zx > 0.0f ? x1 - 1 : x0), y = static_cast<float>(t.zy > 0.0f ? y1 - 1 : y0);
  const float vx = static_cast<float>(t.x[0]) * (1.0f / kSubpixelOne), vy = static_cast<float>(t.y[0]) * (1.0f / kSubpixelOne);
  return fma(F8(t.zx), F8((x + 0.5f) - vx), fma(F8(t.zy), F8((y + 0.5f) - vy), F8(t.z0)));
}

// Whether no sample of [x0, x1) x [y0, y1) (tile-relative samples, non-empty) can pass: the
// triangle's greatest z over them (all lanes) is below the bound of every block they touch.
inline bool hidden_behind_bounds(const float* depth_bound, F8 greatest, int x0, int x1, int y0, int y1) {
  const unsigned cols = ((2u << ((x1 - 1) >> 3)) - 1) & ~((1u << (x0 >> 3)) - 1);
  unsigned hidden = cols;
  for (int r = y0 >> 3; r <= (y1 - 1) >> 3; ++r)
    hidden &= (greatest < F8::load(depth_bound + kBoundBlocksPerRow * r)).bits();
  return hidden == cols;
}

// Lanes whose bound rises to `least` (covered blocks): max(bound, least), NaN leaving bound.
inline F8 raised_bound(F8 bound, F8 least, M8 covered) {
  return select(covered & (least > bound), least, bound);
}

}  // namespace specula::raster

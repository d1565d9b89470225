// Which triangles the rasterization pass draws with the small-triangle block test instead of
// the span walk, and why their edge functions fit int32 lanes.
// Block test: E(X, Y) = a X + b Y + c (triangle_setup.h: 1/65536 sample^2) evaluated at every
// sample centre of the triangle's sample box in 8x1 blocks aligned to 8 samples, E >= 0 for all
// three edges = covered. Exactly the same predicate as the span walk, without its divisions; the
// way Intel's Masked Software Occlusion Culling and llvmpipe get their small-triangle speed.
// Source: J. Pineda, SIGGRAPH 1988; N. Capens, "Advanced rasterization", 2004 (block tests).
#pragma once

#include <algorithm>
#include <cstdint>

#include "raster/triangle_setup.h"

namespace specula::raster {

// Largest |a|, |b| (24.8, so 64 samples) of a block-path triangle: its vertex box is at most
// 64 x 64 samples, because the box's width is max |b| and its height max |a| over the edges.
inline constexpr int32_t kBlockMaxExtent = 64 << 8;

// |E| at any sample the block path evaluates: a centre at most 8 samples (block alignment and
// the last block) outside the vertex box in x, inside it in y, so relative to either endpoint
// |X - Xi| <= L + 2^11 and |Y - Yi| <= L with L = kBlockMaxExtent = 2^14, and
// |E| <= L (L + 2^11) + L L + 1 < 2^30; the per-row and per-block steps (256 |b|, 2048 |a|
// <= 2^25) stepped once past the end stay below 2^31.
inline constexpr int64_t kBlockEdgeBound =
    int64_t{kBlockMaxExtent} * (kBlockMaxExtent + 2048) + int64_t{kBlockMaxExtent} * kBlockMaxExtent + 1;
static_assert(kBlockEdgeBound + 2 * (int64_t{2048} * kBlockMaxExtent) < (int64_t{1} << 31));

inline bool uses_block_path(const RasterTriangle& t) {
  int32_t extent = 0;  // |a|, |b| <= 2^24 + 2: no overflow in the negation
  for (int k = 0; k < 3; ++k) extent = std::max({extent, t.a[k], -t.a[k], t.b[k], -t.b[k]});
  return extent <= kBlockMaxExtent;
}

}  // namespace specula::raster

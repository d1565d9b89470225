// Which triangles the rasterization pass draws with block tests of the edge functions instead of
// the span walk, and why their edge functions fit int32 lanes.
// Block test: E(X, Y) = a X + b Y + c (triangle_setup.h: 1/65536 sample^2) evaluated at sample
// centres in 8x1 blocks aligned to 8 samples, E >= 0 for all three edges = covered. Exactly the
// same predicate as the span walk, without its divisions; the way Intel's Masked Software
// Occlusion Culling and llvmpipe get their small-triangle speed. Two paths: small triangles
// (vertex box <= 64 samples) walk every block of their box, up to 3 per row (horizontal edges are
// not tested: setup decided their rows; lanes that the tile cuts off get E = -2^30 on one edge,
// whose range tile_raster.cpp states); medium ones (<= 128 samples) classify 8x8 blocks first.
// Source: J. Pineda, SIGGRAPH 1988; N. Capens, "Advanced rasterization", 2004 (block tests).
#pragma once

#include <algorithm>
#include <cstdint>

#include "raster/triangle_setup.h"

namespace specula::raster {

// Largest vertex box side (24.8, so 64 samples) of a block-path triangle; it bounds |a| and |b|
// of every edge (a and b are differences of vertex coordinates).
inline constexpr int32_t kBlockMaxExtent = 64 << 8;

// |E| at any sample the block path evaluates: a centre at most 8 samples (block alignment and
// the last block) outside the vertex box in x, inside it in y, so relative to either endpoint
// |X - Xi| <= L + 2^11 and |Y - Yi| <= L with L = kBlockMaxExtent = 2^14, and
// |E| <= L (L + 2^11) + L L + 1 < 2^30; the per-row and per-block steps (256 |b|, 2048 |a|
// <= 2^25) stepped once past the end stay below 2^31.
inline constexpr int64_t kBlockEdgeBound =
    int64_t{kBlockMaxExtent} * (kBlockMaxExtent + 2048) + int64_t{kBlockMaxExtent} * kBlockMaxExtent + 1;
static_assert(kBlockEdgeBound + 2 * (int64_t{2048} * kBlockMaxExtent) < (int64_t{1} << 31));

// Medium triangles (vertex box side up to 128 samples) take 8x8 blocks instead: each block of the
// tile's part of the box is classified by the least and greatest E of every edge over its 64
// centres (at two corners); a block outside an edge is skipped, a block inside all three is
// written without edge tests, the others test per 8x1 row as above.
inline constexpr int32_t kBlock8x8MaxExtent = 128 << 8;

// |E| at any point the 8x8 path evaluates (block corners, row samples, a row step past the last
// row): E_k(P) = cross(Vj - Vi, P - Vi) is twice the area of the triangle (Vi, Vj, P), and a
// triangle inside a W x H box has at most half its area, so |E| <= W H + 1 (bias) for P in the
// vertex box (W, H <= L = 2^15). Every point evaluated lies within 16 samples (2^12) of the box
// in x and in y (blocks start at most 7 samples before the box and end at most 7 after it, lanes
// past the last block column repeat it, and the corners are stepped once past the last block
// row), and |a|, |b| <= L, so |E| <= L^2 + 1 + 2 L 2^12 < 2^31.
inline constexpr int64_t kBlock8x8EdgeBound =
    int64_t{kBlock8x8MaxExtent} * kBlock8x8MaxExtent + 1 + 2 * int64_t{kBlock8x8MaxExtent} * 4096;
static_assert(kBlock8x8EdgeBound < (int64_t{1} << 31));

// The larger side of the triangle's vertex box, 24.8.
inline int32_t vertex_box_extent(const RasterTriangle& t) {
  // |coordinates| <= 2^23 + 1: the differences do not overflow.
  const int32_t width = std::max({t.x[0], t.x[1], t.x[2]}) - std::min({t.x[0], t.x[1], t.x[2]});
  const int32_t height = std::max({t.y[0], t.y[1], t.y[2]}) - std::min({t.y[0], t.y[1], t.y[2]});
  return std::max(width, height);
}

}  // namespace specula::raster

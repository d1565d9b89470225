// The raster pass's path for small triangles (vertex box side <= kBlockMaxExtent, 64 samples):
// the three edge functions in int32 lanes over 8x1 blocks aligned to 8 samples, every block of the
// tile's part of the box (block_raster.h states the ranges). Internal to tile_raster.cpp.
#pragma once

#include <cassert>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include "raster/block_raster.h"
#include "raster/visibility_writer.h"

namespace specula::raster {

// A triangle's first 8 dwords in lanes: its vertices X0 X1 X2 Y0 Y1 Y2 (24.8), then its sample box
// (int16 pairs, not used from here).
inline I8 vertex_lanes(const RasterTriangle& t) {
  return I8::load(reinterpret_cast<const int32_t*>(&t));  // 64-byte aligned
}

// Lanes of vertex_lanes: edge k's start vertex (k+1)%3 and end vertex (k+2)%3 in lane k < 3, which
// is also the next and the previous vertex of vertex k, for x (lanes 0..2) and y (3..5).
alignas(32) inline constexpr int32_t kEdgeStart[8] = {1, 2, 0, 4, 5, 3, 0, 0};
alignas(32) inline constexpr int32_t kEdgeEnd[8] = {2, 0, 1, 5, 3, 4, 0, 0};
alignas(32) inline constexpr int32_t kEdgeStartY[8] = {4, 5, 3, 3, 3, 3, 3, 3};
alignas(32) inline constexpr int32_t kEdgeEndY[8] = {5, 3, 4, 3, 3, 3, 3, 3};

// vertex_box_extent(t) from vertex_lanes(t): the larger side of the vertex box, 24.8.
inline int32_t vertex_box_extent(I8 vertices) {
  const I8 next = permute(vertices, I8::load(kEdgeStart)), last = permute(vertices, I8::load(kEdgeEnd));
  const I8 side = max(max(vertices, next), last) - min(min(vertices, next), last);  // 0: width, 3: height
  return max(side, permute(side, I8(3)))[0];
}

// The three edges of vertex_lanes(t) at once, edge k in lane k (lanes 3..7 unused), as
// edge_from_vertex: from vertex i = (k+1)%3 to j = (k+2)%3, a = Yi - Yj, b = Xj - Xi, and e = E at
// the 24.8 point (X, Y), E = a (X - Xi) + b (Y - Yi) - bias (1/65536 sample^2), bias 0 on top and
// left edges (a > 0, or a = 0 and b > 0), else 1. int32 wraps where E does not fit: the caller
// keeps (X, Y) where it does (block_raster.h).
struct EdgeLanes {
  I8 a, b, e;
};
inline EdgeLanes edge_lanes(I8 vertices, int32_t X, int32_t Y) {
  const I8 xi = permute(vertices, I8::load(kEdgeStart)), yi = permute(vertices, I8::load(kEdgeStartY));
  const I8 a = yi - permute(vertices, I8::load(kEdgeEndY));
  const I8 b = permute(vertices, I8::load(kEdgeEnd)) - xi;
  const M8 top_left = (a > I8(0)) | ((a == I8(0)) & (b > I8(0)));
  return {a, b, a * (I8(X) - xi) + b * (I8(Y) - yi) - I8(1) - to_i8(top_left)};  // -1 + 1: top-left
}

// Draws small triangle t (vertices: vertex_lanes(t)) into the tile's part `box` of its sample box;
// returns its depth-test passes per lane.
template <RasterWrites kWrites>
[[gnu::always_inline]] inline I8 draw_small_triangle(const Frame::State& frame, const RasterTriangle& t, I8 vertices,
                       const TriangleInTile& box, const ShaderCalls& shader, TileWorker::State& w) {
  VisibilityWriter<kWrites> out(frame, t, shader, w, box);
  const int tx0 = box.tx0, ty0 = box.ty0, tx1 = box.tx1;
  const int x_min = box.x_min, x_max = box.x_max, y_first = box.y_first, y_last = box.y_last;
  const F8 zx = out.zx, zy = out.zy, z0 = out.z0;
  const float y0 = out.y0;
  const F8 nan(std::numeric_limits<float>::quiet_NaN());  // z of the samples to leave alone
  const int x_first = x_min & ~7;
  // The edges and E at the centre (X, Y) of sample (x_first, y_first). int32 is exact here
  // (block_raster.h: |E| < 2^30 at every sample the path evaluates; the cut lanes set to -2^30
  // below are the one exception, with their own range argument).
  const int32_t X = 256 * x_first + 128, Y = 256 * y_first + 128;  // 24.8 sample centre
  const EdgeLanes edges = edge_lanes(vertices, X, Y);
  const I8 a = edges.a;
  // Per edge: 256 a and 256 b (E per sample in x and in y) and E at the first sample.
  alignas(32) int32_t edge_a[8], edge_b[8], edge_e[8];
  (a << 8).store(edge_a), (edges.b << 8).store(edge_b), edges.e.store(edge_e);
  for (int k = 0; k < 3; ++k) {
    [[maybe_unused]] const EdgeFromVertex edge = edge_from_vertex(t, k);
    assert(std::abs(int64_t{edge.a} * (X - edge.xi) + int64_t{edge.b} * (Y - edge.yi)) < kBlockEdgeBound);
  }
  const F8 dx_first = out.dx_at(x_first);
  // The number of blocks per row is a template constant for the common small counts: a loop
  // exit that changes from triangle to triangle mispredicts.
  const int num_blocks = (x_max - x_first + 7) / 8;
  if (num_blocks <= 3) {
    // Each block keeps its own E vectors, stepped row by row. Lanes at or beyond x_max can be
    // inside the triangle only where the tile (or the grid) cuts it off: they start at E = -2^30
    // on one edge, which stays negative and in range over the at most 65 row steps of
    // |256 b| <= 2^22. A horizontal edge (a = 0) holds on every row of [y_first, y_last) (setup
    // decided those rows) and is not tested; a triangle has at most one.
    const unsigned horizontal = (a == I8(0)).bits() & 7u;
    const int h = __builtin_ctz(horizontal | 8u);  // 3: none
    const int edge_index[3] = {h == 0 ? 1 : 0, h <= 1 ? 2 : 1, 2};  // the edges but h, in order
    const int num_edges = horizontal != 0 ? 2 : 3;
    const M8 last_in = M8::first(x_max - (x_first + 8 * (num_blocks - 1)));
    const F8 dy_first((static_cast<float>(y_first) + 0.5f) - y0);  // exact, as in z_of_row
    auto rows = [&](auto fixed_edges, auto fixed_blocks) {
      constexpr int n = fixed_edges, blocks = fixed_blocks;
      I8 e[blocks][n], e_step[n];
      F8 dx[blocks];
      for (int k = 0; k < n; ++k) {
        const int j = edge_index[k];
        e_step[k] = I8(edge_b[j]);
        const I8 e_lanes = I8(edge_e[j]) + I8::step() * I8(edge_a[j]);
        for (int b = 0; b < blocks; ++b) e[b][k] = e_lanes + I8(8 * b * edge_a[j]);
      }
      e[blocks - 1][0] = select(last_in, e[blocks - 1][0], I8(-(1 << 30)));
      for (int b = 0; b < blocks; ++b) dx[b] = dx_first + F8(8.0f * static_cast<float>(b));  // exact, as stepping by 8
      F8 dy = dy_first;
      int i = (y_first - ty0) * kTileSize + (x_first - tx0);
      for (int y = y_first; y < y_last; ++y, i += kTileSize, dy += F8(1.0f)) {
        const F8 z_row = fma(zy, dy, z0);
        for (int b = 0; b < blocks; ++b) {
          // Covered: every E >= 0 (sign bits clear).
          I8 outside = e[b][0];
          for (int k = 1; k < n; ++k) outside = outside | e[b][k];
          out.write8_at(i + 8 * b, x_first + 8 * b, y, select_negative(outside, nan, fma(zx, dx[b], z_row)));
          for (int k = 0; k < n; ++k) e[b][k] += e_step[k];
        }
      }
    };
    auto by_count = [&](auto fixed_edges) {
      switch (num_blocks) {
        case 1: return rows(fixed_edges, std::integral_constant<int, 1>{});
        case 2: return rows(fixed_edges, std::integral_constant<int, 2>{});
        default: return rows(fixed_edges, std::integral_constant<int, 3>{});
      }
    };
    if (num_edges == 2)
      by_count(std::integral_constant<int, 2>{});
    else
      by_count(std::integral_constant<int, 3>{});
    return out.passed;
  }
  // Wider boxes (4 to 9 blocks): lanes at or beyond x_max are cut by a fourth function in the
  // sign test, x_max - 1 - x, where the tile cuts the triangle; without a cut the loop has no
  // mask.
  I8 e_row[3], e_step_x[3], e_step_y[3];
  for (int k = 0; k < 3; ++k) {
    e_row[k] = I8(edge_e[k]) + I8::step() * I8(edge_a[k]);
    e_step_x[k] = I8(8 * edge_a[k]);
    e_step_y[k] = I8(edge_b[k]);
  }
  auto rows = [&](auto cut_right) {
    const I8 cut_row = I8(x_max - 1 - x_first) - I8::step();
    for (int y = y_first; y < y_last; ++y) {
      I8 e0 = e_row[0], e1 = e_row[1], e2 = e_row[2], cut = cut_row;
      const F8 z_row = out.z_of_row(y);
      F8 dx = dx_first;
      for (int b = 0; b < num_blocks; ++b) {
        // Covered: every E >= 0 and left of the cut (sign bits clear).
        I8 outside = e0 | e1 | e2;
        if constexpr (cut_right) outside = outside | cut, cut -= I8(8);
        const int x = x_first + 8 * b;
        out.write8_at((y - ty0) * kTileSize + (x - tx0), x, y, select_negative(outside, nan, fma(zx, dx, z_row)));
        e0 += e_step_x[0], e1 += e_step_x[1], e2 += e_step_x[2];
        dx += F8(8.0f);
      }
      for (int k = 0; k < 3; ++k) e_row[k] += e_step_y[k];
    }
  };
  if (x_max == tx1)
    rows(std::true_type{});
  else
    rows(std::false_type{});
  return out.passed;
}

}  // namespace specula::raster

// The raster pass's path for small triangles (vertex box side <= kBlockMaxExtent, 64 samples):
// the three edge functions in int32 lanes over 8x1 blocks aligned to 8 samples, every block of the
// tile's part of the box (block_raster.h states the ranges). Internal to tile_raster.cpp.
#pragma once

#include <cassert>
#include <cstdint>
#include <cstdlib>
#include <type_traits>

#include "raster/block_raster.h"
#include "raster/visibility_writer.h"

namespace specula::raster {

// Draws small triangle t into the tile's part `box` of its sample box; returns its depth-test
// passes per lane.
template <bool kDiscard>
[[gnu::always_inline]] inline I8 draw_small_triangle(const Frame::State& frame, const RasterTriangle& t, const TriangleInTile& box,
                       const ShaderCalls& shader, TileWorker::State& w) {
  VisibilityWriter<kDiscard> out(frame, t, shader, w, box);
  const int tx0 = box.tx0, ty0 = box.ty0, tx1 = box.tx1;
  const int x_min = box.x_min, x_max = box.x_max, y_first = box.y_first, y_last = box.y_last;
  const F8 zx = out.zx, zy = out.zy, z0 = out.z0;
  const float y0 = out.y0;
  const int x_first = x_min & ~7;
  // Per edge: a, b and E at the first sample (x_first, y_first).
  int32_t edge_a[3], edge_b[3], edge_e[3];
  const int32_t X = 256 * x_first + 128, Y = 256 * y_first + 128;  // 24.8 sample centre
  for (int k = 0; k < 3; ++k) {
    // int32 is exact here (block_raster.h: |E| < 2^30 at every sample the path evaluates; the
    // cut lanes set to -2^30 below are the one exception, with their own range argument).
    const EdgeFromVertex edge = edge_from_vertex(t, k);
    assert(std::abs(int64_t{edge.a} * (X - edge.xi) + int64_t{edge.b} * (Y - edge.yi)) < kBlockEdgeBound);
    edge_a[k] = edge.a, edge_b[k] = edge.b;
    edge_e[k] = edge.a * (X - edge.xi) + edge.b * (Y - edge.yi) - edge.bias;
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
    int edge_index[3], num_edges = 0;
    for (int k = 0; k < 3; ++k) {
      edge_index[num_edges] = k;
      num_edges += edge_a[k] != 0;
    }
    const M8 last_in = M8::first(x_max - (x_first + 8 * (num_blocks - 1)));
    const F8 dy_first((static_cast<float>(y_first) + 0.5f) - y0);  // exact, as in z_of_row
    auto rows = [&](auto fixed_edges, auto fixed_blocks) {
      constexpr int n = fixed_edges, blocks = fixed_blocks;
      I8 e[blocks][n], e_step[n];
      F8 dx[blocks];
      for (int k = 0; k < n; ++k) {
        const int j = edge_index[k];
        e_step[k] = I8(256 * edge_b[j]);
        const I8 e_lanes = I8(edge_e[j]) + I8::step() * I8(256 * edge_a[j]);
        for (int b = 0; b < blocks; ++b) e[b][k] = e_lanes + I8(8 * 256 * b * edge_a[j]);
      }
      e[blocks - 1][0] = select(last_in, e[blocks - 1][0], I8(-(1 << 30)));
      for (int b = 0; b < blocks; ++b) dx[b] = dx_first + F8(8.0f * b);  // exact, as stepping by 8
      F8 dy = dy_first;
      int i = (y_first - ty0) * kTileSize + (x_first - tx0);
      for (int y = y_first; y < y_last; ++y, i += kTileSize, dy += F8(1.0f)) {
        const F8 z_row = fma(zy, dy, z0);
        for (int b = 0; b < blocks; ++b) {
          // Covered: every E >= 0 (sign bits clear).
          I8 outside = e[b][0];
          for (int k = 1; k < n; ++k) outside = outside | e[b][k];
          out.write8_at(i + 8 * b, x_first + 8 * b, y, nan_where_negative(fma(zx, dx[b], z_row), outside));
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
    e_row[k] = I8(edge_e[k]) + I8::step() * I8(256 * edge_a[k]);
    e_step_x[k] = I8(8 * 256 * edge_a[k]);
    e_step_y[k] = I8(256 * edge_b[k]);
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
        out.write8_at((y - ty0) * kTileSize + (x - tx0), x, y, nan_where_negative(fma(zx, dx, z_row), outside));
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

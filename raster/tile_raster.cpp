// Stage 2, per tile: scanline traversal of each binned triangle into the tile's visibility
// buffer (depth + triangle slot per sample), in submission order.
// Rows y in [y_begin, y_end) (horizontal edges already folded into them by setup); in each row the
// span [x_left, x_right) is exact: for a non-horizontal edge E = a X + b Y + c >= 0 at the sample
// centre X = 256x + 128 means, with N(y) = b (256y + 128) + c + 128a and D = 256|a|,
//   a > 0 (left edge):  x >= -floor(N / D)        a < 0 (right edge):  x < floor(N / D) + 1
// (this is [ceil(xl - 1/2), ceil(xr - 1/2)) with the top-left rule). floor(N / D) is walked from
// row to row as an exact quotient/remainder pair (N grows by 256b per row), so only the first row
// of a triangle in a tile divides. N, D are int64 (|N| < 2^51).
// Depth test and write: visibility_writer.h. Small triangles: small_triangle_raster.h; medium ones
// (8x8 blocks) and large ones (the span walk above) here.
// Source: the span walk as in C. Hecker, "Perspective texture mapping", Game Developer 1995 (the
// floor-divide stepper); edges and rule as in triangle_setup.h.
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include "raster/block_raster.h"
#include "raster/depth_bound.h"
#include "raster/fixed_point.h"
#include "raster/frame_state.h"
#include "raster/tile_buffers.h"
#include "raster/tile_passes.h"
#include "raster/small_triangle_raster.h"
#include "raster/visibility_writer.h"
#include "shading/lanes.h"

namespace specula::raster {

namespace {

// floor(N(y) / D) for one edge, stepped one row at a time; branch-free (the carry is data
// dependent and would mispredict).
struct EdgeWalk {
  int64_t q, r, dq, dr, d;
  void start(int64_t n, int64_t step, int64_t den) {
    d = den;
    q = floor_div(n, d);
    r = n - q * d;
    dq = floor_div(step, d);
    dr = step - dq * d;
  }
  void next_row() {
    q += dq;
    r += dr;
    const int64_t carry = -static_cast<int64_t>(r >= d);  // all ones when r >= d
    r -= carry & d;
    q -= carry;
  }
};

struct TileBounds {
  int x0, y0, x1, y1;  // samples [x0, x1) x [y0, y1)
};

// Draws medium triangle t (vertex box side <= kBlock8x8MaxExtent) into the tile's part `box` of
// its sample box; returns its depth-test passes per lane.
template <RasterWrites kWrites>
[[gnu::noinline]] I8 draw_block8x8_triangle(const Frame::State& frame, const RasterTriangle& t,
                          const TriangleInTile& box, const ShaderCalls& shader,
                          TileWorker::State& w) {
  VisibilityWriter<kWrites> out(frame, t, shader, w, box);
  constexpr bool kDiscard = decltype(out)::kDiscard;
  const int tx0 = box.tx0, ty0 = box.ty0;
  const int x_min = box.x_min, x_max = box.x_max, y_first = box.y_first, y_last = box.y_last;
  const F8 zx = out.zx, zy = out.zy, z0 = out.z0;
  const float y0 = out.y0;
  const F8 nan(std::numeric_limits<float>::quiet_NaN());
  // Medium triangle: 8x8 blocks aligned to 8 samples over the tile's part of the box, int32 edge
  // functions (block_raster.h). Lane c of the classification holds block column
  // min(c, num_cols - 1) of the current block row.
  const int bx0 = x_min & ~7, by0 = y_first & ~7;
  const int num_cols = (x_max - bx0 + 7) / 8;  // 1..8: a tile is 8 blocks wide
  const unsigned cols = (1u << num_cols) - 1;
  const I8 col = min(I8::step(), I8(num_cols - 1));
  const int32_t X = 256 * bx0 + 128, Y = 256 * by0 + 128;  // 24.8 centre of sample (bx0, by0)
  // Per edge: E at (bx0, by) for the block row by; its steps per block column and per sample
  // row; E at each column's first centre (lanes); the x offset (0 or 7 samples) of the column's
  // corner of least E and of greatest E; E per lane of a row.
  int32_t e_block[3], e_step_x[3], e_step_y[3], least_x[3], greatest_x[3];
  I8 e_col[3], e_lane[3], e_least_8[3], e_greatest_8[3];
  for (int k = 0; k < 3; ++k) {
    const EdgeFromVertex edge = edge_from_vertex(t, k);
    assert(std::abs(int64_t{edge.a} * (X - edge.xi) + int64_t{edge.b} * (Y - edge.yi)) < kBlock8x8EdgeBound);
    e_block[k] = edge.a * (X - edge.xi) + edge.b * (Y - edge.yi) - edge.bias;
    e_step_x[k] = 8 * 256 * edge.a;
    e_step_y[k] = 256 * edge.b;
    least_x[k] = std::min(7 * 256 * edge.a, 0);
    greatest_x[k] = std::max(7 * 256 * edge.a, 0);
    e_col[k] = I8(e_block[k]) + col * I8(e_step_x[k]);
    e_lane[k] = I8::step() * I8(256 * edge.a);
    // The offsets of the corners of least and greatest E of a whole 8x8 block.
    e_least_8[k] = I8(least_x[k] + std::min(7 * e_step_y[k], 0));
    e_greatest_8[k] = I8(greatest_x[k] + std::max(7 * e_step_y[k], 0));
  }
  // Lanes of the last column at or beyond x_max are inside the triangle only where the tile (or
  // the grid) cuts it: they get E = -2^30 on one edge, which stays negative over 8 row steps
  // (|256 b| <= 2^23) and does not overflow.
  const M8 last_in = M8::first(x_max - (bx0 + 8 * (num_cols - 1)));
  // Hierarchical depth (depth_bound.h): lane c of a block row's bounds is block column c from
  // bx0; dx of each column's first sample (exact, as dx_at). A block inside all edges over its
  // 8 rows is covered whole: all 64 centres are in the triangle, so in its sample box (samples
  // the last column's lanes cut off lie past the grid: there are none).
  const BlockDepthRange block_z(zx, zy, z0, t.zx, t.zy);
  const F8 dx_cols = out.dx_at(bx0) - to_float(I8::step()) + to_float(I8::step() * I8(8));
  float* const bound_row0 = &w.depth_bound[(by0 - ty0) / 8 * kBoundBlocksPerRow + (bx0 - tx0) / 8];
  // The rows of a block that crosses edges, with the n edges that cross it (the others hold at
  // every sample of the block: not tested).
  auto partial_rows = [&](auto num_edges, const I8* e_first, const int32_t* step, int i, int x,
                          int r0, int r1, F8 dx, F8 dy) {
    constexpr int n = num_edges;
    I8 e[n], e_step[n];
    for (int k = 0; k < n; ++k) e[k] = e_first[k], e_step[k] = I8(step[k]);
    for (int y = r0; y < r1; ++y, i += kTileSize, dy += F8(1.0f)) {
      I8 outside = e[0];
      for (int k = 1; k < n; ++k) outside = outside | e[k];
      out.write8_at(i, x, y, nan_where_negative(fma(zx, dx, fma(zy, dy, z0)), outside));
      for (int k = 0; k < n; ++k) e[k] += e_step[k];
    }
  };
  auto next_block_row = [&] {
    for (int k = 0; k < 3; ++k) {
      e_block[k] += 8 * e_step_y[k];
      e_col[k] += I8(8 * e_step_y[k]);
    }
  };
  for (int by = by0; by < y_last; by += 8, next_block_row()) {
    // Blocks of the row the hierarchical depth lets pass; none: no edge is looked at.
    float* const bound_at = bound_row0 + (by - by0) / 8 * kBoundBlocksPerRow;
    const F8 bound = F8::loadu(bound_at);
    const float dy_block = out.dy_of_row(by);
    const unsigned live = cols & ~(block_z.greatest(dx_cols, dy_block) < bound).bits();
    if (live == 0) continue;
    // The block row's rows [r0, r1) (fewer than 8 only where the box or the tile starts or ends)
    // decide its classification: E at each column's corners of least and greatest E.
    const int r0 = std::max(by, y_first), r1 = std::min(by + 8, y_last);
    unsigned crossing[3], outside_bits = 0;
    if (r0 == by && r1 == by + 8) {
      for (int k = 0; k < 3; ++k) {
        crossing[k] = ((e_col[k] + e_least_8[k]) < I8(0)).bits();
        outside_bits |= ((e_col[k] + e_greatest_8[k]) < I8(0)).bits();
      }
    } else {
      for (int k = 0; k < 3; ++k) {
        const int32_t dy_last = (r1 - 1 - r0) * e_step_y[k];
        const I8 e_r0 = e_col[k] + I8((r0 - by) * e_step_y[k]);
        const I8 least = e_r0 + I8(least_x[k] + std::min(dy_last, 0));
        const I8 greatest = e_r0 + I8(greatest_x[k] + std::max(dy_last, 0));
        crossing[k] = (least < I8(0)).bits();
        outside_bits |= (greatest < I8(0)).bits();
      }
    }
    const unsigned inside = live & ~(crossing[0] | crossing[1] | crossing[2]);
    unsigned partial = live & ~inside & ~outside_bits;
    if (!kDiscard && r0 == by && r1 == by + 8)
      raised_bound(bound, block_z.least(dx_cols, dy_block), M8::from_bits(inside)).storeu(bound_at);
    // dy of row r0 (exact, as in z_of_row; stepping it by 1 keeps it exact).
    const F8 dy_first((static_cast<float>(r0) + 0.5f) - y0);
    const int i_row = (r0 - ty0) * kTileSize + (bx0 - tx0);
    for (unsigned full = inside; full != 0; full &= full - 1) {
      const int c = __builtin_ctz(full), x = bx0 + 8 * c;
      const F8 dx = out.dx_at(x);
      F8 dy = dy_first;
      int i = i_row + 8 * c;
      if (c == num_cols - 1) {
        for (int y = r0; y < r1; ++y, i += kTileSize, dy += F8(1.0f))
          out.write8_at(i, x, y, select(last_in, fma(zx, dx, fma(zy, dy, z0)), nan));
      } else {
        for (int y = r0; y < r1; ++y, i += kTileSize, dy += F8(1.0f))
          out.write8_at(i, x, y, fma(zx, dx, fma(zy, dy, z0)));
      }
    }
    for (; partial != 0; partial &= partial - 1) {
      const int c = __builtin_ctz(partial), x = bx0 + 8 * c;
      I8 e[3];
      int32_t step[3];
      int n = 0;
      for (int k = 0; k < 3; ++k) {
        if (!((crossing[k] >> c) & 1u)) continue;
        e[n] = I8(e_block[k] + c * e_step_x[k] + (r0 - by) * e_step_y[k]) + e_lane[k];
        step[n++] = e_step_y[k];
      }
      if (c == num_cols - 1) e[0] = select(last_in, e[0], I8(-(1 << 30)));
      const int i = i_row + 8 * c;
      const F8 dx = out.dx_at(x);
      switch (n) {
        case 1: partial_rows(std::integral_constant<int, 1>{}, e, step, i, x, r0, r1, dx, dy_first); break;
        case 2: partial_rows(std::integral_constant<int, 2>{}, e, step, i, x, r0, r1, dx, dy_first); break;
        default: partial_rows(std::integral_constant<int, 3>{}, e, step, i, x, r0, r1, dx, dy_first); break;
      }
    }
  }
  return out.passed;
}

// Draws large triangle t by the span walk into the tile's part `box` of its sample box; returns
// its depth-test passes per lane.
template <RasterWrites kWrites>
[[gnu::noinline]] I8 draw_span_triangle(const Frame::State& frame, const RasterTriangle& t, const TriangleInTile& box,
                      const ShaderCalls& shader, TileWorker::State& w) {
  VisibilityWriter<kWrites> out(frame, t, shader, w, box);
  constexpr bool kDiscard = decltype(out)::kDiscard;
  const int tx0 = box.tx0, ty0 = box.ty0;
  const int x_min = box.x_min, x_max = box.x_max, y_first = box.y_first, y_last = box.y_last;
  const F8 zx = out.zx, zy = out.zy, z0 = out.z0;
  const F8 nan(std::numeric_limits<float>::quiet_NaN());
  // Hidden behind the hierarchical depth over the whole box part: no edge set-up (divisions).
  if (hidden_behind_bounds(w.depth_bound, greatest_z(t, x_min, x_max, y_first, y_last), x_min - tx0,
                           x_max - tx0, y_first - ty0, y_last - ty0))
    return out.passed;
  // Each edge that crosses the tile's part of the box bounds the row from the left (a > 0:
  // x >= -q) or from the right (a < 0: x < q + 1); edges with every sample of that part on their
  // inner side bound nothing (horizontal ones among them: setup decided their rows) and are not
  // walked, so a tile inside the triangle costs no row set-up at all.
  const EdgeEquations edges = edge_equations(t);
  EdgeWalk left[3], right[3];
  int num_left = 0, num_right = 0;
  for (int k = 0; k < 3; ++k) {
    const EdgeRange range = edge_range(edges, k, x_min, x_max, y_first, y_last);
    if (range.max < 0) return out.passed;  // the tile's part of the box is outside this edge
    if (range.min >= 0 || edges.a[k] == 0) continue;  // a == 0: its rows are y_first..y_last
    const int64_t a = edges.a[k], b = edges.b[k];
    const int64_t n = b * (256 * static_cast<int64_t>(y_first) + 128) + edges.c[k] + 128 * a;
    (a > 0 ? left[num_left++] : right[num_right++]).start(n, 256 * b, 256 * (a > 0 ? a : -a));
  }
  // Rows go by 8x8 block rows of the tile for the hierarchical depth (depth_bound.h): lane c of a
  // block row's bounds is the tile's block column c, dx of its first sample (exact, as dx_at).
  const BlockDepthRange block_z(zx, zy, z0, t.zx, t.zy);
  const F8 dx_cols = out.dx_at(tx0) - to_float(I8::step()) + to_float(I8::step() * I8(8));
  const unsigned box_cols = ((2u << ((x_max - 1 - tx0) >> 3)) - 1) & ~((1u << ((x_min - tx0) >> 3)) - 1);
  for (int by = y_first & ~7; by < y_last; by += 8) {
    const int r0 = std::max(by, y_first), r1 = std::min(by + 8, y_last);
    float* const bound_at = &w.depth_bound[(by - ty0) / 8 * kBoundBlocksPerRow];
    const F8 bound = F8::load(bound_at);
    const float dy_block = out.dy_of_row(by);
    // Blocks (bits of tile block columns) no sample of which can pass.
    const unsigned skip = (block_z.greatest(dx_cols, dy_block) < bound).bits();
    // Samples [xl_max, xr_min) are covered on every row of the block row.
    int64_t xl_max = x_min, xr_min = x_max;
    if (num_left + num_right == 0) {
      // The box part is inside the triangle: block by block, no span set-up.
      for (unsigned live = box_cols & ~skip; live != 0; live &= live - 1) {
        const int x = tx0 + 8 * __builtin_ctz(live);
        const M8 in = andnot(M8::first(x_max - x), M8::first(x_min - x));
        const F8 dx = out.dx_at(x);
        F8 dy(out.dy_of_row(r0));
        int i = (r0 - ty0) * kTileSize + (x - tx0);
        if (all(in)) {
          for (int y = r0; y < r1; ++y, i += kTileSize, dy += F8(1.0f))
            out.write8_at(i, x, y, fma(zx, dx, fma(zy, dy, z0)));
        } else {
          for (int y = r0; y < r1; ++y, i += kTileSize, dy += F8(1.0f))
            out.write8_at(i, x, y, select(in, fma(zx, dx, fma(zy, dy, z0)), nan));
        }
      }
    } else {
      for (int y = r0; y < r1; ++y) {
        int64_t xl = x_min, xr = x_max;
        for (int k = 0; k < num_left; ++k) {
          xl = std::max(xl, -left[k].q);
          left[k].next_row();
        }
        for (int k = 0; k < num_right; ++k) {
          xr = std::min(xr, right[k].q + 1);
          right[k].next_row();
        }
        xl_max = std::max(xl_max, xl), xr_min = std::min(xr_min, xr);
        if (xl >= xr) continue;
        const F8 z_row = out.z_of_row(y);
        // Blocks aligned to 8 samples: a masked first block, unmasked full blocks, a masked last
        // one; those in `skip` are left out (the same bit for the 8 rows: a branch that predicts).
        const int x_left = static_cast<int>(xl), x_right = static_cast<int>(xr);
        int x = x_left & ~7;
        F8 dx = out.dx_at(x);
        if (!((skip >> ((x - tx0) >> 3)) & 1u))
          out.write8(x, y, dx, z_row, andnot(M8::first(x_right - x), M8::first(x_left - x)));
        for (x += 8, dx += F8(8.0f); x + 8 <= x_right; x += 8, dx += F8(8.0f))
          if (!((skip >> ((x - tx0) >> 3)) & 1u))
            out.write8_at((y - ty0) * kTileSize + (x - tx0), x, y, fma(zx, dx, z_row));
        if (x < x_right && !((skip >> ((x - tx0) >> 3)) & 1u))
          out.write8(x, y, dx, z_row, M8::first(x_right - x));
      }
    }
    if (!kDiscard && r0 == by && r1 == by + 8 && xl_max < xr_min) {
      // Whole blocks in [xl_max, xr_min), tile-relative.
      const int c0 = static_cast<int>(xl_max - tx0 + 7) >> 3, c1 = static_cast<int>(xr_min - tx0) >> 3;
      const unsigned covered = ((1u << c1) - 1) & ~((1u << c0) - 1);
      raised_bound(bound, block_z.least(dx_cols, dy_block), M8::from_bits(covered)).store(bound_at);
    }
  }
  return out.passed;
}

// Draws one binned triangle into the tile's visibility buffer by the path for its size and returns
// its depth-test passes per lane. Each path is its own function, so that each one's values get
// the registers (one function holding all three would spill much of the small path's set-up).
// Inlined into the bin loop (a call per small triangle would be a sizeable part of its set-up).
template <RasterWrites kWrites>
[[gnu::always_inline]] inline I8 draw_triangle(const Frame::State& frame, const RasterTriangle& t,
                                               const TileBounds& tile, const ShaderCalls& shader,
                                               TileWorker::State& w) {
  const int y_first = std::max<int>(t.y_begin, tile.y0), y_last = std::min<int>(t.y_end, tile.y1);
  if (y_first >= y_last) return I8(0);
  const TriangleInTile box{tile.x0, tile.y0, tile.x1, std::max<int>(t.x_begin, tile.x0),
                           std::min<int>(t.x_end, tile.x1), y_first, y_last};
  const I8 vertices = vertex_lanes(t);
  const int32_t extent = vertex_box_extent(vertices);
  assert(extent == vertex_box_extent(t));
  if (extent <= kBlockMaxExtent) return draw_small_triangle<kWrites>(frame, t, vertices, box, shader, w);
  if (extent <= kBlock8x8MaxExtent) return draw_block8x8_triangle<kWrites>(frame, t, box, shader, w);
  return draw_span_triangle<kWrites>(frame, t, box, shader, w);
}

// Draws whose shader discards: out of line, off the bin loop's common path.
[[gnu::noinline]] I8 draw_discarding_triangle(const Frame::State& frame, const RasterTriangle& t,
                                              const TileBounds& tile, const ShaderCalls& shader,
                                              TileWorker::State& w) {
  return draw_triangle<RasterWrites::visibility_discard>(frame, t, tile, shader, w);
}

}  // namespace

// The raster pass's in-loop prefetch (32 records ahead) hides little of a record's latency when
// the bin's records are scattered over a frame larger than the TLB covers: started a whole shade
// and resolve pass earlier, they are in the cache when the pass reaches them.
void prefetch_raster_records(const Frame::State& frame, int tile) {
  if (tile >= frame.num_tiles()) return;
  const RasterTriangle* triangles = frame.triangles.data();
  for (const uint32_t s : frame.bins.of(tile)) __builtin_prefetch(&triangles[s]);
}

namespace {

// The tile's bin through the paths of draw_triangle, into the cleared tile buffers.
template <RasterWrites kWrites>
void rasterize_bin(const Frame::State& frame, int tile, const ShaderCalls& shader, TileWorker::State& w) {
  const int tx0 = (tile % frame.tiles_x) * kTileSize, ty0 = (tile / frame.tiles_x) * kTileSize;
  const TileBounds bounds{tx0, ty0, std::min(tx0 + kTileSize, frame.viewport.width),
                          std::min(ty0 + kTileSize, frame.viewport.height)};
  I8 passed(0);  // depth-test passes per lane (< 2^31: at most one per triangle and sample)
  // The bin holds slots into the frame's triangle array: the reads are scattered (mostly misses
  // to L3 or memory), so each record is prefetched kPrefetch triangles ahead, and the first
  // kPrefetch before the loop (without them every tile would begin with that many misses in a row).
  constexpr std::size_t kPrefetch = 32;
  const std::span<const uint32_t> bin = frame.bins.of(tile);
  const RasterTriangle* triangles = frame.triangles.data();
  for (std::size_t i = 0; i < std::min(kPrefetch, bin.size()); ++i) __builtin_prefetch(&triangles[bin[i]]);
  for (std::size_t i = 0; i < bin.size(); ++i) {
    if (i + kPrefetch < bin.size()) __builtin_prefetch(&triangles[bin[i + kPrefetch]]);
    const RasterTriangle& t = triangles[bin[i]];
    if (kWrites != RasterWrites::depth && t.discard && shader.discard != nullptr)
      passed += draw_discarding_triangle(frame, t, bounds, shader, w);
    else
      passed += draw_triangle<kWrites>(frame, t, bounds, shader, w);
  }
  alignas(32) int32_t lanes[8];
  passed.store(lanes);
  for (const int32_t n : lanes) w.stats.samples_depth_passed += static_cast<uint64_t>(n);
}

}  // namespace

void rasterize_tile(const Frame::State& frame, int tile, const ShaderCalls& shader,
                    TileWorker::State& w, bool depth_only) {
  // Only depth is cleared: kNoDepth marks the empty samples, the slots need no clear (16 KB of
  // stores a tile).
  const F8 minus_inf(kNoDepth);
  for (int i = 0; i < kTileSamples + 8; i += 8) minus_inf.store(&w.depth[i]);
  for (int i = 0; i < kBoundBlocks + 8; i += 8) minus_inf.store(&w.depth_bound[i]);
  if (depth_only)
    rasterize_bin<RasterWrites::depth>(frame, tile, shader, w);
  else
    rasterize_bin<RasterWrites::visibility>(frame, tile, shader, w);
}

}  // namespace specula::raster

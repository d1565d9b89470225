// Stage 2, per tile: scanline traversal of each binned triangle into the tile's visibility
// buffer (depth + triangle slot per sample), in submission order.
// Rows y in [y_begin, y_end) (horizontal edges already folded into them by setup); in each row the
// span [x_left, x_right) is exact: for a non-horizontal edge E = a X + b Y + c >= 0 at the sample
// centre X = 256x + 128 means, with N(y) = b (256y + 128) + c + 128a and D = 256|a|,
//   a > 0 (left edge):  x >= -floor(N / D)        a < 0 (right edge):  x < floor(N / D) + 1
// (this is [ceil(xl - 1/2), ceil(xr - 1/2)) with the top-left rule). floor(N / D) is walked from
// row to row as an exact quotient/remainder pair (N grows by 256b per row), so only the first row
// of a triangle in a tile divides. N, D are int64 (|N| < 2^51).
// Depth: reversed-Z float from the plane, test >=, early (before any shader runs); draws with
// discard ask the shader per 8 samples that passed, before depth is written.
// Source: the span walk as in C. Hecker, "Perspective texture mapping", Game Developer 1995 (the
// floor-divide stepper); edges and rule as in triangle_setup.h.
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>

#include "raster/block_raster.h"
#include "raster/fixed_point.h"
#include "raster/frame_state.h"
#include "raster/interpolate.h"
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

}  // namespace

void rasterize_tile(const Frame::State& frame, int tile, const ShaderCalls& shader,
                    TileWorker::State& w) {
  const int tx0 = (tile % frame.tiles_x) * kTileSize, ty0 = (tile / frame.tiles_x) * kTileSize;
  const int tx1 = std::min(tx0 + kTileSize, frame.viewport.width);
  const int ty1 = std::min(ty0 + kTileSize, frame.viewport.height);
  const F8 minus_inf(-std::numeric_limits<float>::infinity());
  for (int i = 0; i < kTileSamples + 8; i += 8) {
    minus_inf.store(&w.depth[i]);
    I8(kNoTriangle).store(&w.slot[i]);
  }
  const int nv = frame.desc.num_varyings;
  const float ssaa = static_cast<float>(frame.desc.ssaa);
  I8 passed(0);  // depth-test passes per lane (< 2^31: at most one per triangle and sample)

  // The bin holds slots into the frame's triangle array: the reads are scattered, so each record
  // is prefetched kPrefetch triangles ahead.
  constexpr std::size_t kPrefetch = 16;
  const std::vector<uint32_t>& bin = frame.bins[tile];
  const RasterTriangle* triangles = frame.triangles.data();
  for (std::size_t i = 0; i < bin.size(); ++i) {
    if (i + kPrefetch < bin.size()) __builtin_prefetch(&triangles[bin[i + kPrefetch]]);
    const RasterTriangle& t = triangles[bin[i]];
    const uint32_t slot = t.slot;
    const int y_first = std::max<int>(t.y_begin, ty0), y_last = std::min<int>(t.y_end, ty1);
    if (y_first >= y_last) continue;
    const int x_min = std::max<int>(t.x_begin, tx0), x_max = std::min<int>(t.x_end, tx1);
    const bool discard = t.discard && shader.discard != nullptr;
    const I8 slot8(static_cast<int32_t>(slot));
    const EdgeEquations edges = edge_equations(t);
    const F8 zx(t.zx), x0(static_cast<float>(t.x[0]) * (1.0f / kSubpixelOne));
    const float y0 = static_cast<float>(t.y[0]) * (1.0f / kSubpixelOne);
    const F8 lane_x = to_float(I8::step()) + F8(0.5f);  // lane offset + sample centre
    // Sample centres x + k + 1/2 of the 8 lanes at x: exact in float (x < 2^14), so stepping them
    // by 8 gives the same values as converting each x.
    auto centres = [&](int x) { return F8(static_cast<float>(x)) + lane_x; };
    // Depth test and write of the samples `in` of the 8 at (x .. x+7, y) with centres cx; row =
    // tile row base - tx0.
    auto write8 = [&](int x, F8 cx, int y, int row, F8 z_row, M8 in) {
      const F8 dx = cx - x0;
      const F8 z = fma(zx, dx, z_row);
      float* depth = &w.depth[row + x];
      int32_t* ids = &w.slot[row + x];
      const F8 old = F8::load(depth);
      M8 pass = in & (z >= old);
      // No early out unless a shader call can be saved: the pass mask is data dependent and a
      // branch on it mispredicts more than the stores below cost.
      if (discard) {
        if (none(pass)) return;
        interpolate(frame.planes.data(), nv, frame.desc.needs_derivatives, ssaa, slot8,
                    I8(x) + I8::step(), I8(y), w.batch);
        w.batch.mask = pass;
        w.batch.draw = frame.draws[t.draw].draw_id;
        pass = andnot(pass, shader.discard(shader.shader, w.batch));
        if (none(pass)) return;
      }
      passed -= to_i8(pass);  // -1 in passing lanes
      // Aligned full-width read-modify-write: lanes outside `in` keep their values (blocks start
      // at multiples of 8 samples in a 64-sample tile row, so they never cross a row).
      select(pass, z, old).store(depth);
      select(pass, slot8, I8::load(ids)).store(ids);
    };
    auto z_of_row = [&](int y) {
      const float dy = (static_cast<float>(y) + 0.5f) - y0;
      return fma(F8(t.zy), F8(dy), F8(t.z0));
    };

    if (uses_block_path(t)) {
      // Small triangle: edge functions in int32 lanes over 8x1 blocks aligned to 8 samples.
      const int x_first = x_min & ~7;
      I8 e_row[3], e_step_x[3], e_step_y[3];
      for (int k = 0; k < 3; ++k) {
        const int64_t e = int64_t{edges.a[k]} * (256 * int64_t{x_first} + 128) +
                          int64_t{edges.b[k]} * (256 * int64_t{y_first} + 128) + edges.c[k];
        assert(e >= -kBlockEdgeBound && e <= kBlockEdgeBound);
        e_row[k] = I8(static_cast<int32_t>(e)) + I8::step() * I8(256 * edges.a[k]);
        e_step_x[k] = I8(8 * 256 * edges.a[k]);
        e_step_y[k] = I8(256 * edges.b[k]);
      }
      // Lanes at or beyond x_max can be inside the triangle only where the tile (or the grid) cuts
      // it off; elsewhere x_max is the triangle's own bound and the edge tests reject them.
      const bool cut_right = x_max == tx1;
      const I8 x_end8(cut_right ? x_max : std::numeric_limits<int32_t>::max());
      for (int y = y_first; y < y_last; ++y) {
        I8 e0 = e_row[0], e1 = e_row[1], e2 = e_row[2];
        const F8 z_row = z_of_row(y);
        const int row = (y - ty0) * kTileSize - tx0;
        F8 cx = centres(x_first);
        I8 lane = I8(x_first) + I8::step();
        for (int x = x_first; x < x_max; x += 8, cx += F8(8.0f), lane += I8(8)) {
          // Covered: every E >= 0 (sign bits clear), and the sample is left of the cut.
          const M8 in = ((e0 | e1 | e2) > I8(-1)) & (lane < x_end8);
          write8(x, cx, y, row, z_row, in);
          e0 += e_step_x[0], e1 += e_step_x[1], e2 += e_step_x[2];
        }
        for (int k = 0; k < 3; ++k) e_row[k] += e_step_y[k];
      }
      continue;
    }

    // Each edge bounds the row from the left (a > 0: x >= -q), from the right (a < 0: x < q + 1)
    // or not at all (a == 0, its rows were decided in setup); masks select without branches.
    EdgeWalk edge[3];
    int64_t is_left[3], is_right[3];
    for (int k = 0; k < 3; ++k) {
      const int64_t a = edges.a[k], b = edges.b[k];
      is_left[k] = -static_cast<int64_t>(a > 0);
      is_right[k] = -static_cast<int64_t>(a < 0);
      if (a == 0) {
        edge[k].start(0, 0, 1);
        continue;
      }
      const int64_t n = b * (256 * static_cast<int64_t>(y_first) + 128) + edges.c[k] + 128 * a;
      edge[k].start(n, 256 * b, 256 * (a > 0 ? a : -a));
    }
    constexpr int64_t kFar = int64_t{1} << 40;  // beyond any sample coordinate
    for (int y = y_first; y < y_last; ++y) {
      int64_t xl = x_min, xr = x_max;
      for (int k = 0; k < 3; ++k) {
        const int64_t q = edge[k].q;
        xl = std::max(xl, (-q & is_left[k]) | (-kFar & ~is_left[k]));
        xr = std::min(xr, ((q + 1) & is_right[k]) | (kFar & ~is_right[k]));
        edge[k].next_row();
      }
      if (xl >= xr) continue;
      const F8 z_row = z_of_row(y);
      const int row = (y - ty0) * kTileSize - tx0;
      // Blocks aligned to 8 samples (aligned loads and stores, no cache-line splits): a masked
      // first block, unmasked full blocks, a masked last one.
      const int x_left = static_cast<int>(xl), x_right = static_cast<int>(xr);
      int x = x_left & ~7;
      F8 cx = centres(x);
      const M8 left = andnot(M8::first(x_right - x), M8::first(x_left - x));
      write8(x, cx, y, row, z_row, left);
      for (x += 8, cx += F8(8.0f); x + 8 <= x_right; x += 8, cx += F8(8.0f))
        write8(x, cx, y, row, z_row, M8(true));
      if (x < x_right) write8(x, cx, y, row, z_row, M8::first(x_right - x));
    }
  }
  alignas(32) int32_t lanes[8];
  passed.store(lanes);
  for (const int32_t n : lanes) w.stats.samples_depth_passed += static_cast<uint64_t>(n);
}

}  // namespace specula::raster

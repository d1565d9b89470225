// What every rasterization path of the raster pass shares (tile_raster.cpp): the part of the tile a
// triangle's sample box covers, and the depth test and write of eight samples into the tile's
// visibility buffer (depth + triangle slot per sample). Internal to raster/.
// Depth: reversed-Z float from the plane z0 + zx dx + zy dy (dx, dy in samples from the snapped
// first vertex), test >=, early (before any shader runs); draws with discard ask the shader per 8
// samples that passed, before depth is written.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>

#include "raster/frame_state.h"
#include "raster/tile_buffers.h"
#include "raster/interpolate.h"
#include "shading/lanes.h"

namespace specula::raster {

// One triangle's box clipped to one tile, in samples: columns [x_min, x_max), rows
// [y_first, y_last) (non-empty), of the tile whose first sample is (tx0, ty0) and whose columns
// end at tx1.
struct TriangleInTile {
  int tx0, ty0, tx1;
  int x_min, x_max, y_first, y_last;
};

// What the raster pass writes for each sample that passes the depth test: its depth and its
// triangle's slot (the visibility buffer the shade pass reads); the same once the draw's
// discard() has kept it; or the depth alone (Frame::rasterize_tiles: a depth pass, which nothing
// shades, so it skips the slot's masked store, one of a block's two).
enum class RasterWrites { visibility, visibility_discard, depth };

// The depth test and write of one triangle; `passed` counts its depth-test passes per lane (a
// count in a local object stays in a register; adding into the caller's, in memory, would make
// each block wait for the previous block's store). visibility_discard: the draw's shader discards (its
// call in the loop would make every vector value spill, so the common case is a separate
// instance without it). Construct one per triangle, locally, in the function that walks its
// samples.
template <RasterWrites kWrites>
struct VisibilityWriter {
  static constexpr bool kDiscard = kWrites == RasterWrites::visibility_discard;
  const Frame::State& frame;
  const RasterTriangle& t;
  const ShaderCalls& shader;
  TileWorker::State& w;
  int tx0, ty0;
  I8 slot8;
  I8 passed{0};
  F8 zx, zy, z0;
  float y0;  // vertex 0's y in samples (exact in float)
  // dx = x + k + 1/2 - x0 of the 8 lanes at x = 0, in samples: exact in float (|dx| < 2^16 with 8
  // fraction bits), so stepping it by 8 gives the same values as computing it per sample.
  F8 lane_dx;

  VisibilityWriter(const Frame::State& frame_, const RasterTriangle& t_, const ShaderCalls& shader_,
                   TileWorker::State& w_, const TriangleInTile& box)
      : frame(frame_), t(t_), shader(shader_), w(w_), tx0(box.tx0), ty0(box.ty0),
        slot8(static_cast<int32_t>(t_.slot)), zx(t_.zx), zy(t_.zy), z0(t_.z0),
        y0(static_cast<float>(t_.y[0]) * (1.0f / kSubpixelOne)),
        lane_dx(to_float(I8::step()) + F8(0.5f) - F8(static_cast<float>(t_.x[0]) * (1.0f / kSubpixelOne))) {}

  F8 dx_at(int x) const { return F8(static_cast<float>(x)) + lane_dx; }
  // dy = y + 1/2 - y0 of row y, in samples: exact, as dx.
  float dy_of_row(int y) const { return (static_cast<float>(y) + 0.5f) - y0; }
  F8 z_of_row(int y) const { return fma(zy, F8(dy_of_row(y)), z0); }

  // Depth test and write of the 8 samples at tile index i = (y - ty0) * kTileSize + (x - tx0),
  // x a multiple of 8: an aligned full-width read-modify-write (blocks never cross a 64-sample tile
  // row). z holds NaN in the lanes to leave alone: NaN >= old is false, so the one compare is the
  // coverage and the depth test, and the compiler takes it as the blend mask as it is (an AND of
  // two masks would make it re-derive the mask from its sign bits, one more instruction per block).
  void write8_at(int i, int x, int y, F8 z) {
    const F8 old = F8::load(&w.depth[i]);
    M8 pass = z >= old;
    // No early out unless a shader call can be saved: the pass mask is data dependent and a
    // branch on it mispredicts more than the stores below cost.
    if constexpr (kDiscard) {
      if (none(pass)) return;
      interpolate_visible(frame.planes.data(), frame.desc.num_varyings, frame.desc.needs_derivatives,
                          static_cast<float>(frame.desc.ssaa), slot8, I8(x) + I8::step(), I8(y), z,
                          w.batch);
      w.batch.mask = pass;
      w.batch.draw = frame.draws[t.draw].draw_id;
      pass = andnot(pass, shader.discard(shader.shader, w.batch));
      if (none(pass)) return;
    }
    passed -= to_i8(pass);  // -1 in passing lanes
    store_masked(&w.depth[i], pass, z);
    if constexpr (kWrites != RasterWrites::depth) store_masked(&w.slot[i], pass, slot8);
  }
  // The samples of `in` of the 8 at (x, y), dx from dx_at(x), z_row from z_of_row(y).
  void write8(int x, int y, F8 dx, F8 z_row, M8 in) {
    const F8 nan(std::numeric_limits<float>::quiet_NaN());
    write8_at((y - ty0) * kTileSize + (x - tx0), x, y, select(in, fma(zx, dx, z_row), nan));
  }
};

// z with NaN where `outside` has its sign bit set (all ones is a NaN).
inline F8 nan_where_negative(F8 z, I8 outside) { return as_float(as_int(z) | (outside >> 31)); }

}  // namespace specula::raster

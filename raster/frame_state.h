// Internal to raster/: what Frame::prepare() produces and the per-thread tile buffers. Not for
// the pipeline (it uses frame.h only).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "raster/aligned_allocator.h"
#include "raster/default_init_allocator.h"

#include "raster/depth_bound.h"
#include "raster/frame.h"
#include "raster/snap.h"
#include "raster/triangle_setup.h"

namespace specula::raster {

inline constexpr int kTileSamples = kTileSize * kTileSize;
// Visibility buffer: the depth of a sample nothing covers (the clear value; every drawn sample's
// depth is finite, NaN never passes the test). Coverage is read from depth, so the slots need no
// clear: a sample's slot is meaningful only where its depth is not kNoDepth.
inline constexpr float kNoDepth = -std::numeric_limits<float>::infinity();

struct DrawRecord {
  uint32_t draw_id = 0;  // PixelBatch::draw
  bool needs_discard = false;
};

// Post-transform vertices of one draw, plus the vertices clipping creates.
struct ScreenVertices {
  UninitializedVector<SnappedVertex> vertex;
  std::vector<float> varyings;
  void push(const SnappedVertex& s) { vertex.push_back(s); }
  void resize(std::size_t n) { vertex.resize(n); }
  SetupVertices view(int num_varyings, const float* vary) const {
    return {vertex.data(), vary, num_varyings, vertex.size()};
  }
};

// Frame::prepare()'s per-draw working arrays, kept between draws and frames for their capacity.
struct PrepareScratch {
  ScreenVertices screen;   // the draw's vertices
  ScreenVertices clipped;  // the polygon of the triangle being clipped
  UninitializedVector<unsigned> outcode;  // per vertex
  // Binning in two passes: setup appends (tile << 32 | slot) here in submission order and counts
  // per tile; prepare()'s end sorts them into the frame's bins (finish_bins in frame.cpp).
  UninitializedVector<uint64_t> bin_entries;
  std::vector<uint32_t> bin_count;  // per tile: entries of bin_entries, then write cursor
};

struct Frame::State {
  FrameDesc desc;
  Viewport viewport;  // the sample grid: width*ssaa x height*ssaa
  int tiles_x = 0, tiles_y = 0;
  std::vector<DrawInput> pending;     // added, not yet prepared
  std::vector<DrawRecord> draws;      // by draw index (submission order)
  // Set-up triangles by slot: the kept ones in submission order (clipped pieces in place of their
  // triangle); culled triangles take no slot.
  UninitializedVector<uint32_t> slot_draw;  // draw index per slot
  // plane_stride(num_varyings) floats per slot (plane_layout.h), 64-byte aligned.
  std::vector<float, DefaultInitAllocator<float, AlignedAllocator<float, kPlaneRecordAlignment>>> planes;
  UninitializedVector<RasterTriangle> triangles;  // by slot
  // Per tile (row-major): the slots of the triangles that touch it, in submission order (4 bytes
  // an entry: appending 64-byte copies to ~500 bins missed the cache on nearly every append).
  // One frame-wide array: tile t's bin is bin_slots[bin_start[t], bin_start[t + 1]) (per-tile
  // vectors cost a capacity check and a scattered header update per append).
  UninitializedVector<uint32_t> bin_slots;
  std::vector<uint32_t> bin_start;  // tiles + 1 entries
  int num_tiles() const { return tiles_x * tiles_y; }
  std::span<const uint32_t> bin(int tile) const {
    return {bin_slots.data() + bin_start[tile], bin_start[tile + 1] - bin_start[tile]};
  }
  // What the other passes read of a bin (its layout is the raster pass's business).
  bool bin_empty(int tile) const { return bin_start[tile] == bin_start[tile + 1]; }
  uint32_t bin_first_slot(int tile) const { return bin_slots[bin_start[tile]]; }  // bin not empty
  uint32_t bin_last_slot(int tile) const { return bin_slots[bin_start[tile + 1] - 1]; }
  FrameStats stats;
  PrepareScratch scratch;
};

// Per-thread tile buffers; sized so that one tile's state stays in L2.
struct TileWorker::State {
  // Visibility buffer, row-major 64 x 64 samples, +8 so an 8-wide access at a row end stays inside.
  alignas(64) float depth[kTileSamples + 8];   // reversed-Z; kNoDepth where nothing was drawn
  // Triangle slot where depth is not kNoDepth (elsewhere whatever an earlier tile left; zeroed
  // once so that the shade pass's 8-wide reads see initialised values).
  alignas(64) int32_t slot[kTileSamples + 8] = {};
  // Per 8x8 block (row-major, 8 x 8 blocks), a lower bound of its depths (depth_bound.h); -inf
  // after the clear. +8 so an 8-wide load at any block of a block row stays inside.
  alignas(32) float depth_bound[kBoundBlocks + 8];
  // Linear RGB of the covered samples (shading pass): at ssaa 1 entry v is the v-th covered
  // sample in row-major order, at ssaa > 1 entry i is sample i (tile_shade.cpp).
  // Zeroed once: the resolve's 8-wide loads may read past the last written entry (those lanes
  // are dropped), and they should read initialised floats.
  alignas(64) float color[3][kTileSamples + 8] = {};
  std::vector<int32_t> visible;                // sample indices to shade, grouped by draw
  std::vector<uint32_t> group_count;           // counting sort of samples by draw
  std::vector<uint32_t> group_fill;            // its write positions
  PixelBatch batch;
  FrameStats stats;
};

// The three per-tile passes (tile_raster.cpp, tile_shade.cpp, tile_resolve.cpp).
// depth_only: the depth buffer alone is written (the slots are left as they were).
void rasterize_tile(const Frame::State& frame, int tile, const ShaderCalls& shader,
                    TileWorker::State& worker, bool depth_only = false);
void shade_tile(const Frame::State& frame, int tile, const ShaderCalls& shader,
                TileWorker::State& worker);
// Starts the fetch of the plane records shade_tile(tile) will read (none if tile is past the last).
void prefetch_shade_records(const Frame::State& frame, int tile);
// Starts the fetch of the triangle records rasterize_tile(tile) will read (none past the last
// tile); the tile loop issues it one tile ahead.
void prefetch_raster_records(const Frame::State& frame, int tile);
void resolve_tile(const Frame::State& frame, int tile, const Target& target,
                  const TileWorker::State& worker);

}  // namespace specula::raster

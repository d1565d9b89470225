// Internal to raster/: one thread's tile buffers (TileWorker::State), sized so that one tile's
// state stays in L2, which the three per-tile passes (tile_passes.h) fill and read in turn.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "raster/depth_bound.h"
#include "raster/frame.h"
#include "raster/pixel_batch.h"

namespace specula::raster {

inline constexpr int kTileSamples = kTileSize * kTileSize;
// Visibility buffer: the depth of a sample nothing covers (the clear value; every drawn sample's
// depth is finite, NaN never passes the test). Coverage is read from depth, so the slots need no
// clear: a sample's slot is meaningful only where its depth is not kNoDepth.
inline constexpr float kNoDepth = -std::numeric_limits<float>::infinity();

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

}  // namespace specula::raster

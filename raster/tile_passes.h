// Internal to raster/: stages 2-4, the three per-tile passes, which Frame's tile driver
// (frame.cpp) runs on one thread per tile, in this order, with per-tile state only.
#pragma once

#include "raster/frame.h"

namespace specula::raster {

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

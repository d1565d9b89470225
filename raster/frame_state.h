// Internal to raster/: the prepared frame, what stage 1 (Frame::prepare(): draw_setup.cpp,
// binning.h) writes and the tile passes (tile_passes.h) read. Not for the pipeline (it uses
// frame.h only).
#pragma once

#include <cstdint>
#include <vector>

#include "raster/aligned_allocator.h"
#include "raster/binning.h"
#include "raster/default_init_allocator.h"
#include "raster/draw_setup.h"
#include "raster/frame.h"
#include "raster/snap.h"
#include "raster/triangle_setup.h"

namespace specula::raster {

struct DrawRecord {
  uint32_t draw_id = 0;  // PixelBatch::draw
  bool needs_discard = false;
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
  TileBins bins;  // per tile, the slots of its triangles (binning.h)
  int num_tiles() const { return tiles_x * tiles_y; }
  bool cull_uncovering = true;  // Frame::set_cull_uncovering
  FrameStats stats;
  // prepare()'s working arrays, kept between draws and frames for their capacity.
  SetupScratch setup_scratch;
  std::vector<std::size_t> vertex_base;  // per pending draw, its first vertex in setup_scratch
  std::vector<SetupWorker> setup_workers;
  std::vector<BinEntries> bin_entries;   // per setup worker
};

}  // namespace specula::raster

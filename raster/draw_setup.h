// Stage 1 per draw (draw_setup.cpp, run by Frame::prepare()): the draw's vertices to screen
// (classify_and_snap: clip outcodes and, for the vertices inside every plane, the snapped 24.8
// position), then its triangles eight at a time: index checks, trivial reject against the clip
// volume, triangle setup (triangle_setup.h) straight into the frame's slot arrays, clipping of
// the triangles that cross a plane (clip.h: their pieces take their place in submission order),
// and binning of every kept triangle (binning.h). This header: the working arrays that prepare()
// keeps between draws and frames for their capacity.
#pragma once

#include <cstddef>
#include <exception>
#include <vector>

#include "raster/default_init_allocator.h"
#include "raster/frame.h"
#include "raster/snap.h"
#include "raster/triangle_setup.h"

namespace specula::raster {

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

// Setup's working arrays: every pending draw's vertices, one after the other (SetupPlan's
// vertex_base).
struct SetupScratch {
  ScreenVertices screen;
  UninitializedVector<unsigned> outcode;  // per vertex
};

// One setup thread's own state: it sets up a run of consecutive triangles into the frame's slots
// [first_slot, slot_limit) and bins them into its own entries. A cache line of its own: its
// counters change per batch.
struct alignas(64) SetupWorker {
  ScreenVertices clipped;  // the polygon of the triangle being clipped
  FrameStats stats;
  std::size_t first_slot = 0, slot_limit = 0, used = 0;  // used: its slots end
  bool overflow = false;   // clipping needed more slots than its run has triangles
  std::exception_ptr failure;
};

}  // namespace specula::raster

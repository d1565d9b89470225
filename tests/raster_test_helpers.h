// Shared by tests/test_raster_*.cpp: shaders that observe the rasterizer, and frame helpers.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "raster/frame.h"

namespace specula::test {

// Records every (draw, sample) the rasterizer produces, through discard(): it discards every
// lane, so nothing is ever written to depth and overlapping triangles are all seen (coverage,
// not visibility). Sample index = y * width + x on the sample grid.
struct CoverageRecorder {
  int width = 0;
  mutable std::vector<std::pair<uint32_t, uint32_t>>* hits = nullptr;  // (draw, sample)
  void shade(const raster::PixelBatch&, F8 rgb[3]) const { rgb[0] = rgb[1] = rgb[2] = F8(0.0f); }
  M8 discard(const raster::PixelBatch& b) const {
    for (int i = 0; i < 8; ++i)
      if (b.mask[i]) hits->push_back({b.draw, static_cast<uint32_t>(b.y[i] * width + b.x[i])});
    return M8(true);
  }
};

// Renders draws (each must set needs_discard) and returns the sorted (draw, sample) hits.
inline std::vector<std::pair<uint32_t, uint32_t>> record_coverage(
    const raster::FrameDesc& desc, const std::vector<raster::DrawInput>& draws, int first_tile = 0,
    int last_tile = -1) {
  raster::Frame frame(desc);
  for (raster::DrawInput d : draws) {
    d.needs_discard = true;
    frame.add_draw(d);
  }
  frame.prepare();
  std::vector<std::pair<uint32_t, uint32_t>> hits;
  CoverageRecorder rec{desc.width * desc.ssaa, &hits};
  std::vector<float> image(static_cast<std::size_t>(desc.width) * desc.height * 4);
  raster::Target target{raster::Target::Format::rgba32f_linear, image.data(),
                        static_cast<std::size_t>(desc.width) * 16};
  raster::TileWorker worker;
  frame.render_tiles(rec, target, first_tile, last_tile < 0 ? frame.num_tiles() : last_tile, worker);
  std::sort(hits.begin(), hits.end());
  return hits;
}

// Per-sample hit counts from record_coverage's output.
inline std::vector<int> hit_counts(const std::vector<std::pair<uint32_t, uint32_t>>& hits,
                                   std::size_t num_samples) {
  std::vector<int> count(num_samples, 0);
  for (const auto& h : hits) ++count[h.second];
  return count;
}

// Writes (draw_id, varying0, varying1) as linear colour: lets tests read visibility and
// interpolated values from an RGBA32F target.
struct VaryingShader {
  void shade(const raster::PixelBatch& b, F8 rgb[3]) const {
    rgb[0] = to_float(I8(static_cast<int32_t>(b.draw)));
    rgb[1] = b.num_varyings > 0 ? b.varying[0] : F8(0.0f);
    rgb[2] = b.num_varyings > 1 ? b.varying[1] : F8(0.0f);
  }
};

}  // namespace specula::test

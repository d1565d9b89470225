// Shared by tests/test_raster_*.cpp: shaders that observe the rasterizer, and frame helpers.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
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

// Renders draws (as if each set needs_discard) and returns the (draw, sample) hits, sorted, or
// in the order produced (tile by tile; per sample in submission order). prepare_each_draw calls
// prepare() after every add_draw() instead of once.
inline std::vector<std::pair<uint32_t, uint32_t>> record_coverage(
    const raster::FrameDesc& desc, const std::vector<raster::DrawInput>& draws, int first_tile = 0,
    int last_tile = -1, bool sorted = true, bool prepare_each_draw = false) {
  raster::Frame frame(desc);
  for (raster::DrawInput d : draws) {
    d.needs_discard = true;
    frame.add_draw(d);
    if (prepare_each_draw) frame.prepare();
  }
  frame.prepare();
  std::vector<std::pair<uint32_t, uint32_t>> hits;
  CoverageRecorder rec{desc.width * desc.ssaa, &hits};
  // An RGBA8 band holding just the rows of the tiles rendered.
  if (last_tile < 0) last_tile = frame.num_tiles();
  const int tile_rows = raster::kTileSize / desc.ssaa;
  const int row0 = first_tile / frame.tiles_x() * tile_rows;
  const int row1 = std::min(desc.height, ((last_tile - 1) / frame.tiles_x() + 1) * tile_rows);
  const std::size_t stride = static_cast<std::size_t>(desc.width) * 4;
  std::vector<uint8_t> image(stride * static_cast<std::size_t>(row1 - row0));
  raster::Target target{raster::Target::Format::rgba8_srgb, image.data(), stride, row0};
  raster::TileWorker worker;
  frame.render_tiles(rec, target, first_tile, last_tile, worker);
  if (sorted) std::sort(hits.begin(), hits.end());
  return hits;
}

// Per-sample hit counts from record_coverage's output.
inline std::vector<int> hit_counts(const std::vector<std::pair<uint32_t, uint32_t>>& hits,
                                   std::size_t num_samples) {
  std::vector<int> count(num_samples, 0);
  for (const auto& h : hits) ++count[h.second];
  return count;
}

// The largest number of times any one sample was hit (hits sorted by (draw, sample)).
inline int hits_per_sample_max(std::vector<std::pair<uint32_t, uint32_t>> hits) {
  std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  int best = 0;
  for (std::size_t i = 0; i < hits.size();) {
    std::size_t j = i;
    while (j < hits.size() && hits[j].second == hits[i].second) ++j;
    best = std::max(best, static_cast<int>(j - i));
    i = j;
  }
  return best;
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

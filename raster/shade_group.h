// The shading pass's inner loop over one draw's visible samples of a tile, compiled per shader
// type (frame.h's shader_calls instantiates it): interpolate eight samples, shade them, store the
// colours. The shader's shade() is inlined into the loop, so the type erasure costs one indirect
// call per group instead of one per batch, and a batch's attributes need not go through memory
// to reach the shader (a call per batch, with its PixelBatch round trip, would cost a fixed
// amount per 8 samples, as much as a cheap shader's whole work). Internal to raster/:
// tile_shade.cpp fills the ShadeGroup.
#pragma once

#include <algorithm>
#include <cstdint>

#include "raster/interpolate.h"
#include "raster/pixel_batch.h"
#include "raster/plane_layout.h"
#include "shading/lanes.h"

namespace specula::raster {

// One draw's visible samples in one tile: entries [begin, end) of the shade lists, and where
// their colours go.
struct ShadeGroup {
  const float* planes = nullptr;  // the frame's plane records (plane_layout.h)
  int num_varyings = 0;
  bool derivatives = false;  // fill PixelBatch::ddx/ddy
  float ssaa = 1;            // samples per pixel along x and y
  uint32_t draw = 0;         // PixelBatch::draw
  // Per list entry: the sample's index in the tile (64 * row + column: tiles are 64 samples wide,
  // tile_shade.cpp checks), its triangle slot, the bits of its depth in the visibility buffer,
  // and its colour buffer entry (null: entry i for list entry i). The lists have 8 entries of
  // padding past `end`.
  const int32_t* sample = nullptr;
  const int32_t* slot = nullptr;
  const int32_t* depth = nullptr;
  const int32_t* dest = nullptr;
  int begin = 0, end = 0;
  int tx0 = 0, ty0 = 0;  // the tile's first sample
  float* color[3] = {};  // linear RGB per colour buffer entry (+8 entries of padding)
};

// kVaryings >= 0: ShadeGroup::num_varyings at compile time (the loops unroll).
template <int kVaryings, class Shader>
void shade_group(const Shader& shader, const ShadeGroup& g) {
  PixelBatch batch;
  batch.draw = g.draw;
  batch.w = F8(1.0f);  // interpolation sets it only when there are varyings
  for (int i = g.begin; i < g.end; i += 8) {
    const int n = std::min(8, g.end - i);
    // Lanes past the group's end repeat lane 0 (a valid sample; their colour is not stored).
    const M8 lanes = M8::first(n);
    const I8 at = select(lanes, I8::loadu(g.sample + i), I8(g.sample[i]));
    const I8 triangle = select(lanes, I8::loadu(g.slot + i), I8(g.slot[i]));
    const I8 x = (at & I8(63)) + I8(g.tx0);  // sample index = 64 * row + column
    const I8 y = srl(at, 6) + I8(g.ty0);
    const F8 depth = as_float(select(lanes, I8::loadu(g.depth + i), I8(g.depth[i])));
    interpolate_visible<kVaryings>(g.planes, g.num_varyings, g.derivatives, g.ssaa, triangle, x, y,
                                   depth, batch);
    batch.mask = lanes;
    F8 rgb[3];
    shader.shade(batch, rgb);
    // Entries i.. (the unsorted list: lanes past n land in the list's padding or are overwritten
    // by the next batch), or eight neighbours: one store per channel.
    const int32_t* d = g.dest ? g.dest + i : nullptr;
    if (!d || (n == 8 && d[7] - d[0] == 7)) {
      const int first = d ? d[0] : i;
      for (int c = 0; c < 3; ++c) rgb[c].storeu(g.color[c] + first);
    } else {
      alignas(32) float rgb_lanes[3][8];
      for (int c = 0; c < 3; ++c) rgb[c].store(rgb_lanes[c]);
      for (int k = 0; k < n; ++k)
        for (int c = 0; c < 3; ++c) g.color[c][d[k]] = rgb_lanes[c][k];
    }
  }
}

// shade_group with the common varying counts fixed at compile time (the Phong/Blinn pipeline's:
// normal 3, with RGBA colour 7; with the world position 6, 10).
template <class Shader>
void shade_group_any(const Shader& shader, const ShadeGroup& g) {
  switch (g.num_varyings) {
    case 3: shade_group<3>(shader, g); break;
    case 6: shade_group<6>(shader, g); break;
    case 7: shade_group<7>(shader, g); break;
    case 10: shade_group<10>(shader, g); break;
    default: shade_group<-1>(shader, g); break;
  }
}

}  // namespace specula::raster

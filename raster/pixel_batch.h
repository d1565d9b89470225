// What the rasterizer hands a shader: eight samples ("lanes") of one draw call with their
// perspective-correct interpolated attributes ("varyings") and screen-space derivatives.
//
// A Shader for raster/ (see raster/frame.h) is any type with
//     void shade(const PixelBatch& batch, F8 rgb[3]) const;
// which writes linear colour for the lanes in batch.mask (other lanes are ignored). shade() runs
// after visibility is resolved: once per visible sample, never for a sample that failed the depth
// test, and the lanes of one batch may come from different triangles of the same draw.
// Alpha-masked draws (DrawInput::needs_discard) also need
//     M8 discard(const PixelBatch& batch) const;   // lanes to drop
// which the rasterization pass calls for the lanes that passed the depth test, before depth is
// written; a discarded lane leaves depth and colour untouched.
#pragma once

#include <cstdint>

#include "shading/lanes.h"

namespace specula::raster {

// Attributes interpolated per vertex (world position, normal, colour, uv, ... as the pipeline
// chooses). Their count is set per frame.
inline constexpr int kMaxVaryings = 20;

struct PixelBatch {
  I8 x, y;            // sample position on the sample grid (pixel * ssaa + sub-sample; centre +0.5)
  M8 mask;            // lanes to shade: covered and passed depth
  M8 front_facing;    // per lane: the triangle is front facing in screen space
  F8 depth;           // reversed-Z depth written for the lane (1 near, 0 far)
  F8 w;               // clip-space w (1 / the interpolated 1/w); set when num_varyings > 0
  uint32_t draw = 0;  // index of the draw call; every lane of a batch belongs to the same draw
  int num_varyings = 0;
  F8 varying[kMaxVaryings];  // interpolated attribute values, perspective correct
  F8 ddx[kMaxVaryings];      // d(varying)/dx per output pixel (when FrameDesc::needs_derivatives)
  F8 ddy[kMaxVaryings];      // d(varying)/dy per pixel
};

}  // namespace specula::raster

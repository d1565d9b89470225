// What the rasterizer hands a shader: eight samples ("lanes") of one draw call with their
// perspective-correct interpolated attributes ("varyings") and screen-space derivatives.
//
// A Shader for raster/ is any type with
//     void shade(const PixelBatch& batch, F8 rgb[3]) const;
// which writes linear colour for the lanes in batch.mask (other lanes are ignored), and may
// narrow nothing: discarding (alpha mask) is done by returning `M8` from
//     M8 discard(const PixelBatch& batch) const;   // optional, see raster/frame.h
// The rasterizer never calls a shader for a lane that failed the depth test.
#pragma once

#include <cstdint>

#include "shading/lanes.h"

namespace specula::raster {

// Attributes interpolated per vertex (world position, normal, colour, uv, ... as the pipeline
// chooses). Their count is set per frame.
inline constexpr int kMaxVaryings = 16;

struct PixelBatch {
  I8 x, y;            // sample position in pixels (integer; the sample centre is +0.5)
  M8 mask;            // lanes to shade: covered and passed depth
  M8 front_facing;    // per lane: the triangle is front facing in screen space
  F8 depth;           // reversed-Z depth written for the lane (1 near, 0 far)
  uint32_t draw = 0;  // index of the draw call; every lane of a batch belongs to the same draw
  int num_varyings = 0;
  F8 varying[kMaxVaryings];  // interpolated attribute values, perspective correct
  F8 ddx[kMaxVaryings];      // d(varying)/dx per pixel (filled when the frame asks for them)
  F8 ddy[kMaxVaryings];      // d(varying)/dy per pixel
};

}  // namespace specula::raster

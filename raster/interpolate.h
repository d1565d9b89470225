// Perspective-correct attributes of eight samples from their triangles' planes (each lane may
// come from a different triangle). Evaluated per sample from the plane equations, never stepped
// (docs/design.md determinism): a/w and 1/w are affine in screen space, a = (a/w) / (1/w).
// Derivatives: d(a)/dx = (d(a/w)/dx - a d(1/w)/dx) / (1/w), scaled from per sample to per pixel.
// Source: M. Olano, T. Greer, "Triangle scan conversion using 2D homogeneous coordinates", 1997.
#pragma once

#include "raster/pixel_batch.h"
#include "raster/plane_layout.h"
#include "shading/lanes.h"

namespace specula::raster {

// Plane floats [0, count) of eight lanes' triangles, one F8 per float of a plane record (stride
// floats, a multiple of 8 >= count): broadcast when every lane has the same triangle (big
// triangles), else each lane's record read with plain loads and transposed eight floats at a
// time — a gather per float costs about four times as much. Same values either way, so the
// results are identical. kCount >= 0 fixes count at compile time (the loops unroll).
template <int kCount = -1>
inline void fetch_planes(const float* planes, int stride, int count, I8 slot,
                         F8* out /* round_up(count, 8) */) {
  if constexpr (kCount >= 0) count = kCount;
  alignas(32) int32_t slots[8];
  slot.store(slots);
  if (all(slot == I8(slots[0]))) {
    const float* record = planes + static_cast<std::size_t>(slots[0]) * stride;
    for (int i = 0; i < count; ++i) out[i] = F8(record[i]);
    return;
  }
  const float* record[8];
  for (int k = 0; k < 8; ++k) record[k] = planes + static_cast<std::size_t>(slots[k]) * stride;
  for (int first = 0; first < count; first += 8) {
    F8* block = out + first;
    // Eight floats from `first`: records are whole rows of eight (plane_layout.h); floats past
    // `count` are read and ignored.
    for (int k = 0; k < 8; ++k) block[k] = F8::loadu(record[k] + first);
    transpose8(block);
  }
}

namespace detail {
// Everything but depth (see interpolate_visible()); `plane` holds the first
// plane_fields(num_varyings) floats of each lane's record. kVaryings >= 0 fixes
// num_varyings at compile time.
template <int kVaryings = -1>
inline void interpolate_attributes(const F8* plane, int num_varyings, bool derivatives, float ssaa,
                                   I8 x, I8 y, F8 dx, F8 dy, PixelBatch& batch) {
  if constexpr (kVaryings >= 0) num_varyings = kVaryings;
  auto eval = [&](int at) { return fma(plane[at + 1], dx, fma(plane[at + 2], dy, plane[at])); };
  batch.x = x;
  batch.y = y;
  batch.front_facing = plane[kPlaneFront] > F8(0.5f);
  batch.num_varyings = num_varyings;
  if (num_varyings == 0) return;
  const F8 inv_w = eval(kPlaneInvW);
  const F8 w = F8(1.0f) / inv_w;  // exact division: no rcp estimate on a pixel path
  batch.w = w;
  const F8 qx = plane[kPlaneInvW + 1], qy = plane[kPlaneInvW + 2];
  const F8 per_pixel = w * F8(ssaa);
  for (int j = 0; j < num_varyings; ++j) {
    const int at = kPlaneVaryings + 3 * j;
    const F8 a = eval(at) * w;
    batch.varying[j] = a;
    if (derivatives) {
      batch.ddx[j] = fnma(a, qx, plane[at + 1]) * per_pixel;
      batch.ddy[j] = fnma(a, qy, plane[at + 2]) * per_pixel;
    }
  }
}
}  // namespace detail

// Attributes of eight samples whose depth is known (the visibility buffer's, or the depth the
// raster pass just evaluated): planes is the frame's plane array, slot the triangle per lane
// (valid in every lane), x, y samples. kVaryings >= 0 fixes num_varyings at compile time (for the
// common counts: the loops unroll).
template <int kVaryings = -1>
inline void interpolate_visible(const float* planes, int num_varyings, bool derivatives, float ssaa,
                                I8 slot, I8 x, I8 y, F8 depth, PixelBatch& batch) {
  if constexpr (kVaryings >= 0) num_varyings = kVaryings;
  constexpr int kCount = kVaryings >= 0 ? plane_fields(kVaryings) : -1;
  F8 plane[(plane_stride(kVaryings >= 0 ? kVaryings : kMaxVaryings) + 7) / 8 * 8];
  fetch_planes<kCount>(planes, plane_stride(num_varyings), plane_fields(num_varyings), slot, plane);
  const F8 dx = (to_float(x) + F8(0.5f)) - plane[kPlaneX0];
  const F8 dy = (to_float(y) + F8(0.5f)) - plane[kPlaneY0];
  batch.depth = depth;
  detail::interpolate_attributes<kVaryings>(plane, num_varyings, derivatives, ssaa, x, y, dx, dy,
                                            batch);
}

}  // namespace specula::raster

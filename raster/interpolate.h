// Perspective-correct attributes of eight samples from their triangles' planes (each lane may
// come from a different triangle). Evaluated per sample from the plane equations, never stepped
// (DESIGN.md determinism): a/w and 1/w are affine in screen space, a = (a/w) / (1/w).
// Derivatives: d(a)/dx = (d(a/w)/dx - a d(1/w)/dx) / (1/w), scaled from per sample to per pixel.
// Source: M. Olano, T. Greer, "Triangle scan conversion using 2D homogeneous coordinates", 1997.
#pragma once

#include "raster/pixel_batch.h"
#include "raster/triangle_setup.h"
#include "shading/lanes.h"

namespace specula::raster {

// Plane values for eight lanes: gathered per lane, or broadcast when every lane has the same
// triangle (big triangles; same values either way, so the results are identical).
struct PlaneFetch {
  const float* planes;
  I8 base;              // slot * stride per lane
  const float* shared;  // non-null: all lanes read this triangle's planes
  F8 operator()(int at) const {
    return shared != nullptr ? F8(shared[at]) : gather(planes, base + I8(at));
  }
};

// planes: the frame's plane array; slot: triangle per lane (valid in every lane); x, y: samples.
inline void interpolate(const float* planes, int num_varyings, bool derivatives, float ssaa,
                        I8 slot, I8 x, I8 y, PixelBatch& batch) {
  const int stride = plane_stride(num_varyings);
  const int32_t slot0 = slot[0];
  const PlaneFetch fetch{planes, slot * I8(stride),
                         all(slot == I8(slot0)) ? planes + static_cast<std::size_t>(slot0) * stride : nullptr};
  const F8 dx = (to_float(x) + F8(0.5f)) - fetch(kPlaneX0);
  const F8 dy = (to_float(y) + F8(0.5f)) - fetch(kPlaneY0);
  auto eval = [&](int at) { return fma(fetch(at + 1), dx, fma(fetch(at + 2), dy, fetch(at))); };
  batch.x = x;
  batch.y = y;
  batch.front_facing = fetch(kPlaneFront) > F8(0.5f);
  batch.depth = eval(kPlaneDepth);
  batch.num_varyings = num_varyings;
  if (num_varyings == 0) return;
  const F8 inv_w = eval(kPlaneInvW);
  const F8 w = F8(1.0f) / inv_w;  // exact division: no rcp estimate on a pixel path
  F8 qx(0.0f), qy(0.0f);
  if (derivatives) {
    qx = fetch(kPlaneInvW + 1);
    qy = fetch(kPlaneInvW + 2);
  }
  const F8 per_pixel = w * F8(ssaa);
  for (int j = 0; j < num_varyings; ++j) {
    const int at = kPlaneVaryings + 3 * j;
    const F8 fx = fetch(at + 1), fy = fetch(at + 2);
    const F8 a = fma(fx, dx, fma(fy, dy, fetch(at))) * w;
    batch.varying[j] = a;
    if (derivatives) {
      batch.ddx[j] = fnma(a, qx, fx) * per_pixel;
      batch.ddy[j] = fnma(a, qy, fy) * per_pixel;
    }
  }
}

}  // namespace specula::raster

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

// planes: the frame's plane array; slot: triangle per lane (valid in every lane); x, y: samples.
inline void interpolate(const float* planes, int num_varyings, bool derivatives, float ssaa,
                        I8 slot, I8 x, I8 y, PixelBatch& batch) {
  const I8 base = slot * I8(plane_stride(num_varyings));
  const F8 dx = (to_float(x) + F8(0.5f)) - gather(planes, base + I8(kPlaneX0));
  const F8 dy = (to_float(y) + F8(0.5f)) - gather(planes, base + I8(kPlaneY0));
  auto eval = [&](int at) {
    const F8 f0 = gather(planes, base + I8(at)), fx = gather(planes, base + I8(at + 1)),
             fy = gather(planes, base + I8(at + 2));
    return fma(fx, dx, fma(fy, dy, f0));
  };
  batch.x = x;
  batch.y = y;
  batch.front_facing = gather(planes, base + I8(kPlaneFront)) > F8(0.5f);
  batch.depth = eval(kPlaneDepth);
  batch.num_varyings = num_varyings;
  if (num_varyings == 0) return;
  const F8 inv_w = eval(kPlaneInvW);
  const F8 w = F8(1.0f) / inv_w;  // exact division: no rcp estimate on a pixel path
  F8 qx(0.0f), qy(0.0f);
  if (derivatives) {
    qx = gather(planes, base + I8(kPlaneInvW + 1));
    qy = gather(planes, base + I8(kPlaneInvW + 2));
  }
  const F8 per_pixel = w * F8(ssaa);
  for (int j = 0; j < num_varyings; ++j) {
    const int at = kPlaneVaryings + 3 * j;
    const F8 f0 = gather(planes, base + I8(at)), fx = gather(planes, base + I8(at + 1)),
             fy = gather(planes, base + I8(at + 2));
    const F8 a = fma(fx, dx, fma(fy, dy, f0)) * w;
    batch.varying[j] = a;
    if (derivatives) {
      batch.ddx[j] = fnma(a, qx, fx) * per_pixel;
      batch.ddy[j] = fnma(a, qy, fy) * per_pixel;
    }
  }
}

}  // namespace specula::raster

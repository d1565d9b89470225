// Eight-wide triangle setup (see triangle_setup.h for sources and formats).
#include "raster/triangle_setup.h"

#include <algorithm>

#include "raster/fixed_point.h"
#include "shading/lanes.h"

namespace specula::raster {

namespace {

// The rows a horizontal edge (a == 0) admits: b*(256y + 128) + c >= 0, returned as [begin, end).
void horizontal_edge_rows(int64_t b, int64_t c, int32_t& y_begin, int32_t& y_end) {
  const int64_t n = 128 * b + c;
  if (b > 0) {
    const int64_t first = -floor_div(n, 256 * b);
    if (first > y_begin) y_begin = static_cast<int32_t>(std::min<int64_t>(first, y_end));
  } else {
    const int64_t end = floor_div(n, -256 * b) + 1;
    if (end < y_end) y_end = static_cast<int32_t>(std::max<int64_t>(end, y_begin));
  }
}

// Plane gradient of a value with vertex values f0, f1, f2: (d/dx, d/dy) per sample, from the
// vertex offsets dx1, dy1, dx2, dy2 (samples) and 1/det.
inline void plane(D8 f0, D8 f1, D8 f2, D8 dx1, D8 dy1, D8 dx2, D8 dy2, D8 inv_det, F8& fx, F8& fy) {
  const D8 d1 = f1 - f0, d2 = f2 - f0;
  fx = to_float((d1 * dy2 - d2 * dy1) * inv_det);
  fy = to_float((d2 * dx1 - d1 * dx2) * inv_det);
}

}  // namespace

unsigned setup_triangles(const SetupVertices& v, const uint32_t* index, const uint32_t* slot,
                         int count, const SetupDraw& draw, RasterTriangle* raster, float* planes) {
  alignas(32) int32_t i0s[8], i1s[8], i2s[8];
  for (int i = 0; i < 8; ++i) {
    const int t = i < count ? i : 0;  // pad with a real triangle; its lanes are dropped
    i0s[i] = static_cast<int32_t>(index[3 * t]);
    i1s[i] = static_cast<int32_t>(index[3 * t + 1]);
    i2s[i] = static_cast<int32_t>(index[3 * t + 2]);
  }
  const I8 i0 = I8::load(i0s);
  I8 i1 = I8::load(i1s), i2 = I8::load(i2s);
  const I8 X0 = gather(v.x, i0), Y0 = gather(v.y, i0);
  I8 X1 = gather(v.x, i1), Y1 = gather(v.y, i1), X2 = gather(v.x, i2), Y2 = gather(v.y, i2);

  // Twice the signed area in 1/65536 sample^2, exact in double (|products| < 2^49). y points down,
  // so a counter-clockwise triangle in NDC has a negative area here.
  const D8 area = D8(X1 - X0) * D8(Y2 - Y0) - D8(X2 - X0) * D8(Y1 - Y0);
  const M8 negative = area < D8(0.0), positive = area > D8(0.0);
  const M8 front = draw.front_ccw ? negative : positive;
  M8 keep = M8::first(count) & (negative | positive);
  if (draw.cull == CullMode::back) keep &= front;
  if (draw.cull == CullMode::front) keep = andnot(keep, front);
  if (none(keep)) return 0;

  // Normalise the winding to positive area: swap vertices 1 and 2.
  {
    const I8 t1 = select(negative, i2, i1), t2 = select(negative, i1, i2);
    i1 = t1, i2 = t2;
    const I8 x1 = select(negative, X2, X1), x2 = select(negative, X1, X2);
    const I8 y1 = select(negative, Y2, Y1), y2 = select(negative, Y1, Y2);
    X1 = x1, X2 = x2, Y1 = y1, Y2 = y2;
  }

  // Sample box: centres 256x + 128 in [min X, max X], clamped to the grid (>> is floor).
  const I8 x_begin = max(I8(0), (min(X0, min(X1, X2)) + I8(127)) >> kSubpixelBits);
  const I8 x_end = min(I8(draw.viewport.width), ((max(X0, max(X1, X2)) - I8(128)) >> kSubpixelBits) + I8(1));
  const I8 y_begin = max(I8(0), (min(Y0, min(Y1, Y2)) + I8(127)) >> kSubpixelBits);
  const I8 y_end = min(I8(draw.viewport.height), ((max(Y0, max(Y1, Y2)) - I8(128)) >> kSubpixelBits) + I8(1));
  keep &= (x_begin < x_end) & (y_begin < y_end);
  if (none(keep)) return 0;

  // Planes relative to vertex 0, in samples: det = dx1 dy2 - dx2 dy1 = area / 65536 (> 0).
  const float kInvOne = 1.0f / kSubpixelOne;
  const D8 inv_one(static_cast<double>(kInvOne));
  const D8 dx1 = D8(X1 - X0) * inv_one, dy1 = D8(Y1 - Y0) * inv_one;
  const D8 dx2 = D8(X2 - X0) * inv_one, dy2 = D8(Y2 - Y0) * inv_one;
  const D8 inv_det = D8(65536.0) / select(negative, -area, area);
  const F8 d0 = gather(v.depth, i0), d1 = gather(v.depth, i1), d2 = gather(v.depth, i2);
  const F8 q0 = gather(v.inv_w, i0), q1 = gather(v.inv_w, i1), q2 = gather(v.inv_w, i2);
  F8 zx, zy, qx, qy;
  plane(D8(d0), D8(d1), D8(d2), dx1, dy1, dx2, dy2, inv_det, zx, zy);
  plane(D8(q0), D8(q1), D8(q2), dx1, dy1, dx2, dy2, inv_det, qx, qy);
  const F8 x0f = to_float(X0) * F8(kInvOne), y0f = to_float(Y0) * F8(kInvOne);

  // The edge equations are not stored: the raster pass derives them from the vertices.
  alignas(32) int32_t vx[3][8], vy[3][8], xb[8], xe[8], yb[8], ye[8];
  X0.store(vx[0]), X1.store(vx[1]), X2.store(vx[2]), Y0.store(vy[0]), Y1.store(vy[1]), Y2.store(vy[2]);
  alignas(32) float x0s[8], y0s[8], z0s[8], zxs[8], zys[8], q0s[8], qxs[8], qys[8], fronts[8];
  x_begin.store(xb), x_end.store(xe), y_begin.store(yb), y_end.store(ye);
  x0f.store(x0s), y0f.store(y0s), d0.store(z0s), zx.store(zxs), zy.store(zys);
  q0.store(q0s), qx.store(qxs), qy.store(qys);
  select(front, F8(1.0f), F8(0.0f)).store(fronts);

  const int nv = v.num_varyings, stride = plane_stride(nv);
  const unsigned keep_bits = keep.bits();
  for (int i = 0; i < count; ++i) {
    if (!((keep_bits >> i) & 1u)) continue;
    RasterTriangle& t = raster[slot[i]];
    for (int k = 0; k < 3; ++k) t.x[k] = vx[k][i], t.y[k] = vy[k][i];
    int32_t y_begin = yb[i], y_end = ye[i];
    if (t.y[0] == t.y[1] || t.y[1] == t.y[2] || t.y[2] == t.y[0]) {  // a horizontal edge
      const EdgeEquations e = edge_equations(t);
      for (int k = 0; k < 3; ++k)
        if (e.a[k] == 0) horizontal_edge_rows(e.b[k], e.c[k], y_begin, y_end);
    }
    // In [0, 16384] (the sample box is clamped to the grid): int16.
    t.x_begin = static_cast<int16_t>(xb[i]), t.x_end = static_cast<int16_t>(xe[i]);
    t.y_begin = static_cast<int16_t>(y_begin), t.y_end = static_cast<int16_t>(y_end);
    t.z0 = z0s[i], t.zx = zxs[i], t.zy = zys[i];
    t.draw = draw.draw;
    t.discard = draw.discard ? 1u : 0u;
    float* p = planes + static_cast<std::size_t>(slot[i]) * stride;
    p[kPlaneX0] = x0s[i], p[kPlaneY0] = y0s[i], p[kPlaneFront] = fronts[i];
    float* depth = p + plane_depth(nv);
    depth[0] = z0s[i], depth[1] = zxs[i], depth[2] = zys[i];
    p[kPlaneInvW] = q0s[i], p[kPlaneInvW + 1] = qxs[i], p[kPlaneInvW + 2] = qys[i];
  }

  // a/w planes, one varying at a time.
  for (int j = 0; j < nv; ++j) {
    const I8 jj(j), n(nv);
    const F8 a0 = gather(v.varyings, i0 * n + jj), a1 = gather(v.varyings, i1 * n + jj),
             a2 = gather(v.varyings, i2 * n + jj);
    const D8 f0 = D8(a0) * D8(q0), f1 = D8(a1) * D8(q1), f2 = D8(a2) * D8(q2);
    F8 fx, fy;
    plane(f0, f1, f2, dx1, dy1, dx2, dy2, inv_det, fx, fy);
    alignas(32) float f0s[8], fxs[8], fys[8];
    to_float(f0).store(f0s), fx.store(fxs), fy.store(fys);
    for (int i = 0; i < count; ++i) {
      if (!((keep_bits >> i) & 1u)) continue;
      float* p = planes + static_cast<std::size_t>(slot[i]) * stride + kPlaneVaryings + 3 * j;
      p[0] = f0s[i], p[1] = fxs[i], p[2] = fys[i];
    }
  }
  return keep_bits;
}

}  // namespace specula::raster

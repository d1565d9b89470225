// Eight-wide triangle setup (see triangle_setup.h for sources and formats).
#include "raster/triangle_setup.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace specula::raster {

namespace {

// Plane gradient of a value with vertex values f0, f1, f2: (d/dx, d/dy) per sample, from the
// vertex offsets dx1, dy1, dx2, dy2 and 1/det (any common scale: setup passes 24.8 offsets).
inline void plane(D8 f0, D8 f1, D8 f2, D8 dx1, D8 dy1, D8 dx2, D8 dy2, D8 inv_det, F8& fx, F8& fy) {
  const D8 d1 = f1 - f0, d2 = f2 - f0;
  fx = to_float((d1 * dy2 - d2 * dy1) * inv_det);
  fy = to_float((d2 * dx1 - d1 * dx2) * inv_det);
}

// The rows that edge k's horizontal case (a = 0, edge from (Xi, Y) to (Xj, Y), b = Xj - Xi != 0)
// admits, narrowing [y_begin, y_end) where a == 0: E = b (256y + 128 - Y) - bias >= 0 (24.8 units).
//   b > 0 (a top edge, bias 0): 256y + 128 >= Y, first row ceil((Y - 128) / 256) = (Y + 127) >> 8;
//   b < 0 (bias 1, so E = 0 fails): 256y + 128 < Y, last row floor((Y - 129) / 256).
// Exact in int32 (|Y| <= 2^23 + 1), the same rows as the int64 edge test at every row.
inline void horizontal_edge_rows(I8 yi, I8 yj, I8 b, I8& y_begin, I8& y_end) {
  const M8 horizontal = yi == yj;
  const I8 first = min((yi + I8(127)) >> kSubpixelBits, y_end);
  const I8 end = max(((yi - I8(129)) >> kSubpixelBits) + I8(1), y_begin);
  y_begin = select(horizontal & (b > I8(0)), max(y_begin, first), y_begin);
  y_end = select(horizontal & (b < I8(0)), min(y_end, end), y_end);
}

// Writes eight 8-float rows, one per lane (m[f] holds field f of every lane), to out + r * stride
// for the r-th lane of `keep` (so kept lanes land without gaps). Transposes m in place.
inline void store_rows(F8 m[8], unsigned keep, float* out, std::size_t stride) {
  transpose8(m);
  if (keep == 0xffu) {
    for (int i = 0; i < 8; ++i) m[i].storeu(out + i * stride);
    return;
  }
  for (std::size_t r = 0; keep != 0; keep &= keep - 1, ++r)
    m[__builtin_ctz(keep)].storeu(out + r * stride);
}

// The row layout below.
static_assert(offsetof(RasterTriangle, x_begin) == 24 && offsetof(RasterTriangle, y_begin) == 28 &&
              offsetof(RasterTriangle, z0) == 32 && offsetof(RasterTriangle, draw) == 44 &&
              offsetof(RasterTriangle, discard) == 48 && offsetof(RasterTriangle, slot) == 52);

}  // namespace

unsigned setup_triangles(const SetupVertices& v, const SetupRecords& records, I8 i0, I8 i1, I8 i2,
                         M8 active, const SetupDraw& draw, uint32_t first_slot,
                         RasterTriangle* raster, float* planes, I8 box[2]) {
  if (none(active)) return 0;
  i0 = select(active, i0, I8(0)), i1 = select(active, i1, I8(0)), i2 = select(active, i2, I8(0));
  const F8* r0 = records.vertex[0];
  F8 r1[4], r2[4];  // swapped below where the winding is negative
  for (int f = 0; f < 4; ++f) r1[f] = records.vertex[1][f], r2[f] = records.vertex[2][f];
  const I8 X0 = as_int(r0[0]), Y0 = as_int(r0[1]);
  I8 X1 = as_int(r1[0]), Y1 = as_int(r1[1]), X2 = as_int(r2[0]), Y2 = as_int(r2[1]);

  // Twice the signed area in 1/65536 sample^2, exact in double (|products| < 2^49). y points down,
  // so a counter-clockwise triangle in NDC has a negative area here.
  const D8 area = D8(X1 - X0) * D8(Y2 - Y0) - D8(X2 - X0) * D8(Y1 - Y0);
  const M8 negative = area < D8(0.0), positive = area > D8(0.0);
  const M8 front = draw.front_ccw ? negative : positive;
  M8 keep = active & (negative | positive);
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
    for (int f = 2; f < 4; ++f) {  // depth, 1/w
      const F8 f1 = select(negative, r2[f], r1[f]), f2 = select(negative, r1[f], r2[f]);
      r1[f] = f1, r2[f] = f2;
    }
  }

  // Sample box: centres 256x + 128 in [min X, max X], clamped to the grid (>> is floor).
  const I8 x_begin = max(I8(0), (min(X0, min(X1, X2)) + I8(127)) >> kSubpixelBits);
  const I8 x_end = min(I8(draw.viewport.width), ((max(X0, max(X1, X2)) - I8(128)) >> kSubpixelBits) + I8(1));
  I8 y_begin = max(I8(0), (min(Y0, min(Y1, Y2)) + I8(127)) >> kSubpixelBits);
  I8 y_end = min(I8(draw.viewport.height), ((max(Y0, max(Y1, Y2)) - I8(128)) >> kSubpixelBits) + I8(1));
  keep &= (x_begin < x_end) & (y_begin < y_end);
  if (none(keep)) return 0;
  // Rows of horizontal edges are exact here (edges k = 1->2, 2->0, 0->1; b = Xj - Xi).
  horizontal_edge_rows(Y1, Y2, X2 - X1, y_begin, y_end);
  horizontal_edge_rows(Y2, Y0, X0 - X2, y_begin, y_end);
  horizontal_edge_rows(Y0, Y1, X1 - X0, y_begin, y_end);

  // Planes relative to vertex 0, per sample: with vertex offsets in samples (dx = DX / 256) the
  // gradient is (df1 dy2 - df2 dy1) / det, det = area / 65536 (> 0). Here the 24.8 offsets DX, DY
  // are used and 1/det is 256 / area: the same doubles bit for bit (scaling by 2^-8 is exact and
  // commutes with rounding), with four products fewer.
  const float kInvOne = 1.0f / kSubpixelOne;
  const D8 dx1(X1 - X0), dy1(Y1 - Y0), dx2(X2 - X0), dy2(Y2 - Y0);
  const D8 inv_det = D8(256.0) / select(negative, -area, area);
  const F8 d0 = r0[2], d1 = r1[2], d2 = r2[2];
  const F8 q0 = r0[3], q1 = r1[3], q2 = r2[3];
  F8 zx, zy, qx, qy;
  plane(D8(d0), D8(d1), D8(d2), dx1, dy1, dx2, dy2, inv_det, zx, zy);
  plane(D8(q0), D8(q1), D8(q2), dx1, dy1, dx2, dy2, inv_det, qx, qy);
  const unsigned keep_bits = keep.bits();

  // RasterTriangle rows: dwords 0-7 vertices and the sample box (int16 pairs, low half first:
  // both in [0, 16384]), 8-15 depth plane, draw, discard, slot (written after) and padding.
  box[0] = x_begin | (x_end << 16), box[1] = y_begin | (y_end << 16);
  {
    F8 row[8] = {as_float(X0), as_float(X1), as_float(X2), as_float(Y0), as_float(Y1), as_float(Y2),
                 as_float(box[0]), as_float(box[1])};
    float* out = reinterpret_cast<float*>(raster);
    store_rows(row, keep_bits, out, sizeof(RasterTriangle) / sizeof(float));
    const F8 draw_index = as_float(I8(static_cast<int32_t>(draw.draw)));
    const F8 discard = as_float(I8(draw.discard ? 1 : 0));
    F8 rest[8] = {d0, zx, zy, draw_index, discard, F8(0.0f), F8(0.0f), F8(0.0f)};
    if (keep_bits == 0xffu) {
      rest[5] = as_float(I8(static_cast<int32_t>(first_slot)) + I8::step());
    }
    store_rows(rest, keep_bits, out + 8, sizeof(RasterTriangle) / sizeof(float));
    if (keep_bits != 0xffu) {
      const int kept = __builtin_popcount(keep_bits);
      for (int r = 0; r < kept; ++r) raster[r].slot = first_slot + static_cast<uint32_t>(r);
    }
  }

  // Plane records (plane_layout.h), written eight floats at a time.
  const int nv = v.num_varyings, fields = plane_fields(nv), stride = plane_stride(nv);
  F8 field[plane_stride(kMaxVaryings)];
  field[kPlaneX0] = to_float(X0) * F8(kInvOne), field[kPlaneY0] = to_float(Y0) * F8(kInvOne);
  field[kPlaneFront] = select(front, F8(1.0f), F8(0.0f));
  field[kPlaneInvW] = q0, field[kPlaneInvW + 1] = qx, field[kPlaneInvW + 2] = qy;
  // a/w planes. The vertices' varyings four at a time: a 16-byte read per lane and vertex and a
  // transpose (a gather per varying and vertex would take about a third of setup), where
  // the read stays inside the varyings (floats past the chunk's last varying are read and
  // ignored); the draw's last vertices take gathers.
  const I8 largest = max(max(i0, i1), i2);  // inactive lanes hold index 0
  const int64_t num_floats = static_cast<int64_t>(v.num_vertices) * nv;
  for (int c = 0; c < nv; c += 4) {
    // Lanes whose four floats from varying c end inside the array: index <= last_row (-1: none;
    // not the division of a negative room, which truncates to 0).
    const int64_t room = num_floats - c - 4;
    const int64_t last_row = room < 0 ? -1 : room / nv;
    F8 a[3][4];
    if (last_row >= 0 && all(largest <= I8(static_cast<int32_t>(std::min<int64_t>(last_row, INT32_MAX))))) {
      gather_records4(v.varyings + c, i0, a[0], nv);
      gather_records4(v.varyings + c, i1, a[1], nv);
      gather_records4(v.varyings + c, i2, a[2], nv);
    } else {
      const I8 n(nv);
      for (int j = c; j < std::min(c + 4, nv); ++j) {
        const I8 jj(j);
        a[0][j - c] = gather(v.varyings, i0 * n + jj), a[1][j - c] = gather(v.varyings, i1 * n + jj),
                 a[2][j - c] = gather(v.varyings, i2 * n + jj);
      }
    }
    for (int j = c; j < std::min(c + 4, nv); ++j) {
      const D8 f0 = D8(a[0][j - c]) * D8(q0), f1 = D8(a[1][j - c]) * D8(q1), f2 = D8(a[2][j - c]) * D8(q2);
      F8* f = &field[kPlaneVaryings + 3 * j];
      f[0] = to_float(f0);
      plane(f0, f1, f2, dx1, dy1, dx2, dy2, inv_det, f[1], f[2]);
    }
  }
  for (int k = fields; k < stride; ++k) field[k] = F8::zero();  // the last row's padding
  for (int c = 0; c < stride / 8; ++c)
    store_rows(&field[8 * c], keep_bits, planes + 8 * c, static_cast<std::size_t>(stride));
  return keep_bits;
}

}  // namespace specula::raster

// Triangle setup, eight triangles at a time in lanes: signed area, culling, winding
// normalisation, bounding box, exact integer edge equations with the top-left rule, and the
// attribute planes (depth, 1/w, a/w for each varying) relative to the snapped first vertex.
// Sources: J. Pineda, "A parallel algorithm for polygon rasterization", SIGGRAPH 1988 (edge
// functions); Direct3D 10 rasterization rules (top-left); M. Olano, T. Greer, "Triangle scan
// conversion using 2D homogeneous coordinates", 1997 (planes of a/w and 1/w).
//
// Formats: vertex positions are 24.8 fixed point in sample units (raster/snap.h), |X|,|Y| <= 2^23.
// Edge function E(X, Y) = a*X + b*Y + c in units of 1/65536 sample^2: a, b are differences of
// 24.8 coordinates (|a|, |b| <= 2^24 + 2, int32); c needs up to 2^49 (int64, exact, so it is the
// same whichever endpoint of the edge it is computed from — a shared edge is therefore
// bit-identical in both triangles, with opposite sign). Setup stores the vertices, not the
// equations; edge_equations() derives them where they are used.
// A sample centre (X, Y) = (256x + 128, 256y + 128) is covered when E >= 0 for all three edges; c
// already carries the top-left rule (-1 on edges that are neither top nor left, so E = 0 there
// fails).
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/frame.h"
#include "raster/plane_layout.h"
#include "raster/snap.h"
#include "shading/lanes.h"

namespace specula::raster {

// What the rasterization pass needs of a triangle, in one cache line: the frame keeps one per
// slot (Frame::State::triangles, which the tile bins index), and the edge equations are
// recomputed from the vertices (edge_equations()).
struct alignas(64) RasterTriangle {
  int32_t x[3], y[3];  // snapped vertices, 24.8, winding normalised (interior E > 0)
  // Samples that can be covered lie in [x_begin, x_end) x [y_begin, y_end), clamped to the grid
  // (<= 16384: int16); y is exact for horizontal edges (their rows are decided here, not per row).
  int16_t x_begin, x_end, y_begin, y_end;
  float z0, zx, zy;   // reversed-Z depth plane: z0 + zx*(x - x0) + zy*(y - y0), per sample, from
                      // vertex 0 (x0, y0) = (x[0], y[0]) / 256 in samples (exact in float)
  uint32_t draw;      // index of the draw in the frame
  uint32_t discard;   // 1: the draw's shader discards (evaluated in the raster pass)
  uint32_t slot;      // the triangle's slot in the frame (planes, draw)
};
static_assert(sizeof(RasterTriangle) == 64, "a bin entry is one cache line");

// The three edge functions E = a X + b Y + c of a triangle, edges k = (1->2), (2->0), (0->1):
// a = Yi - Yj, b = Xj - Xi, c = -(a Xi + b Yi) - (0 on top and left edges, else 1). Exact in
// int64 (|c| < 2^50), so a shared edge is the same in both triangles, with opposite sign.
struct EdgeEquations {
  int64_t c[3];  // 1/65536 sample^2, top-left bias included
  int32_t a[3];  // dE/dX (1/256 sample units of X)
  int32_t b[3];  // dE/dY
};
// Edge k's a, b, its start vertex (Xi, Yi) and the top-left bias (0 or 1): E = a (X - Xi) +
// b (Y - Yi) - bias, which the block path evaluates in int32 near the triangle.
struct EdgeFromVertex {
  int32_t a, b, xi, yi, bias;
};
inline EdgeFromVertex edge_from_vertex(const RasterTriangle& t, int k) {
  const int i = k == 2 ? 0 : k + 1, j = k == 0 ? 2 : k - 1;  // start (k+1)%3, end (k+2)%3
  const int32_t a = t.y[i] - t.y[j], b = t.x[j] - t.x[i];
  const bool top_left = a > 0 || (a == 0 && b > 0);
  return {a, b, t.x[i], t.y[i], top_left ? 0 : 1};
}
inline EdgeEquations edge_equations(const RasterTriangle& t) {
  EdgeEquations e;
  for (int k = 0; k < 3; ++k) {
    const EdgeFromVertex v = edge_from_vertex(t, k);
    e.a[k] = v.a, e.b[k] = v.b;
    e.c[k] = -(int64_t{v.a} * v.xi + int64_t{v.b} * v.yi) - v.bias;
  }
  return e;
}

// The least and greatest value of edge k's E over the sample centres of the box [x0, x1) x
// [y0, y1) (samples, non-empty): at opposite corners, exact in int64. max < 0: no sample of the
// box is on the inner side of the edge; min >= 0: every one is.
struct EdgeRange {
  int64_t min, max;
};
inline EdgeRange edge_range(const EdgeEquations& e, int k, int x0, int x1, int y0, int y1) {
  const int64_t a = e.a[k], b = e.b[k];
  const int64_t xl = 256 * int64_t{x0} + 128, xh = 256 * int64_t{x1 - 1} + 128;
  const int64_t yl = 256 * int64_t{y0} + 128, yh = 256 * int64_t{y1 - 1} + 128;
  const int64_t ax_lo = a * (a > 0 ? xl : xh), ax_hi = a * (a > 0 ? xh : xl);
  const int64_t by_lo = b * (b > 0 ? yl : yh), by_hi = b * (b > 0 ? yh : yl);
  return {e.c[k] + ax_lo + by_lo, e.c[k] + ax_hi + by_hi};
}

// Post-transform vertices a batch reads (indexed by the triangle's vertex indices).
struct SetupVertices {
  const SnappedVertex* vertex = nullptr;  // snapped position (24.8), reversed-Z depth, 1/w
  const float* varyings = nullptr;  // num_varyings per vertex (not divided by w)
  int num_varyings = 0;
  std::size_t num_vertices = 0;  // vertex[] and varyings[] hold this many vertices
};

struct SetupDraw {
  Viewport viewport;
  CullMode cull = CullMode::back;
  bool front_ccw = true;
  uint32_t draw = 0;
  bool discard = false;
};

// A batch's vertex records as setup reads them: vertex[k][f] is field f (x, y, depth, inv_w of
// SnappedVertex) of vertex k of each lane's triangle. The caller loads them (load_setup_records)
// and looks at them first: DrawSetup reads classify_and_snap's outside flag in inv_w.
struct SetupRecords {
  F8 vertex[3][4];
};
// The records of vertices i0, i1, i2 (every lane's index must be a vertex): two 16-byte loads
// per lane pair cost less than four gathers of one field each.
inline void load_setup_records(const SetupVertices& v, I8 i0, I8 i1, I8 i2, SetupRecords& r) {
  const float* records = reinterpret_cast<const float*>(v.vertex);
  gather_records4(records, i0, r.vertex[0]), gather_records4(records, i1, r.vertex[1]),
      gather_records4(records, i2, r.vertex[2]);
}

// Sets up the triangles of the lanes in `active`, whose vertex indices into `vertices` are i0, i1,
// i2 and whose records are `records` (load_setup_records of those indices; index 0 must be a
// vertex when any lane is active; other lanes' indices and records are not used). The kept ones
// (not culled by facing, zero area or an empty sample box) are written in lane order without gaps,
// straight into the frame's arrays: kept triangle r to raster[r] (with RasterTriangle::slot =
// first_slot + r) and planes[r * plane_stride]. Returns a bit per lane that was kept, and in
// box[0], box[1] every lane's sample box as written to RasterTriangle (x_begin | x_end << 16,
// y_begin | y_end << 16; meaningful in kept lanes), so that binning needs not gather it back.
// Writes whole 32-byte rows: raster and planes need room for every lane in `active`.
unsigned setup_triangles(const SetupVertices& vertices, const SetupRecords& records, I8 i0, I8 i1,
                         I8 i2, M8 active, const SetupDraw& draw, uint32_t first_slot,
                         RasterTriangle* raster, float* planes, I8 box[2]);

}  // namespace specula::raster

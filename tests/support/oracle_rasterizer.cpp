// Scalar half-space coverage oracle (see oracle_rasterizer.h).
#include "tests/support/oracle_rasterizer.h"

#include <algorithm>
#include <utility>

#include "raster/clip.h"
#include "raster/snap.h"

namespace specula::test {

namespace {

struct OracleVertex {
  int64_t x, y;          // 24.8 fixed point
  double depth, inv_w;   // from the clipped clip-space position, in double
  double weight[3];      // barycentric weights of the original vertices (linear in clip space)
};

// Edge function of the directed edge a -> b at point (px, py), all 24.8; > 0 inside for
// triangles with positive area (after winding normalisation). Units: 1/65536 sample^2.
int64_t edge(const OracleVertex& a, const OracleVertex& b, int64_t px, int64_t py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

// Top-left rule: a sample exactly on an edge belongs to the triangle when the edge is a left
// edge (interior to its right: y decreasing along it in y-down space) or a top edge
// (horizontal, interior below it).
bool is_top_left(const OracleVertex& a, const OracleVertex& b) {
  const int64_t dy = a.y - b.y, dx = b.x - a.x;
  return dy > 0 || (dy == 0 && dx > 0);
}

void rasterize_piece(OracleVertex v0, OracleVertex v1, OracleVertex v2, const raster::DrawInput& draw,
                     uint32_t triangle, const OracleOptions& options,
                     std::vector<OracleSample>& out) {
  const int64_t area = (v1.x - v0.x) * (v2.y - v0.y) - (v2.x - v0.x) * (v1.y - v0.y);
  if (area == 0) return;
  // y points down on screen, so a triangle counter-clockwise in NDC has negative area here.
  const bool front = draw.front_ccw ? area < 0 : area > 0;
  if (draw.cull == raster::CullMode::back && !front) return;
  if (draw.cull == raster::CullMode::front && front) return;
  if (area < 0) std::swap(v1, v2);
  const double inv_area = 1.0 / static_cast<double>(area < 0 ? -area : area);

  auto floor_div = [](int64_t a, int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); };
  // Samples whose centre lies in the bounding box, clamped to the grid.
  const int64_t xmin = std::min({v0.x, v1.x, v2.x}), xmax = std::max({v0.x, v1.x, v2.x});
  const int64_t ymin = std::min({v0.y, v1.y, v2.y}), ymax = std::max({v0.y, v1.y, v2.y});
  const int64_t x_lo = std::max<int64_t>({0, options.region_x0, floor_div(xmin - 128, 256)});
  const int64_t x_hi = std::min<int64_t>({options.width - 1, options.region_x1 - 1,
                                          floor_div(xmax - 128, 256) + 1});
  const int64_t y_lo = std::max<int64_t>({0, options.region_y0, floor_div(ymin - 128, 256)});
  const int64_t y_hi = std::min<int64_t>({options.height - 1, options.region_y1 - 1,
                                          floor_div(ymax - 128, 256) + 1});
  for (int64_t y = y_lo; y <= y_hi; ++y) {
    for (int64_t x = x_lo; x <= x_hi; ++x) {
      const int64_t px = 256 * x + 128, py = 256 * y + 128;
      const int64_t e0 = edge(v1, v2, px, py), e1 = edge(v2, v0, px, py), e2 = edge(v0, v1, px, py);
      const bool in0 = e0 > 0 || (e0 == 0 && is_top_left(v1, v2));
      const bool in1 = e1 > 0 || (e1 == 0 && is_top_left(v2, v0));
      const bool in2 = e2 > 0 || (e2 == 0 && is_top_left(v0, v1));
      if (!(in0 && in1 && in2)) continue;
      OracleSample s;
      s.x = static_cast<int>(x);
      s.y = static_cast<int>(y);
      s.triangle = triangle;
      s.front_facing = front;
      // Screen-space barycentrics of the piece, then perspective-correct weights.
      const double l0 = e0 * inv_area, l1 = e1 * inv_area, l2 = e2 * inv_area;
      s.depth = l0 * v0.depth + l1 * v1.depth + l2 * v2.depth;
      const double q0 = l0 * v0.inv_w, q1 = l1 * v1.inv_w, q2 = l2 * v2.inv_w;
      const double q = q0 + q1 + q2;
      for (int k = 0; k < 3; ++k)
        s.weight[k] = (q0 * v0.weight[k] + q1 * v1.weight[k] + q2 * v2.weight[k]) / q;
      out.push_back(s);
    }
  }
}

}  // namespace

void oracle_rasterize_triangle(const raster::DrawInput& draw, uint32_t triangle,
                               const OracleOptions& options, std::vector<OracleSample>& out) {
  const raster::Viewport viewport{options.width, options.height};
  const raster::ClipVolume volume(viewport, options.far_plane);
  raster::ClipVertex corner[3];
  unsigned any_out = 0, all_out = ~0u;
  for (int k = 0; k < 3; ++k) {
    const std::size_t index_pos = 3 * static_cast<std::size_t>(triangle) + k;
    if (index_pos >= draw.indices.size()) return;
    const uint32_t index = draw.indices[index_pos];
    if (index >= draw.positions.size()) return;
    corner[k].position = glm::dvec4(draw.positions[index]);
    if (!raster::is_finite(corner[k].position)) return;
    for (int j = 0; j < 3; ++j) corner[k].attribute[j] = j == k ? 1.0 : 0.0;
    const unsigned code = volume.outcode(corner[k].position);
    any_out |= code;
    all_out &= code;
  }
  if (all_out != 0) return;
  raster::ClipVertex poly[raster::kMaxClipVertices];
  int count = 3;
  if (any_out == 0) {
    for (int k = 0; k < 3; ++k) poly[k] = corner[k];
  } else {
    count = raster::clip_triangle(volume, corner, 3, any_out, poly);
  }
  OracleVertex v[raster::kMaxClipVertices];
  for (int i = 0; i < count; ++i) {
    const raster::SnappedVertex s = raster::snap_vertex(poly[i].position, viewport);
    v[i].x = s.x;
    v[i].y = s.y;
    v[i].inv_w = 1.0 / poly[i].position.w;
    v[i].depth = (poly[i].position.w - poly[i].position.z) * 0.5 * v[i].inv_w;
    for (int k = 0; k < 3; ++k) v[i].weight[k] = poly[i].attribute[k];
  }
  for (int i = 1; i + 1 < count; ++i) rasterize_piece(v[0], v[i], v[i + 1], draw, triangle, options, out);
}

std::vector<OracleSample> oracle_rasterize(const raster::DrawInput& draw,
                                           const OracleOptions& options) {
  std::vector<OracleSample> out;
  const uint32_t n = static_cast<uint32_t>(draw.indices.size() / 3);
  for (uint32_t t = 0; t < n; ++t) oracle_rasterize_triangle(draw, t, options, out);
  return out;
}

std::vector<int> oracle_coverage_count(const raster::DrawInput& draw, const OracleOptions& options) {
  std::vector<int> count(static_cast<std::size_t>(options.width) * options.height, 0);
  for (const OracleSample& s : oracle_rasterize(draw, options))
    ++count[static_cast<std::size_t>(s.y) * options.width + s.x];
  return count;
}

}  // namespace specula::test

// The coverage oracle: a slow, triangle-at-a-time, scalar half-space rasterizer, written
// independently of raster/'s fast path from the same rules (docs/design.md "Rasterization"):
// exact int64 edge functions of the 24.8 snapped vertices, sample centres at (x+1/2, y+1/2),
// the top-left rule (Direct3D convention, in y-down screen space with the winding normalised).
// It shares with the fast path only the definition of its input: clipping (raster/clip.h) and
// the snapped vertex (raster/snap.h). Source: J. Pineda, "A parallel algorithm for polygon
// rasterization", SIGGRAPH 1988.
//
// Besides coverage it returns, in double precision, each sample's reversed-Z depth and the
// perspective-correct barycentric weights of the ORIGINAL triangle's three vertices (also for
// triangles cut by the near plane), so a reference renderer can interpolate attributes exactly.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "raster/frame.h"

namespace specula::test {

struct OracleSample {
  int x = 0, y = 0;        // sample grid coordinates (centre at +0.5)
  uint32_t triangle = 0;   // index of the triangle in its draw (indices / 3)
  bool front_facing = false;
  double depth = 0;        // reversed-Z, (w - z) / (2w), affine in screen space
  double weight[3] = {};   // perspective-correct barycentrics of the original vertices, sum 1
};

struct OracleOptions {
  int width = 1, height = 1;  // sample grid
  bool far_plane = true;
  // Only samples in [region_x0, region_x1) x [region_y0, region_y1) are reported (a window into a
  // huge grid); the default is the whole grid.
  int region_x0 = 0, region_y0 = 0, region_x1 = 1 << 30, region_y1 = 1 << 30;
};

// Appends the samples covered by triangle `triangle` of `draw` (cull mode and winding from the
// draw). Invalid triangles (NaN/inf, index out of range) cover nothing.
void oracle_rasterize_triangle(const raster::DrawInput& draw, uint32_t triangle,
                               const OracleOptions& options, std::vector<OracleSample>& out);

// Every triangle of the draw, in order.
std::vector<OracleSample> oracle_rasterize(const raster::DrawInput& draw,
                                           const OracleOptions& options);

// How many triangles of `draw` cover each sample (row-major width x height).
std::vector<int> oracle_coverage_count(const raster::DrawInput& draw, const OracleOptions& options);

}  // namespace specula::test

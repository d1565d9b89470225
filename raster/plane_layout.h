// The plane record setup writes per triangle and the shading pass reads (Frame::State::planes,
// plane_stride(nv) floats a slot). Internal to raster/.
#pragma once

namespace specula::raster {

// Per triangle, the float planes the shading pass gathers (plane_stride(nv) floats):
//   [0] x0 [1] y0 [2] front (1 or 0) [3..5] 1/w plane, then for each varying (a/w at vertex 0,
//   d/dx, d/dy), then the depth plane; x, y in samples. Depth is last because the shading pass
//   reads the depth the visibility buffer holds and fetches only the floats before it
//   (plane_depth(nv) of them: 15 for 3 varyings, 24 for 6, whole blocks of eight lanes or nearly).
inline constexpr int kPlaneX0 = 0, kPlaneY0 = 1, kPlaneFront = 2, kPlaneInvW = 3, kPlaneVaryings = 6;
inline constexpr int plane_depth(int num_varyings) { return kPlaneVaryings + 3 * num_varyings; }
inline constexpr int plane_stride(int num_varyings) { return plane_depth(num_varyings) + 3; }
// Floats setup_triangles() may write past the last plane record.
inline constexpr int kPlaneSlack = 7;

}  // namespace specula::raster

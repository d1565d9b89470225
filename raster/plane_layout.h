// The plane record setup writes per triangle and the shading pass reads (Frame::State::planes,
// plane_stride(nv) floats a slot, 64-byte aligned array). Internal to raster/.
#pragma once

namespace specula::raster {

// Per triangle, the float planes the shading pass reads (plane_fields(nv) floats):
//   [0] x0 [1] y0 [2] front (1 or 0) [3..5] 1/w plane, then for each varying (a/w at vertex 0,
//   d/dx, d/dy); x, y in samples. No depth plane: the shading pass takes the depth the visibility
//   buffer holds, the discard path the depth it just computed (RasterTriangle has the plane).
inline constexpr int kPlaneX0 = 0, kPlaneY0 = 1, kPlaneFront = 2, kPlaneInvW = 3, kPlaneVaryings = 6;
inline constexpr int plane_fields(int num_varyings) { return kPlaneVaryings + 3 * num_varyings; }
// Records are whole rows of eight floats (zero padded), so that setup writes and the shading pass
// reads them eight floats at a time without running past a record: with 3 varyings a record is
// one cache line (16 floats), so fetching it is one miss and prefetching it one prefetch.
inline constexpr int plane_stride(int num_varyings) { return (plane_fields(num_varyings) + 7) / 8 * 8; }
inline constexpr int kPlaneRecordAlignment = 64;  // bytes: the planes array's alignment

}  // namespace specula::raster

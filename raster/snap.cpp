// Viewport transform and 24.8 snapping (see snap.h).
#include "raster/snap.h"

#include <cmath>

namespace specula::raster {

SnappedVertex snap_vertex(const glm::dvec4& clip, const Viewport& viewport) {
  const double inv_w = 1.0 / clip.w;
  // Sample units times 256: (ndc + 1) * width/2 * 256 = ndc * width*128 + width*128.
  const double half_x = 128.0 * viewport.width, half_y = 128.0 * viewport.height;
  const double sx = clip.x * inv_w * half_x + half_x;
  const double sy = half_y - clip.y * inv_w * half_y;
  SnappedVertex v;
  v.x = static_cast<int32_t>(std::nearbyint(sx));  // default rounding mode: half to even
  v.y = static_cast<int32_t>(std::nearbyint(sy));
  v.depth = static_cast<float>((clip.w - clip.z) * 0.5 * inv_w);
  v.inv_w = static_cast<float>(inv_w);
  return v;
}

}  // namespace specula::raster

// Homogeneous Sutherland-Hodgman clipping (see clip.h for sources and rules).
#include "raster/clip.h"

#include <cmath>

namespace specula::raster {

ClipVolume::ClipVolume(const Viewport& viewport, bool far) : far_plane(far) {
  // screen x = (x/w + 1) * width/2 in [-G, G]  <=>  x/w in [-1 - 2G/width, 2G/width - 1];
  // screen y = (1 - y/w) * height/2 in [-G, G] <=>  y/w in [1 - 2G/height, 1 + 2G/height].
  const double gx = 2.0 * kGuardBand / viewport.width, gy = 2.0 * kGuardBand / viewport.height;
  kx_lo = 1.0 + gx;
  kx_hi = gx - 1.0;
  ky_lo = 1.0 + gy;
  ky_hi = gy - 1.0;
}

double ClipVolume::distance(const glm::dvec4& v, int plane) const {
  switch (plane) {
    case 0: return v.z + v.w;
    case 1: return v.w - v.z;
    case 2: return v.w - kMinClipW;
    case 3: return v.x + kx_lo * v.w;
    case 4: return kx_hi * v.w - v.x;
    case 5: return ky_lo * v.w - v.y;
    default: return v.y + ky_hi * v.w;
  }
}

bool is_finite(const glm::dvec4& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

namespace {

// The point where edge (inside, outside) meets the plane, computed from the inside endpoint.
ClipVertex cut(const ClipVertex& inside, double d_in, const ClipVertex& outside, double d_out,
               int num_attributes) {
  const double t = d_in / (d_in - d_out);
  ClipVertex r;
  r.position = inside.position + t * (outside.position - inside.position);
  for (int i = 0; i < num_attributes; ++i)
    r.attribute[i] = inside.attribute[i] + t * (outside.attribute[i] - inside.attribute[i]);
  return r;
}

}  // namespace

int clip_triangle(const ClipVolume& volume, const ClipVertex in[3], int num_attributes,
                  unsigned planes, ClipVertex out[kMaxClipVertices]) {
  ClipVertex buffer[2][kMaxClipVertices];
  int count = 3;
  for (int i = 0; i < 3; ++i) buffer[0][i] = in[i];
  int src = 0;
  for (int p = 0; p < kNumClipPlanes && count > 0; ++p) {
    if (!(planes & (1u << p))) continue;
    const ClipVertex* poly = buffer[src];
    ClipVertex* next = buffer[src ^ 1];
    int n = 0;
    for (int i = 0; i < count; ++i) {
      const ClipVertex& a = poly[i];
      const ClipVertex& b = poly[(i + 1) % count];
      const double da = volume.distance(a.position, p), db = volume.distance(b.position, p);
      const bool a_in = da >= 0.0, b_in = db >= 0.0;
      if (a_in) next[n++] = a;
      if (a_in && !b_in) next[n++] = cut(a, da, b, db, num_attributes);
      if (!a_in && b_in) next[n++] = cut(b, db, a, da, num_attributes);
    }
    count = n < 3 ? 0 : n;
    src ^= 1;
  }
  for (int i = 0; i < count; ++i) out[i] = buffer[src][i];
  return count;
}

}  // namespace specula::raster

// Homogeneous Sutherland-Hodgman clipping (see clip.h for sources and rules).
#include "raster/clip.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "shading/lanes.h"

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

void classify_and_snap(std::span<const glm::vec4> positions, const ClipVolume& volume,
                       const Viewport& viewport, unsigned* outcode, SnappedVertex* snapped,
                       std::span<const float> companion) {
  const int n = static_cast<int>(positions.size());
  if (n == 0) return;
  const std::size_t companion_per_vertex = companion.size() / static_cast<std::size_t>(n);
  std::size_t fetched = 0;  // floats of companion prefetched (a cache line is 16)
  const float* p = &positions.data()->x;
  const D8 half_x(128.0 * viewport.width), half_y(128.0 * viewport.height);
  const D8 zero(0.0), magic(6755399441055744.0);  // snap_vertex's round-half-even constant
  auto bit = [](M8 inside, unsigned b) { return select(inside, I8(0), I8(static_cast<int32_t>(b))); };
  // For |x|, |y| <= 2w: x + kx_lo w >= 3w, kx_hi w - x >= w, and the same in y. True for every
  // grid of at most 16384 samples a side (the factors are 1 + 2G/size and 2G/size - 1, G = 32768).
  const bool guard_factors_ok = volume.kx_lo >= 5.0 && volume.ky_lo >= 5.0 && volume.kx_hi >= 3.0 &&
                                volume.ky_hi >= 3.0;
  for (int first = 0; first < n; first += 8) {
    const int count = std::min(8, n - first);
    for (const std::size_t end = companion_per_vertex * static_cast<std::size_t>(first + count);
         fetched < end; fetched += 16)
      __builtin_prefetch(companion.data() + fetched);
    // Lanes past the end repeat the last vertex; only `count` lanes are stored.
    F8 position[4];
    if (count == 8)
      load_records4(p + 4 * static_cast<std::ptrdiff_t>(first), position);
    else
      gather_records4(p, min(I8(first) + I8::step(), I8(n - 1)), position);
    const F8 fx = position[0], fy = position[1], fz = position[2], fw = position[3];
    const D8 vx(fx), vy(fy), vz(fz), vw(fw);
    // ClipVolume::outcode, plane by plane. Near, far and w test the sign of a double sum or
    // difference of two floats (z + w, w - z, w - 2^-20): correctly rounded, it has the exact
    // sign, so comparing the floats (z >= -w, w >= z, w >= 2^-20) is the same test.
    I8 code = bit(fz >= -fw, kClipNear) | bit(fw >= F8(static_cast<float>(kMinClipW)), kClipW);
    if (volume.far_plane) code = code | bit(fw >= fz, kClipFar);
    // The guard band in double, unless every lane has w > 0 and |x|, |y| <= 2w: then each guard
    // distance is at least w > 0 (factors >= 5 and >= 3, see guard_factors_ok), rounding included.
    const F8 w2 = fw + fw;
    if (!guard_factors_ok || !all((fw > F8::zero()) & (abs(fx) <= w2) & (abs(fy) <= w2))) {
      code = code | bit(vx + D8(volume.kx_lo) * vw >= zero, kClipLeft) |
             bit(D8(volume.kx_hi) * vw - vx >= zero, kClipRight) |
             bit(D8(volume.ky_lo) * vw - vy >= zero, kClipTop) |
             bit(vy + D8(volume.ky_hi) * vw >= zero, kClipBottom);
    }
    // Finite (is_finite() in double; a float is finite exactly when its double is).
    const M8 finite = is_finite(fx) & is_finite(fy) & is_finite(fz) & is_finite(fw);
    code = select(finite, code, I8(static_cast<int32_t>(kClipInvalid)));
    // snap_vertex.
    const D8 iw = D8(1.0) / vw;
    const I8 sx = to_int(((vx * iw * half_x + half_x) + magic) - magic);
    const I8 sy = to_int(((half_y - vy * iw * half_y) + magic) - magic);
    // inv_w -1 flags a vertex outside some plane (or invalid) in the record itself: setup's batches
    // read the records anyway, and gather the outcodes only when a flag is set.
    const F8 sd = to_float((vw - vz) * D8(0.5) * iw), sw = select(code == I8(0), to_float(iw), F8(-1.0f));
    const F8 record[4] = {as_float(sx), as_float(sy), sd, sw};  // SnappedVertex fields
    if (count == 8) {
      code.storeu(reinterpret_cast<int32_t*>(outcode + first));
      store_records4(reinterpret_cast<float*>(snapped + first), record);
      continue;
    }
    alignas(32) int32_t codes[8];
    SnappedVertex last[8];
    code.store(codes), store_records4(reinterpret_cast<float*>(last), record);
    for (int k = 0; k < count; ++k) outcode[first + k] = static_cast<unsigned>(codes[k]), snapped[first + k] = last[k];
  }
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
  // A cut between vertices of very different magnitude (|w| near 2^100 against the w plane's
  // 2^-20) can lose every bit of its position: a polygon left with a vertex of w <= 0, not
  // finite, or beyond twice the guard band (where the snap's int range ends) is dropped.
  for (int i = 0; i < count; ++i) {
    const glm::dvec4& v = buffer[src][i].position;
    if (!(v.w > 0.0) || !is_finite(v)) return 0;
    const double x = v.x / v.w, y = v.y / v.w;
    if (!(x >= -2.0 * volume.kx_lo && x <= 2.0 * volume.kx_hi && y <= 2.0 * volume.ky_lo &&
          y >= -2.0 * volume.ky_hi))
      return 0;
  }
  for (int i = 0; i < count; ++i) out[i] = buffer[src][i];
  return count;
}

}  // namespace specula::raster

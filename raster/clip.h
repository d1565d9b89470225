// Homogeneous clipping of triangles against the near plane, the far plane (optional), w > 0 and
// the guard band (x/y clipping only beyond +-kGuardBand samples, so it is rare).
// Source: I. E. Sutherland, G. W. Hodgman, "Reentrant polygon clipping", CACM 17(1), 1974;
// J. F. Blinn, M. E. Newell, "Clipping using homogeneous coordinates", SIGGRAPH 1978.
//
// All arithmetic is double. An edge is always cut from its inside endpoint towards its outside
// endpoint, so an edge shared by two triangles gets bit-identical new vertices in both (the
// watertightness of near-plane clipping depends on it). Vertices exactly on a plane are inside.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>

#include "raster/pixel_batch.h"
#include "raster/snap.h"

namespace specula::raster {

// Planes, each "inside" where its distance d(v) >= 0:
//   near  z + w             far   w - z          (OpenGL clip space: z/w in [-1, 1])
//   w     w - kMinClipW     (keeps 1/w finite for vertices on a degenerate near plane)
//   guard x + kx_lo w, kx_hi w - x, ky_lo w - y, y + ky_hi w   (screen x, y in [-G, G] samples)
enum ClipPlane : unsigned {
  kClipNear = 1u << 0,
  kClipFar = 1u << 1,
  kClipW = 1u << 2,
  kClipLeft = 1u << 3,
  kClipRight = 1u << 4,
  kClipTop = 1u << 5,
  kClipBottom = 1u << 6,
};
inline constexpr int kNumClipPlanes = 7;
inline constexpr double kMinClipW = 1.0 / (1 << 20);
// A triangle clipped by 7 planes has at most 3 + 7 vertices.
inline constexpr int kMaxClipVertices = 3 + kNumClipPlanes;
// Attributes carried through clipping: the varyings plus three barycentric weights (the oracle's).
inline constexpr int kMaxClipAttributes = kMaxVaryings + 3;

struct ClipVolume {
  bool far_plane = true;
  double kx_lo = 0, kx_hi = 0, ky_lo = 0, ky_hi = 0;  // guard-band plane factors (see above)
  explicit ClipVolume(const Viewport& viewport, bool far);
  double distance(const glm::dvec4& v, int plane) const;
  // Bit set per plane (ClipPlane) the vertex is outside of (distance not >= 0); 0: inside all.
  unsigned outcode(const glm::dvec4& v) const {
    auto out = [](double d, unsigned bit) { return d >= 0.0 ? 0u : bit; };
    return out(v.z + v.w, kClipNear) | (far_plane ? out(v.w - v.z, kClipFar) : 0u) |
           out(v.w - kMinClipW, kClipW) | out(v.x + kx_lo * v.w, kClipLeft) |
           out(kx_hi * v.w - v.x, kClipRight) | out(ky_lo * v.w - v.y, kClipTop) |
           out(v.y + ky_hi * v.w, kClipBottom);
  }
};

struct ClipVertex {
  glm::dvec4 position;                 // clip space
  double attribute[kMaxClipAttributes];  // linear in clip space
};

// Clips triangle `in` against the planes in `planes` (an outcode union), writes the polygon
// (convex, same winding as the input) to `out` and returns its vertex count: 0 when nothing is
// left (or when rounding left a vertex with w <= 0, not finite or beyond twice the guard band),
// else 3..kMaxClipVertices, every vertex with w > 0. Only the first num_attributes attributes are
// interpolated.
int clip_triangle(const ClipVolume& volume, const ClipVertex in[3], int num_attributes,
                  unsigned planes, ClipVertex out[kMaxClipVertices]);

// True when every component is finite.
bool is_finite(const glm::dvec4& v);

// Outcode bit of a vertex with a NaN or inf component (no other bit is set then).
inline constexpr unsigned kClipInvalid = 1u << 31;

// For each vertex: outcode[i] = volume.outcode(p) (kClipInvalid when !is_finite(p)) and, where
// that is 0, the snapped vertex snapped[i] = snap_vertex(p, viewport) (its inv_w > 0 or +0);
// elsewhere snapped[i].inv_w = -1 and its other fields are unspecified.
// Eight vertices at a time in double lanes with the scalar functions' operations in their order
// (-ffp-contract=off), so the results are bit-identical to them.
// Also prefetches `companion` (k floats per vertex: the draw's varyings) in step with the
// vertices: setup reads them next, by gathers that the hardware prefetcher does not follow, and
// finds them in the cache instead of memory. Reads nothing of it.
void classify_and_snap(std::span<const glm::vec4> positions, const ClipVolume& volume,
                       const Viewport& viewport, unsigned* outcode, SnappedVertex* snapped,
                       std::span<const float> companion = {});

}  // namespace specula::raster

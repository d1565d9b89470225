// classify_and_snap (eight vertices in double lanes) gives bit for bit the outcode and snapped
// vertex of the scalar ClipVolume::outcode / snap_vertex, which the oracle uses: random clip
// positions in and around the view volume, on its planes, at the guard band, and NaN/inf. A vertex
// outside a plane is flagged in its record too (inv_w = -1; inside ones have the sign bit clear).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "raster/clip.h"
#include "raster/snap.h"

namespace specula::test {
namespace {

using raster::ClipVolume;
using raster::Viewport;

std::vector<glm::vec4> hard_positions(int count, const Viewport& vp) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, inf, -inf, nan, 1e-40f, 1e30f, -1e30f};
  // x/w at the guard band: screen x = +-32768 samples.
  const float guard = 2.0f * raster::kGuardBand / static_cast<float>(vp.width);
  std::vector<glm::vec4> p;
  for (int i = 0; i < count; ++i) {
    const float w = i % 5 == 0 ? u(rng) * 4.0f - 1.0f : 0.25f + 3.0f * u(rng);
    glm::vec4 v(w * (4.0f * u(rng) - 2.0f), w * (4.0f * u(rng) - 2.0f), w * (3.0f * u(rng) - 1.5f), w);
    switch (i % 11) {
      case 0: v.z = -v.w; break;  // on the near plane
      case 1: v.z = v.w; break;   // on the far plane
      case 2: v.x = v.w * (guard - 1.0f) * (u(rng) < 0.5f ? 1.0f : -1.0f); break;
      case 3: v[static_cast<int>(u(rng) * 4) % 4] = special[i % 10]; break;
      case 4: v.x = v.w * std::round(u(rng) * 64.0f) / 32.0f - v.w; break;  // on sample corners
      default: break;
    }
    p.push_back(v);
  }
  return p;
}

// Runs classify_and_snap on p and checks every vertex against the scalar functions; returns the
// number of vertices inside every plane.
// With `companion` floats per vertex, classify_and_snap also prefetches an array of them.
int expect_lanes_match_scalar(const std::vector<glm::vec4>& p, const ClipVolume& volume, const Viewport& vp,
                              int companion = 0) {
  const int n = static_cast<int>(p.size());
  std::vector<unsigned> code(n);
  std::vector<raster::SnappedVertex> snapped(n);
  const std::vector<float> floats(static_cast<std::size_t>(companion) * p.size(), 1.0f);
  raster::classify_and_snap(p, volume, vp, code.data(), snapped.data(), floats);
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    const glm::dvec4 d(p[i]);
    const unsigned expected = raster::is_finite(d) ? volume.outcode(d) : raster::kClipInvalid;
    EXPECT_EQ(code[i], expected) << "vertex " << i << " of " << n;
    if (expected != 0) {
      EXPECT_EQ(snapped[i].inv_w, -1.0f) << "vertex " << i << " is flagged outside";
      continue;
    }
    ++inside;
    EXPECT_FALSE(std::signbit(snapped[i].inv_w)) << "vertex " << i;
    const raster::SnappedVertex s = raster::snap_vertex(d, vp);
    EXPECT_EQ(snapped[i].x, s.x) << "vertex " << i;
    EXPECT_EQ(snapped[i].y, s.y) << "vertex " << i;
    EXPECT_EQ(std::bit_cast<uint32_t>(snapped[i].depth), std::bit_cast<uint32_t>(s.depth)) << i;
    EXPECT_EQ(std::bit_cast<uint32_t>(snapped[i].inv_w), std::bit_cast<uint32_t>(s.inv_w)) << i;
  }
  return inside;
}

TEST(RasterSnap, LanesMatchScalarOutcodeAndSnapBitForBit) {
  for (const Viewport vp : {Viewport{1920, 1080}, Viewport{16384, 16384}, Viewport{250, 3}}) {
    for (const bool far : {true, false}) {
      const ClipVolume volume(vp, far);
      // Counts that are not multiples of 8 exercise the last, partial batch.
      for (const int n : {0, 1, 7, 8, 9, 1003}) {
        const int inside = expect_lanes_match_scalar(hard_positions(n, vp), volume, vp, n % 4);
        if (n == 1003) {
          EXPECT_GT(inside, 200);
        }
      }
    }
  }
}

// A batch whose eight vertices all have w > 0 and |x|, |y| <= 2w skips the double guard-band
// test (inside there, for grids up to 16384 samples a side): vertices up to that bound, on the
// near and far planes and beyond them, with w down to 2^-20, still match the scalar outcodes.
TEST(RasterSnap, BatchesWithinTwiceWMatchScalarOutcodeAndSnap) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<glm::vec4> p;
  for (int i = 0; i < 2000; ++i) {
    const float w = i % 13 == 0 ? static_cast<float>(raster::kMinClipW) * (i % 2 == 0 ? 1.0f : 0.5f)
                                : 0.25f + 3.0f * u(rng);
    const float ex = i % 4 == 0 ? 1.0f : u(rng), ey = i % 4 == 1 ? 1.0f : u(rng);  // |x| = 2w exactly
    glm::vec4 v((u(rng) < 0.5f ? -2.0f : 2.0f) * w * ex, (u(rng) < 0.5f ? -2.0f : 2.0f) * w * ey,
                w * (2.4f * u(rng) - 1.2f), w);
    if (i % 7 == 0) v.z = -v.w;
    if (i % 7 == 1) v.z = v.w;
    p.push_back(v);
  }
  for (const Viewport vp : {Viewport{1920, 1080}, Viewport{16384, 16384}, Viewport{250, 3}}) {
    for (const bool far : {true, false}) {
      const ClipVolume volume(vp, far);
      EXPECT_GT(expect_lanes_match_scalar(p, volume, vp), 500);
    }
  }
}

}  // namespace
}  // namespace specula::test

// The hierarchical depth of the rasterization pass (raster/depth_bound.h) skips 8x8 blocks that a
// triangle cannot pass in: it must never change which triangle a sample shows nor its depth.
// Oracle: each triangle drawn alone (nothing to skip there) gives its covered samples and the
// exact float depth the rasterizer computes for them; a sample of the whole scene must then show
// the greatest of those depths and, of the triangles at that depth, the last drawn (the test is
// z >= stored). Depths are chosen a few ulps apart, so a bound one ulp off is caught.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "raster/frame.h"

namespace specula::test {
namespace {

using raster::DrawInput;
using raster::FrameDesc;

// Colour = (draw id, depth, 1): a RGBA32F target at ssaa 1 holds both exactly.
struct DepthShader {
  void shade(const raster::PixelBatch& b, F8 rgb[3]) const {
    rgb[0] = to_float(I8(static_cast<int32_t>(b.draw)));
    rgb[1] = b.depth;
    rgb[2] = F8(1.0f);
  }
};
// The same, discarding a fixed pattern of samples of odd draws (the discard path draws too).
struct DiscardingDepthShader : DepthShader {
  M8 discard(const raster::PixelBatch& b) const {
    if (b.draw % 2 == 0) return M8(false);
    return ((b.x + b.y * I8(3)) & I8(7)) == I8(0);
  }
};

// One triangle: screen positions in samples (y down) and reversed-Z depth per vertex.
struct Triangle {
  float x[3], y[3];
  float depth[3];
};

struct Scene {
  int width = 0, height = 0;
  std::vector<Triangle> triangles;
  bool discard = false;
};

// Clip positions with w = 1: depth = (1 - z) / 2 exactly for depths in [1/4, 1/2] (z = 1 - 2d is
// exact in float there, and snap_vertex halves it in double).
std::vector<glm::vec4> clip_positions(const Scene& s, const Triangle& t) {
  std::vector<glm::vec4> p;
  for (int k = 0; k < 3; ++k)
    p.emplace_back(2.0f * t.x[k] / s.width - 1.0f, 1.0f - 2.0f * t.y[k] / s.height,
                   1.0f - 2.0f * t.depth[k], 1.0f);
  return p;
}

// Renders triangles [first, last) of the scene, triangle i as draw i + 1; RGBA32F.
std::vector<float> render(const Scene& s, std::size_t first, std::size_t last) {
  FrameDesc desc;
  desc.width = s.width, desc.height = s.height;
  raster::Frame frame(desc);
  std::vector<std::vector<glm::vec4>> positions;
  positions.reserve(last - first);
  static const uint32_t kIndices[3] = {0, 1, 2};
  for (std::size_t i = first; i < last; ++i) {
    positions.push_back(clip_positions(s, s.triangles[i]));
    DrawInput d;
    d.positions = positions.back();
    d.indices = kIndices;
    d.cull = raster::CullMode::none;
    d.draw_id = static_cast<uint32_t>(i + 1);
    d.needs_discard = s.discard;
    frame.add_draw(d);
  }
  frame.prepare();
  std::vector<float> image(static_cast<std::size_t>(s.width) * s.height * 4, 0.0f);
  const raster::Target target{raster::Target::Format::rgba32f_linear, image.data(),
                              static_cast<std::size_t>(s.width) * 16};
  if (s.discard)
    frame.render(DiscardingDepthShader{}, target);
  else
    frame.render(DepthShader{}, target);
  return image;
}

// Expects the whole scene to match the composite of its triangles drawn alone; returns the number
// of samples where a triangle drawn later failed the depth test (skipped blocks come from those).
int expect_matches_composite(const Scene& s) {
  const std::size_t n = s.width * static_cast<std::size_t>(s.height);
  std::vector<float> best_depth(n, -INFINITY);
  std::vector<uint32_t> best_draw(n, 0);
  int hidden = 0;
  for (std::size_t i = 0; i < s.triangles.size(); ++i) {
    const std::vector<float> alone = render(s, i, i + 1);
    for (std::size_t p = 0; p < n; ++p) {
      if (alone[4 * p + 3] == 0.0f) continue;
      const float z = alone[4 * p + 1];
      if (z >= best_depth[p]) {
        best_depth[p] = z, best_draw[p] = static_cast<uint32_t>(i + 1);
      } else {
        ++hidden;
      }
    }
  }
  const std::vector<float> all = render(s, 0, s.triangles.size());
  for (std::size_t p = 0; p < n; ++p) {
    const int x = static_cast<int>(p % s.width), y = static_cast<int>(p / s.width);
    if (best_draw[p] == 0) {
      EXPECT_EQ(all[4 * p + 3], 0.0f) << x << "," << y;
      continue;
    }
    EXPECT_EQ(all[4 * p], static_cast<float>(best_draw[p])) << x << "," << y;
    EXPECT_EQ(all[4 * p + 1], best_depth[p]) << x << "," << y;
    if (::testing::Test::HasFailure()) return hidden;
  }
  return hidden;
}

constexpr float kDepth = 0.375f;
float ulps(float d, int k) {  // d moved by k ulps
  for (; k > 0; --k) d = std::nextafter(d, 1.0f);
  for (; k < 0; ++k) d = std::nextafter(d, 0.0f);
  return d;
}

// A triangle covering the whole viewport at constant depth d.
Triangle screen_cover(const Scene& s, float d) {
  const float w = static_cast<float>(s.width), h = static_cast<float>(s.height);
  return {{-1.0f, 2 * w + 2, -1.0f}, {-1.0f, -1.0f, 2 * h + 2}, {d, d, d}};
}
Triangle right_triangle(float x, float y, float legs, float d) {
  return {{x, x, x + legs}, {y, y + legs, y}, {d, d, d}};
}

// Behind a raised bound (a screen-covering triangle at depth D): triangles of every path at D
// (equal: the test is >=, they must win), one ulp above (win) and one ulp below (hidden).
TEST(RasterDepthBound, EqualOrOneUlpNearerThanTheBoundStillWrites) {
  for (const float legs : {40.0f, 100.0f, 120.0f, 300.0f}) {
    for (const int offset : {-1, 0, 1}) {
      SCOPED_TRACE(::testing::Message() << "legs " << legs << " offset " << offset << " ulp");
      Scene s;
      s.width = 300, s.height = 200;
      s.triangles.push_back(screen_cover(s, kDepth));
      // At the origin, across a tile border, unaligned; then aligned to 8 samples.
      for (const float x : {0.0f, 40.0f, 61.3f})
        s.triangles.push_back(right_triangle(x, x * 0.5f, legs, ulps(kDepth, offset)));
      s.triangles.push_back(right_triangle(64.0f, 8.0f, legs, ulps(kDepth, offset)));
      expect_matches_composite(s);
      // The oracle itself: sample (70, 20), inside the last triangle, shows it unless it is behind.
      const std::vector<float> all = render(s, 0, s.triangles.size());
      EXPECT_EQ(all[4 * (20 * s.width + 70)], offset < 0 ? 1.0f : 5.0f);
    }
  }
}

// Random scenes: triangles of the small, 8x8-block and span paths, depths a few ulps apart
// (constant or sloped planes), drawn front to back, back to front and in random order, over a
// viewport whose last tiles are cut, with and without a discarding shader.
TEST(RasterDepthBound, RandomScenesMatchTheCompositeOfTheirTriangles) {
  std::mt19937 rng(7);
  int hidden = 0;
  for (int scene = 0; scene < 12; ++scene) {
    Scene s;
    s.width = 300, s.height = 200;
    s.discard = scene % 4 == 3;
    std::uniform_real_distribution<float> ux(-20.0f, 320.0f), uy(-20.0f, 220.0f), unit(0.0f, 1.0f);
    std::uniform_int_distribution<int> size_class(0, 3), ulp(-3, 3);
    const bool sloped = scene % 2 == 1;
    for (int i = 0; i < 40; ++i) {
      Triangle t;
      const float extent[4] = {30.0f, 110.0f, 250.0f, 500.0f};
      const float e = extent[size_class(rng)];
      const float cx = ux(rng), cy = uy(rng);
      const bool aligned = i % 3 == 0;  // vertices on multiples of 8 samples: whole blocks
      for (int k = 0; k < 3; ++k) {
        float x = cx + (unit(rng) - 0.5f) * e, y = cy + (unit(rng) - 0.5f) * e;
        if (aligned) x = 8.0f * std::round(x / 8.0f), y = 8.0f * std::round(y / 8.0f);
        t.x[k] = x, t.y[k] = y;
        // Sloped: up to 2^-10 across the triangle, or a few ulps; constant: a few ulps apart.
        t.depth[k] = sloped ? (i % 2 ? kDepth + (unit(rng) - 0.5f) * 0x1p-10f : ulps(kDepth, ulp(rng)))
                            : kDepth;
      }
      if (!sloped) t.depth[1] = t.depth[2] = t.depth[0] = ulps(kDepth, ulp(rng));
      s.triangles.push_back(t);
    }
    auto mean_depth = [](const Triangle& t) { return t.depth[0] + t.depth[1] + t.depth[2]; };
    if (scene % 3 == 0)  // front to back: the most blocks to skip
      std::stable_sort(s.triangles.begin(), s.triangles.end(),
                       [&](const Triangle& a, const Triangle& b) { return mean_depth(a) > mean_depth(b); });
    if (scene % 3 == 1)  // back to front: nothing to skip
      std::stable_sort(s.triangles.begin(), s.triangles.end(),
                       [&](const Triangle& a, const Triangle& b) { return mean_depth(a) < mean_depth(b); });
    SCOPED_TRACE(::testing::Message() << "scene " << scene);
    hidden += expect_matches_composite(s);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(hidden, 100000);  // the scenes do hide samples
}

}  // namespace
}  // namespace specula::test

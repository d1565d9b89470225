// Watertightness: meshes that tile a region, counted per sample (every lane the rasterizer
// produces is recorded through discard(), so double coverage cannot hide behind the depth test).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "raster/frame.h"
#include "tests/raster_test_helpers.h"
#include "tests/support/oracle_rasterizer.h"

namespace specula::test {
namespace {

using raster::CullMode;
using raster::DrawInput;
using raster::FrameDesc;

constexpr int kW = 200, kH = 150;
constexpr float kFovY = 1.0f;

struct Mesh {
  std::vector<glm::vec4> clip;
  std::vector<uint32_t> indices;
  DrawInput draw(CullMode cull = CullMode::none) const {
    DrawInput d;
    d.positions = clip;
    d.indices = indices;
    d.cull = cull;
    return d;
  }
};

glm::mat4 projection(bool infinite = false) {
  const float aspect = static_cast<float>(kW) / kH;
  return infinite ? glm::infinitePerspective(kFovY, aspect, 0.1f)
                  : glm::perspective(kFovY, aspect, 0.1f, 500.0f);
}

// Per-sample counts of how many triangles cover each sample, and the same from the oracle.
std::vector<int> counts(const Mesh& m, CullMode cull, int ssaa = 1) {
  FrameDesc desc;
  desc.width = kW, desc.height = kH, desc.ssaa = ssaa;
  const auto hits = record_coverage(desc, {m.draw(cull)});
  return hit_counts(hits, static_cast<std::size_t>(kW) * kH * ssaa * ssaa);
}
std::vector<int> oracle_counts(const Mesh& m, CullMode cull, int ssaa = 1) {
  return oracle_coverage_count(m.draw(cull), {kW * ssaa, kH * ssaa, true});
}

// Eye-space grid of (nx+1) x (ny+1) vertices through `point(i, j)`, two triangles per cell with
// the diagonal chosen by `flip(i, j)`.
template <class Point, class Flip>
Mesh grid(int nx, int ny, Point point, Flip flip) {
  Mesh m;
  const glm::mat4 p = projection();
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.clip.push_back(p * glm::vec4(point(i, j), 1.0f));
  auto at = [&](int i, int j) { return static_cast<uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (flip(i, j))
        m.indices.insert(m.indices.end(), {a, b, d, b, c, d});
      else
        m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  return m;
}

void expect_all_exactly_once(const std::vector<int>& c) {
  for (std::size_t i = 0; i < c.size(); ++i)
    ASSERT_EQ(c[i], 1) << "sample " << i % kW << "," << i / kW;
}

TEST(RasterWatertight, FanAroundInteriorPointCoversEverySampleOnce) {
  Mesh m;
  const glm::mat4 p = projection();
  m.clip.push_back(p * glm::vec4(0.13f, -0.07f, -5.0f, 1.0f));
  constexpr int kSpokes = 61;
  for (int k = 0; k < kSpokes; ++k) {
    const float a = 6.2831853f * (k + 0.37f * (k % 3)) / kSpokes, r = 12.0f + 5.0f * (k % 4);
    m.clip.push_back(p * glm::vec4(r * std::cos(a), r * std::sin(a), -5.0f - 0.2f * std::cos(a), 1.0f));
  }
  for (uint32_t k = 0; k < kSpokes; ++k) m.indices.insert(m.indices.end(), {0, 1 + k, 1 + (k + 1) % kSpokes});
  expect_all_exactly_once(counts(m, CullMode::none));
  expect_all_exactly_once(counts(m, CullMode::back));  // the fan faces the camera
}

TEST(RasterWatertight, RegularGridCoversEverySampleOnce) {
  const Mesh m = grid(
      37, 29, [](int i, int j) { return glm::vec3(-4.0f + 0.23f * i, -4.0f + 0.29f * j, -4.0f - 0.05f * i); },
      [](int i, int j) { return (i + j) % 2 == 0; });
  expect_all_exactly_once(counts(m, CullMode::none));
  expect_all_exactly_once(counts(m, CullMode::none, 4));
}

TEST(RasterWatertight, RandomPlanarTriangulationCoversEverySampleOnce) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> jitter(-0.2f, 0.2f);
  constexpr int kN = 45;
  std::vector<glm::vec2> offset((kN + 1) * (kN + 1));
  for (auto& o : offset) o = {jitter(rng), jitter(rng)};
  std::vector<int> flips(kN * kN);
  for (int& f : flips) f = static_cast<int>(rng() & 1u);
  const float s = 9.0f / kN;
  const Mesh m = grid(
      kN, kN,
      [&](int i, int j) {
        const bool border = i == 0 || j == 0 || i == kN || j == kN;
        const glm::vec2 o = border ? glm::vec2(0.0f) : offset[j * (kN + 1) + i];
        return glm::vec3(-4.5f + s * (i + o.x), -4.5f + s * (j + o.y), -3.5f);
      },
      [&](int i, int j) { return flips[j * kN + i] != 0; });
  expect_all_exactly_once(counts(m, CullMode::none));
}

Mesh sphere(int slices, int stacks, glm::vec3 centre, float radius) {
  Mesh m;
  const glm::mat4 p = projection();
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const float th = 3.14159265f * j / stacks, ph = 6.2831853f * (i % slices) / slices;
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      m.clip.push_back(p * glm::vec4(centre + radius * n, 1.0f));
    }
  auto at = [&](int i, int j) { return static_cast<uint32_t>(j * (slices + 1) + (i % slices)); };
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      // Counter-clockwise seen from outside.
      const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (j != 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (j != stacks - 1) m.indices.insert(m.indices.end(), {b, c, d});
    }
  return m;
}

TEST(RasterWatertight, ClosedSphereCoversItsSilhouetteOncePerSide) {
  const glm::vec3 centre(0.2f, -0.1f, -3.0f);
  const float radius = 1.0f;
  const Mesh m = sphere(48, 31, centre, radius);
  const std::vector<int> front = counts(m, CullMode::back), both = counts(m, CullMode::none);
  EXPECT_EQ(front, oracle_counts(m, CullMode::back));
  EXPECT_EQ(both, oracle_counts(m, CullMode::none));
  // Samples whose view ray passes well inside the sphere (the mesh is inscribed: 0.97 r margin).
  const float t = std::tan(kFovY / 2), aspect = static_cast<float>(kW) / kH;
  int inside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::vec3 d = glm::normalize(glm::vec3((2.0f * (x + 0.5f) / kW - 1.0f) * t * aspect,
                                                   (1.0f - 2.0f * (y + 0.5f) / kH) * t, -1.0f));
      const float miss = glm::length(centre - glm::dot(centre, d) * d);
      const int i = y * kW + x;
      ASSERT_LE(front[i], 1) << x << "," << y;
      ASSERT_EQ(both[i], 2 * front[i]) << x << "," << y;
      if (miss < 0.97f * radius) {
        ASSERT_EQ(front[i], 1) << x << "," << y;
        ++inside;
      }
    }
  EXPECT_GT(inside, 1000);
}

// A ground plane from behind the camera to far ahead: many triangles cross the near plane (and
// w = 0); after clipping the pieces must still tile the plane's image.
TEST(RasterWatertight, GroundPlaneCrossingNearPlaneCoversOnce) {
  constexpr float kHalf = 30.0f, kBehind = 20.0f, kAhead = 150.0f;
  std::mt19937 rng(5);
  std::vector<int> flips(64 * 64);
  for (int& f : flips) f = static_cast<int>(rng() & 1u);
  const Mesh m = grid(
      47, 53,
      [&](int i, int j) {
        return glm::vec3(-kHalf + 2 * kHalf * i / 47.0f, -1.0f, kBehind - (kBehind + kAhead) * j / 53.0f);
      },
      [&](int i, int j) { return flips[j * 64 + i] != 0; });
  const std::vector<int> c = counts(m, CullMode::none);
  EXPECT_EQ(c, oracle_counts(m, CullMode::none));
  const float t = std::tan(kFovY / 2), aspect = static_cast<float>(kW) / kH;
  int inside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int i = y * kW + x;
      ASSERT_LE(c[i], 1) << x << "," << y;
      const glm::vec3 d((2.0f * (x + 0.5f) / kW - 1.0f) * t * aspect, (1.0f - 2.0f * (y + 0.5f) / kH) * t, -1.0f);
      if (d.y >= 0) continue;
      const float s = -1.0f / d.y;  // ray parameter of the hit with y = -1
      if (std::abs(s * d.x) < kHalf - 1.0f && s < kAhead - 1.0f) {
        ASSERT_EQ(c[i], 1) << x << "," << y;
        ++inside;
      }
    }
  EXPECT_GT(inside, kW * kH / 4);
}

// Planes through the eye's neighbourhood at random heights, yaws and tilts, cut by the near
// plane into fans of pieces whose vertices are snapped one by one: a piece whose winding flipped
// after snapping would double-cover with cull none. (5000 trials with ssaa 1, 2 and 4 found no
// sample covered twice; this keeps 300 of them.)
TEST(RasterWatertight, RandomNearPlaneCrossingPlanesNeverCoverASampleTwice) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int seen = 0;  // trials whose plane covers at least 1 % of the samples
  for (int trial = 0; trial < 300; ++trial) {
    const float height = -0.02f - 2.0f * u(rng), behind = 0.05f + 5.0f * u(rng), yaw = 6.28f * u(rng);
    const float tilt = -0.5f + u(rng);
    const int nx = 5 + static_cast<int>(30 * u(rng)), ny = 5 + static_cast<int>(30 * u(rng));
    std::vector<int> flips(64 * 64);
    for (int& f : flips) f = static_cast<int>(rng() & 1u);
    const float half = 1.0f + 20.0f * u(rng), ahead = 1.0f + 50.0f * u(rng);
    const float cy = std::cos(yaw), sy = std::sin(yaw), ct = std::cos(tilt), st = std::sin(tilt);
    const Mesh m = grid(
        nx, ny,
        [&](int i, int j) {
          const glm::vec3 p(-half + 2 * half * i / nx, height, behind - (behind + ahead) * j / ny);
          const glm::vec3 q(cy * p.x - sy * p.z, p.y, sy * p.x + cy * p.z);
          return glm::vec3(q.x, ct * q.y - st * q.z, st * q.y + ct * q.z);
        },
        [&](int i, int j) { return flips[j * 64 + i] != 0; });
    const int ssaa = 1 + trial % 2;
    const std::vector<int> c = counts(m, CullMode::none, ssaa);
    for (std::size_t i = 0; i < c.size(); ++i)
      ASSERT_LE(c[i], 1) << "trial " << trial << " ssaa " << ssaa << " sample " << i % (kW * ssaa)
                         << "," << i / (kW * ssaa);
    seen += std::count(c.begin(), c.end(), 1) * 100 > static_cast<long>(c.size());
  }
  EXPECT_GT(seen, 150);
}

}  // namespace
}  // namespace specula::test

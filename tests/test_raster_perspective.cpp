// Perspective-correct interpolation and derivatives against the analytic ray-plane solution, and
// depth ordering of intersecting triangles.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

#include "raster/frame.h"
#include "tests/raster_test_helpers.h"
#include "tests/support/oracle_rasterizer.h"

namespace specula::test {
namespace {

using raster::DrawInput;
using raster::FrameDesc;
using raster::PixelBatch;

constexpr int kW = 160, kH = 120;
constexpr float kFovY = 1.1f;

glm::mat4 projection() { return glm::perspective(kFovY, static_cast<float>(kW) / kH, 0.1f, 100.0f); }

// Eye-space ray through the centre of sample (x, y) (+ offsets in samples), not normalised.
glm::dvec3 ray(double x, double y) {
  const double t = std::tan(kFovY / 2.0), aspect = static_cast<double>(kW) / kH;
  return {(2.0 * x / kW - 1.0) * t * aspect, (1.0 - 2.0 * y / kH) * t, -1.0};
}

// (u, v) where the ray through screen point (x, y) meets the plane O + u E1 + v E2 (Cramer).
glm::dvec2 analytic_uv(glm::dvec3 o, glm::dvec3 e1, glm::dvec3 e2, double x, double y) {
  const glm::dvec3 d = ray(x, y);
  // u e1 + v e2 - t d = -o
  const glm::dmat3 m(e1, e2, -d);
  const glm::dvec3 s = glm::inverse(m) * (-o);
  return {s.x, s.y};
}

// Writes u, du/dx, du/dy (or v's) as colour.
struct DerivativeShader {
  int which = 0;
  void shade(const PixelBatch& b, F8 rgb[3]) const {
    rgb[0] = b.varying[which];
    rgb[1] = b.ddx[which];
    rgb[2] = b.ddy[which];
  }
};

TEST(RasterPerspective, ObliquePlaneMatchesAnalyticUvAndDerivatives) {
  const glm::dvec3 o(-2.5, -1.2, -2.0), e1(5.0, 0.3, -9.0), e2(0.4, 3.0, -2.0);
  const glm::mat4 p = projection();
  std::vector<glm::vec4> clip;
  std::vector<float> uv;
  for (const glm::dvec2 c : {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1), glm::dvec2(0, 1)}) {
    clip.push_back(p * glm::vec4(glm::vec3(o + c.x * e1 + c.y * e2), 1.0f));
    uv.push_back(static_cast<float>(c.x));
    uv.push_back(static_cast<float>(c.y));
  }
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
  DrawInput d;
  d.positions = clip, d.varyings = uv, d.indices = indices, d.cull = raster::CullMode::none;
  // Tolerances: vertices are snapped to 1/256 sample, which moves the planes by up to about
  // 1/256 sample times the gradient (|grad u| < 0.03 per sample here) ~ 1.2e-4; float planes add
  // ~1e-6. Derivatives are exact for the snapped planes: 2% of their size covers the snap shift.
  constexpr double kUvTolerance = 2e-4, kDerivativeRelTolerance = 0.02;
  for (int which = 0; which < 2; ++which) {
    FrameDesc desc;
    desc.width = kW, desc.height = kH, desc.num_varyings = 2, desc.needs_derivatives = true;
    raster::Frame frame(desc);
    frame.add_draw(d);
    frame.prepare();
    std::vector<float> image(kW * kH * 4, 0.0f);
    frame.render(DerivativeShader{which}, {raster::Target::Format::rgba32f_linear, image.data(), kW * 16});
    int checked = 0;
    double worst = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const float* px = &image[4 * (y * kW + x)];
        if (px[3] != 1.0f) continue;
        const double cx = x + 0.5, cy = y + 0.5, h = 1e-3;
        const double a = analytic_uv(o, e1, e2, cx, cy)[which];
        if (a < 0.01 || a > 0.99) continue;  // away from the borders (snapping moves them)
        const double ddx = (analytic_uv(o, e1, e2, cx + h, cy)[which] - analytic_uv(o, e1, e2, cx - h, cy)[which]) / (2 * h);
        const double ddy = (analytic_uv(o, e1, e2, cx, cy + h)[which] - analytic_uv(o, e1, e2, cx, cy - h)[which]) / (2 * h);
        worst = std::max(worst, std::abs(px[0] - a));
        ASSERT_NEAR(px[0], a, kUvTolerance) << "pixel " << x << "," << y << " varying " << which;
        const double scale = std::max(std::abs(ddx), std::abs(ddy));
        ASSERT_NEAR(px[1], ddx, kDerivativeRelTolerance * scale) << x << "," << y;
        ASSERT_NEAR(px[2], ddy, kDerivativeRelTolerance * scale) << x << "," << y;
        ++checked;
      }
    EXPECT_GT(checked, kW * kH / 4);
    EXPECT_LT(worst, kUvTolerance);
  }
}

// Two triangles crossing each other: at every sample both cover, the nearer (analytic) wins.
TEST(RasterPerspective, IntersectingTrianglesAreDepthOrdered) {
  const glm::mat4 p = projection();
  const glm::vec3 a[3] = {{-3, -2, -2.0f}, {3, -2, -6.0f}, {0, 3, -4.0f}};
  const glm::vec3 b[3] = {{-3, -2, -6.0f}, {3, -2, -2.0f}, {0, 3, -3.0f}};
  std::vector<glm::vec4> clip;
  for (const auto& v : a) clip.push_back(p * glm::vec4(v, 1));
  for (const auto& v : b) clip.push_back(p * glm::vec4(v, 1));
  const std::vector<uint32_t> ia = {0, 1, 2}, ib = {3, 4, 5};
  DrawInput da, db;
  da.positions = db.positions = clip;
  da.indices = ia, db.indices = ib;
  da.cull = db.cull = raster::CullMode::none;
  da.draw_id = 1, db.draw_id = 2;
  FrameDesc desc;
  desc.width = kW, desc.height = kH;
  for (const bool b_first : {false, true}) {
    raster::Frame frame(desc);
    frame.add_draw(b_first ? db : da);
    frame.add_draw(b_first ? da : db);
    frame.prepare();
    std::vector<float> image(kW * kH * 4, 0.0f);
    frame.render(VaryingShader{}, {raster::Target::Format::rgba32f_linear, image.data(), kW * 16});
    const std::vector<int> ca = oracle_coverage_count(da, {kW, kH, true});
    const std::vector<int> cb = oracle_coverage_count(db, {kW, kH, true});
    // Depth of each triangle's plane along the ray (distance parameter t of the eye-space hit).
    auto hit = [](const glm::vec3 v[3], glm::dvec3 d) {
      const glm::dvec3 v0(v[0]), n = glm::cross(glm::dvec3(v[1]) - v0, glm::dvec3(v[2]) - v0);
      return glm::dot(n, v0) / glm::dot(n, d);
    };
    int both = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const int i = y * kW + x;
        const float drawn = image[4 * i];
        if (!ca[i] && !cb[i]) {
          ASSERT_EQ(image[4 * i + 3], 0.0f);
          continue;
        }
        if (ca[i] != cb[i]) {
          ASSERT_EQ(drawn, ca[i] ? 1.0f : 2.0f) << x << "," << y;
          continue;
        }
        const glm::dvec3 d = ray(x + 0.5, y + 0.5);
        const double ta = hit(a, d), tb = hit(b, d);
        if (std::abs(ta - tb) < 1e-3 * ta) continue;  // on the intersection line
        ASSERT_EQ(drawn, ta < tb ? 1.0f : 2.0f) << x << "," << y;
        ++both;
      }
    EXPECT_GT(both, 500);
  }
}

}  // namespace
}  // namespace specula::test

// The guards of shading/phong_blinn.h: degenerate geometry gives the documented colour, and no
// input at all can put NaN or inf into a pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "shading/phong_blinn.h"

namespace specula {
namespace {

struct LitPoint {
  ShadingMaterial material;
  std::vector<ShadingLight> lights;
  Viewer viewer;
};

LitPoint make_setup(ShadingModel model, std::vector<Light> lights) {
  Material m;
  m.ka = {0.2f, 0.3f, 0.4f};
  m.kd = {0.5f, 0.6f, 0.7f};
  m.ks = {0.5f, 0.5f, 0.5f};
  MaterialOverrides o;
  o.has_model = true;
  o.model = model;
  LitPoint s;
  s.material = prepare_material(m, glm::vec3(0.1f), o, *cosn::find_method("exact"));
  for (const Light& l : lights) s.lights.push_back(prepare_light(l, 1.0f));
  s.viewer.position = {0.0f, 0.0f, 4.0f};
  return s;
}

glm::vec3 shade_at(const LitPoint& s, glm::vec3 p, glm::vec3 n) {
  SurfaceLanes lanes;
  for (int k = 0; k < 3; ++k) {
    lanes.position[k] = F8(p[k]);
    lanes.normal[k] = F8(n[k]);
  }
  F8 rgb[3];
  shade_phong_blinn(s.material, s.lights, s.viewer, lanes, rgb);
  return {rgb[0][0], rgb[1][0], rgb[2][0]};
}

Light point_at(glm::vec3 p) {
  Light l;
  l.position = p;
  l.intensity = 3.0f;
  return l;
}

TEST(ShadingGuards, ZeroNormalShadesAsIfFacingTheViewer) {
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    const LitPoint s = make_setup(model, {point_at({1.0f, 2.0f, 3.0f})});
    const glm::vec3 p(0.3f, -0.2f, 0.0f);
    const glm::vec3 to_eye = glm::normalize(s.viewer.position - p);
    const glm::vec3 zero = shade_at(s, p, glm::vec3(0.0f));
    const glm::vec3 facing = shade_at(s, p, to_eye);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(zero[k], facing[k], 1e-6f);
    EXPECT_GT(zero.x, 0.1f * 0.2f);  // lit, not just ambient
  }
}

TEST(ShadingGuards, LightAtTheShadedPointAddsNothing) {
  const glm::vec3 p(0.5f, 0.5f, 0.0f), n(0.0f, 0.0f, 1.0f);
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    const LitPoint with = make_setup(model, {point_at(p), point_at({2.0f, 0.0f, 3.0f})});
    const LitPoint without = make_setup(model, {point_at({2.0f, 0.0f, 3.0f})});
    const glm::vec3 a = shade_at(with, p, n), b = shade_at(without, p, n);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k], b[k]);
  }
}

TEST(ShadingGuards, LightOppositeTheViewerGivesNoBlinnHighlight) {
  // L = -V exactly: H = 0. The normal is tilted so that N·L > 0 (diffuse) while H is zero.
  Light l;
  l.type = LightType::directional;
  l.direction = {0.0f, 0.0f, 1.0f};  // travels towards the viewer's side: L = (0, 0, -1) = -V
  LitPoint s = make_setup(ShadingModel::blinn, {l});
  s.viewer.orthographic = true;
  s.viewer.to_viewer = {0.0f, 0.0f, 1.0f};
  const glm::vec3 n = glm::normalize(glm::vec3(1.0f, 0.0f, -0.2f));
  const glm::vec3 c = shade_at(s, glm::vec3(0.0f), n);
  const float ndl = 0.2f / std::sqrt(1.04f);
  // ambient 0.1·ka + kd·N·L, nothing specular.
  EXPECT_NEAR(c.x, 0.1f * 0.2f + 0.5f * ndl, 1e-6f);
  EXPECT_NEAR(c.z, 0.1f * 0.4f + 0.7f * ndl, 1e-6f);
}

TEST(ShadingGuards, SpecularIsGatedByNdotL) {
  // A light behind the surface: Phong's R·V is positive there, but N·L <= 0 gates it off.
  Light l;
  l.type = LightType::directional;
  l.direction = glm::normalize(glm::vec3(1.0f, 0.0f, 0.2f));  // L = (-1, 0, -0.2)/|.|
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    LitPoint s = make_setup(model, {l});
    s.viewer.orthographic = true;
    s.viewer.to_viewer = glm::normalize(glm::vec3(1.0f, 0.0f, 0.2f));
    const glm::vec3 c = shade_at(s, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_NEAR(c.x, 0.1f * 0.2f, 1e-7f);
  }
}

TEST(ShadingGuards, AbsurdInputsNeverReachAPixelAsNanOrInf) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  const std::vector<float> values = {0.0f, -0.0f, 1e-30f, 1e-45f, 1e30f, -1e30f, inf, -inf, nan, 1.0f};
  Light huge = point_at({0.0f, 0.0f, 1e-3f});
  huge.intensity = 3e38f;
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    const LitPoint s = make_setup(model, {huge, point_at({0.0f, 0.0f, 0.0f})});
    for (float a : values)
      for (float b : values) {
        const glm::vec3 c1 = shade_at(s, glm::vec3(a, b, 0.0f), glm::vec3(b, a, 1.0f));
        const glm::vec3 c2 = shade_at(s, glm::vec3(0.0f), glm::vec3(a, b, a));
        for (int k = 0; k < 3; ++k) {
          ASSERT_TRUE(std::isfinite(c1[k])) << a << " " << b;
          ASSERT_TRUE(std::isfinite(c2[k])) << a << " " << b;
          ASSERT_GE(c1[k], 0.0f);
          ASSERT_GE(c2[k], 0.0f);
        }
      }
  }
}

}  // namespace
}  // namespace specula

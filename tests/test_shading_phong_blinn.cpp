// shade_phong_blinn (eight float lanes) against the double-precision reference_shade, and the
// geometry of the two models at single points.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "shading/phong_blinn.h"
#include "tests/support/reference_shading.h"

namespace specula {
namespace {

const cosn::Method& exact_method() {
  const cosn::Method* m = cosn::find_method("exact");
  if (!m) throw std::runtime_error("cos^n method 'exact' missing");
  return *m;
}

std::vector<Light> random_lights(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(0.2f, 1.0f);
  std::vector<Light> lights;
  for (LightType type : {LightType::point, LightType::directional, LightType::spot}) {
    Light l;
    l.type = type;
    l.color = {pos(rng), pos(rng), pos(rng)};
    l.intensity = type == LightType::directional ? 0.8f : 6.0f;
    l.position = {3.0f * u(rng), 3.0f * u(rng), 2.0f + 2.0f * pos(rng)};
    l.direction = glm::normalize(glm::vec3(0.3f * u(rng), 0.3f * u(rng), -1.0f));
    if (type == LightType::spot) {
      l.range = 8.0f;
      l.inner_cone = 0.2f;
      l.outer_cone = 0.9f;
    }
    lights.push_back(l);
  }
  return lights;
}

struct Case {
  std::vector<glm::vec3> position, normal;
};

// Points near the origin with normals in the hemisphere facing +z, viewed from (0, 0, 5).
Case random_points(std::mt19937& rng, int count) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Case c;
  for (int i = 0; i < count; ++i) {
    c.position.push_back({u(rng), u(rng), 0.3f * u(rng)});
    glm::vec3 n(u(rng), u(rng), std::abs(u(rng)) + 0.05f);
    c.normal.push_back(n * (0.5f + std::abs(u(rng))));  // not unit: the shader renormalises
  }
  return c;
}

// Every channel of every lane of `c` shaded by `sm` (c.position.size() a multiple of 8).
std::vector<float> shade_points(const ShadingMaterial& sm, const std::vector<ShadingLight>& lights,
                                const Viewer& viewer, const Case& c) {
  std::vector<float> out;
  for (size_t i = 0; i + 8 <= c.position.size(); i += 8) {
    alignas(32) float p[3][8], nn[3][8];
    for (int l = 0; l < 8; ++l)
      for (int k = 0; k < 3; ++k) {
        p[k][l] = c.position[i + l][k];
        nn[k][l] = c.normal[i + l][k];
      }
    SurfaceLanes s;
    for (int k = 0; k < 3; ++k) {
      s.position[k] = F8::load(p[k]);
      s.normal[k] = F8::load(nn[k]);
    }
    F8 rgb[3];
    shade_phong_blinn(sm, lights, viewer, s, rgb);
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 8; ++l) out.push_back(rgb[k][l]);
  }
  return out;
}

// Max over lanes/channels of |fast - reference| / (1 + |reference|), seen from `eye`.
double compare_to_reference(const Material& mat, ShadingModel model, float n,
                            const std::vector<Light>& lights, const Case& c,
                            glm::vec3 eye = {0.0f, 0.0f, 5.0f}) {
  MaterialOverrides o;
  o.has_model = true;
  o.model = model;
  o.has_shininess = true;
  o.shininess = n;
  const glm::vec3 ambient(0.05f, 0.04f, 0.03f);
  const ShadingMaterial sm = prepare_material(mat, ambient, o, exact_method());
  std::vector<ShadingLight> sl;
  for (const Light& l : lights) sl.push_back(prepare_light(l, 1.3f));
  Viewer viewer;
  viewer.position = eye;
  test::ReferenceLighting ref;
  ref.lights = lights;
  ref.ambient = glm::dvec3(ambient);
  ref.exposure = 1.3;
  ref.eye = glm::dvec3(viewer.position);
  const std::vector<float> fast = shade_points(sm, sl, viewer, c);  // per batch: 3 x 8 lanes
  double worst = 0;
  for (size_t i = 0; i + 8 <= c.position.size(); i += 8)
    for (int l = 0; l < 8; ++l) {
      test::ReferenceSurface rs;
      rs.position = glm::dvec3(c.position[i + l]);
      rs.normal = glm::dvec3(c.normal[i + l]);
      const glm::dvec3 want = test::reference_shade(mat, model, n, ref, rs);
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(fast[3 * i + 8 * k + l] - want[k]) / (1.0 + std::abs(want[k])));
    }
  return worst;
}

// Points of a unit sphere's visible half seen from (0, 0, 5), in rows of eight neighbours, as
// the renderer hands them over (batches that lie wholly outside a highlight are common).
Case sphere_points(int rows) {
  Case c;
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < 64; ++i) {
      const float u = -0.95f + 1.9f * i / 63.0f, v = -0.95f + 1.9f * r / (rows - 1.0f);
      const float z2 = 1.0f - u * u - v * v;
      const glm::vec3 p(u, v, std::sqrt(std::max(z2, 0.0025f)));
      c.position.push_back(p);
      c.normal.push_back(p);
    }
  return c;
}

// Random lights (random_lights, exposure 1.3) over sphere_points(rows), seen from (0, 0, 5).
struct SphereView {
  std::vector<ShadingLight> lights;
  Viewer viewer;
  Case points;
  std::vector<float> shade(const ShadingMaterial& m) const {
    return shade_points(m, lights, viewer, points);
  }
};
SphereView sphere_view(unsigned seed, int rows) {
  std::mt19937 rng(seed);
  SphereView v;
  for (const Light& l : random_lights(rng)) v.lights.push_back(prepare_light(l, 1.3f));
  v.viewer.position = {0.0f, 0.0f, 5.0f};
  v.points = sphere_points(rows);
  return v;
}

ShadingMaterial material_for(const Material& mat, ShadingModel model, float n, const char* method) {
  MaterialOverrides o;
  o.has_model = o.has_shininess = true;
  o.model = model;
  o.shininess = n;
  return prepare_material(mat, glm::vec3(0.05f), o, *cosn::find_method(method));
}

// The shader skips cos^n where the method's zero region (Prepared::zero_below) makes S = 0:
// the same bits as evaluating everywhere, for both models, several methods and exponents.
TEST(PhongBlinn, SkippingTheMethodsZeroRegionGivesTheSameBits) {
  const SphereView view = sphere_view(11, 48);
  Material mat;
  mat.kd = {0.5f, 0.4f, 0.3f};
  mat.ks = {0.6f, 0.6f, 0.6f};
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn})
    for (const char* name : {"exact", "pow-float", "limit", "limit-k4"})
      for (float n : {8.0f, 64.0f, 1000.0f}) {
        const ShadingMaterial skipping = material_for(mat, model, n, name);
        ShadingMaterial evaluating = skipping;
        evaluating.skip_specular_below = 0.0f;
        SCOPED_TRACE(::testing::Message() << name << " n=" << n << " model=" << int(model));
        // The limit family has a region only where n exceeds its 2^k (limit-k4: 16).
        if (std::string(name).starts_with("limit") && skipping.skip_specular_below == 0.0f) continue;
        ASSERT_GT(skipping.skip_specular_below, 0.0f) << "no zero region stated";
        EXPECT_EQ(view.shade(skipping), view.shade(evaluating));
      }
}

// What is skipped is S alone: skipping every input below 1 gives the bits of ks = 0, and on
// these points (which do have highlights) differs from evaluating.
TEST(PhongBlinn, SkippingEveryInputDropsTheHighlightOnly) {
  const SphereView view = sphere_view(12, 40);
  Material mat;
  mat.ks = {0.6f, 0.5f, 0.4f};
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    const ShadingMaterial evaluating = material_for(mat, model, 20.0f, "pow-float");
    ShadingMaterial skipping = evaluating, no_specular = evaluating;
    skip_specular_at_or_below(skipping, 1.0);
    no_specular.ks = no_specular.ks_tinted = glm::vec3(0.0f);
    const std::vector<float> dark = view.shade(no_specular);
    EXPECT_EQ(view.shade(skipping), dark) << int(model);
    EXPECT_NE(view.shade(evaluating), dark) << int(model);
  }
}

TEST(PhongBlinn, SkipThresholdIsClampedAndLoweredByTheTestsRoundingMargin) {
  ShadingMaterial m;
  skip_specular_at_or_below(m, 0.5);
  EXPECT_EQ(m.skip_specular_below, static_cast<float>(0.5 * (1.0 - 0x1p-21)));
  EXPECT_LT(m.skip_specular_below, 0.5f);
  skip_specular_at_or_below(m, 2.0);
  EXPECT_LT(m.skip_specular_below, 1.0f);
  EXPECT_GT(m.skip_specular_below, 0.999f);
  for (double bad : {-1.0, 0.0, std::nan("")}) {
    skip_specular_at_or_below(m, bad);
    EXPECT_EQ(m.skip_specular_below, 0.0f) << bad;
  }
}

TEST(PhongBlinn, ExactMethodMatchesDoubleReference) {
  std::mt19937 rng(2024);
  const std::vector<Light> lights = random_lights(rng);
  const Case c = random_points(rng, 4096);
  Material mat;
  mat.ka = {0.3f, 0.5f, 0.7f};
  mat.kd = {0.6f, 0.3f, 0.2f};
  mat.ks = {0.5f, 0.5f, 0.4f};
  mat.emissive = {0.01f, 0.0f, 0.02f};
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    for (float n : {0.5f, 1.0f, 8.0f, 32.0f, 128.0f, 512.0f, 1000.0f, 10000.0f}) {
      // The float cosine is off by e ~ 3e-7; x^n moves by at most n*e for n >= 1 and by e^n
      // for n < 1 (Hoelder). (n = 0 is a step at x = 0: no tolerance would mean anything.)
      const double e = 3e-7;
      const double tolerance = 2e-6 + (n >= 1.0f ? 1.3 * e * n : std::pow(e, double(n)));
      EXPECT_LE(compare_to_reference(mat, model, n, lights, c), tolerance)
          << (model == ShadingModel::phong ? "phong" : "blinn") << " n=" << n;
    }
  }
}

TEST(PhongBlinn, MoreLightsThanOnePassMatchDoubleReference) {
  // The shader evaluates cos^n for up to kLightsPerPass lights per span call: 12 lights take
  // two passes (and lights that light no lane of a batch are left out of a pass).
  static_assert(shading_detail::kLightsPerPass < 12);
  std::mt19937 rng(77);
  std::vector<Light> lights;
  for (int i = 0; i < 4; ++i)
    for (const Light& l : random_lights(rng)) lights.push_back(l);
  for (Light& l : lights) l.intensity *= 0.25f;  // keep the sum near one light's
  const Case c = random_points(rng, 2048);
  Material mat;
  mat.ks = {0.5f, 0.5f, 0.4f};
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn})
    for (float n : {8.0f, 128.0f}) {
      const double tolerance = 2e-6 + 1.3 * 3e-7 * n;
      EXPECT_LE(compare_to_reference(mat, model, n, lights, c), tolerance)
          << (model == ShadingModel::phong ? "phong" : "blinn") << " n=" << n;
    }
}

TEST(PhongBlinn, FarFromTheOriginMatchesDoubleReference) {
  // The scene of ExactMethodMatchesDoubleReference 10^6 times larger (lights 10^12 times
  // brighter: the same image) and normals 1000 times longer (a scaled instance): Blinn's
  // unnormalised products (|N'|^2 |dH|^2, about 4 |N'|^2 d^2 |V'|^2 ~ 1e32 here) stay in range.
  constexpr float kScale = 1e6f;
  std::mt19937 rng(2024);
  std::vector<Light> lights = random_lights(rng);
  for (Light& l : lights) {
    l.position *= kScale;
    l.range *= kScale;
    if (l.type != LightType::directional) l.intensity *= kScale * kScale;
  }
  Case c = random_points(rng, 2048);
  for (glm::vec3& p : c.position) p *= kScale;
  for (glm::vec3& nn : c.normal) nn *= 1000.0f;
  Material mat;
  mat.ks = {0.5f, 0.5f, 0.4f};
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn})
    for (float n : {8.0f, 128.0f}) {
      const double tolerance = 2e-6 + 1.3 * 3e-7 * n;
      EXPECT_LE(compare_to_reference(mat, model, n, lights, c, glm::vec3(0.0f, 0.0f, 5.0f) * kScale),
                tolerance)
          << (model == ShadingModel::phong ? "phong" : "blinn") << " n=" << n;
    }
}

TEST(PhongBlinn, EyeAtTheShadedPointMatchesDoubleReference) {
  // V = 0 within the guard (|V|^2 <= 1e-20, docs/design.md): Blinn's H is L, Phong's R·V is 0, and
  // a zero normal faces V = 0 (unlit).
  std::mt19937 rng(5);
  const std::vector<Light> lights = random_lights(rng);
  const glm::vec3 eye(0.0f);
  Case c = random_points(rng, 64);
  for (glm::vec3& p : c.position) p *= 5e-11f;  // |V| < 1e-10 m
  for (int i = 3; i < 64; i += 8) c.normal[i] = glm::vec3(0.0f);
  Material mat;
  mat.ks = {0.5f, 0.5f, 0.4f};
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn})
    EXPECT_LE(compare_to_reference(mat, model, 32.0f, lights, c, eye), 2e-6 + 1.3 * 3e-7 * 32)
        << (model == ShadingModel::phong ? "phong" : "blinn");
}

// Eight identical lanes at `position` with `normal`, one light.
glm::vec3 shade_one(const Material& mat, ShadingModel model, float n, const Light& light,
                    glm::vec3 eye, glm::vec3 position, glm::vec3 normal) {
  MaterialOverrides o;
  o.has_model = true;
  o.model = model;
  o.has_shininess = true;
  o.shininess = n;
  const ShadingMaterial sm = prepare_material(mat, glm::vec3(0.0f), o, exact_method());
  const ShadingLight sl = prepare_light(light, 1.0f);
  Viewer viewer;
  viewer.position = eye;
  SurfaceLanes s;
  for (int k = 0; k < 3; ++k) {
    s.position[k] = F8(position[k]);
    s.normal[k] = F8(normal[k]);
  }
  F8 rgb[3];
  shade_phong_blinn(sm, std::span<const ShadingLight>(&sl, 1), viewer, s, rgb);
  return {rgb[0][0], rgb[1][0], rgb[2][0]};
}

Material specular_only() {
  Material m;
  m.ka = glm::vec3(0.0f);
  m.kd = glm::vec3(0.0f);
  m.ks = glm::vec3(1.0f);
  return m;
}

TEST(PhongBlinn, MirrorDirectionGivesFullHighlightInBothModels) {
  // Light and eye symmetric about N = +z: R = V and H = N, so S = 1 for any n.
  Light l;
  l.type = LightType::directional;
  l.direction = glm::normalize(glm::vec3(-1.0f, 0.0f, -1.0f));  // travels towards -x, -z
  const glm::vec3 eye = glm::vec3(-1.0f, 0.0f, 1.0f) * 1000.0f;
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    const glm::vec3 c = shade_one(specular_only(), model, 1000.0f, l, eye, glm::vec3(0.0f),
                                  glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_NEAR(c.x, 1.0f, 1e-3f);
  }
}

TEST(PhongBlinn, PhongUsesReflectionAngleBlinnHalfAngle) {
  // Eye on the normal, light 2a off it: R·V = cos(2a), N·H = cos(a).
  const float a = 0.1f;
  Light l;
  l.type = LightType::directional;
  l.direction = -glm::vec3(std::sin(2 * a), 0.0f, std::cos(2 * a));
  const glm::vec3 eye(0.0f, 0.0f, 1e4f);
  const float n = 16.0f;
  const glm::vec3 phong = shade_one(specular_only(), ShadingModel::phong, n, l, eye, glm::vec3(0.0f),
                                    glm::vec3(0.0f, 0.0f, 1.0f));
  const glm::vec3 blinn = shade_one(specular_only(), ShadingModel::blinn, n, l, eye, glm::vec3(0.0f),
                                    glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_NEAR(phong.x, std::pow(std::cos(2 * a), n), 1e-4);
  EXPECT_NEAR(blinn.x, std::pow(std::cos(a), n), 1e-4);
}

TEST(PhongBlinn, SpotConeAndRangeWindowFollowKhrLightsPunctual) {
  Material diffuse_only;
  diffuse_only.ka = glm::vec3(0.0f);
  diffuse_only.kd = glm::vec3(1.0f);
  diffuse_only.ks = glm::vec3(0.0f);
  Light spot;
  spot.type = LightType::spot;
  spot.position = {0.0f, 0.0f, 2.0f};
  spot.direction = {0.0f, 0.0f, -1.0f};
  spot.inner_cone = 0.3f;
  spot.outer_cone = 0.6f;
  spot.intensity = 4.0f;
  const glm::vec3 eye(0.0f, 0.0f, 5.0f), up(0.0f, 0.0f, 1.0f);
  // On the axis: inside the inner cone, full 4 cd / 2^2 m^2 = 1 lux head-on.
  EXPECT_NEAR(shade_one(diffuse_only, ShadingModel::blinn, 1, spot, eye, {0, 0, 0}, up).x, 1.0f, 1e-6f);
  // Outside the outer cone: nothing.
  const float far_x = 2.0f * std::tan(0.65f);
  EXPECT_EQ(shade_one(diffuse_only, ShadingModel::blinn, 1, spot, eye, {far_x, 0, 0}, up).x, 0.0f);
  // Halfway in cos between the cones: the smooth cone gives 0.5^2 of the unconed value.
  const float cos_mid = 0.5f * (std::cos(0.3f) + std::cos(0.6f));
  const float mid_x = 2.0f * std::tan(std::acos(cos_mid));
  const float d2 = 4.0f + mid_x * mid_x, ndl = 2.0f / std::sqrt(d2);
  EXPECT_NEAR(shade_one(diffuse_only, ShadingModel::blinn, 1, spot, eye, {mid_x, 0, 0}, up).x,
              0.25f * 4.0f / d2 * ndl, 1e-5f);
  // Range window: at d = range/2^(1/4) the window is 1/2.
  Light point;
  point.range = 4.0f;
  point.intensity = 1.0f;
  const float d = 4.0f / std::pow(2.0f, 0.25f);
  point.position = {0.0f, 0.0f, d};
  EXPECT_NEAR(shade_one(diffuse_only, ShadingModel::blinn, 1, point, eye, {0, 0, 0}, up).x,
              0.5f / (d * d), 1e-6f);
  point.position = {0.0f, 0.0f, 4.5f};  // beyond the range
  EXPECT_EQ(shade_one(diffuse_only, ShadingModel::blinn, 1, point, eye, {0, 0, 0}, up).x, 0.0f);
}

}  // namespace
}  // namespace specula

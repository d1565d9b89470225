// Whole images of the default scene against the double-precision reference renderer
// (tests/support/reference_renderer.h): the exact cos^n method within one 8-bit level, every
// approximate method within the level bound its certified error gives (docs/design.md).
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <map>
#include <vector>

#include "renderer/rgba8_image.h"
#include "scene/builtin_scenes.h"
#include "tests/support/reference_renderer.h"

namespace specula {
namespace {

FrameOptions small_default(ShadingModel model) {
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  o.overrides.has_model = true;
  o.overrides.model = model;
  return o;
}

const char* name_of(ShadingModel m) { return m == ShadingModel::phong ? "phong" : "blinn"; }

// The reference of the default scene per model, computed once for the whole file.
const test::ReferenceImage& reference_for(ShadingModel model) {
  static std::map<ShadingModel, test::ReferenceImage> cache;
  auto it = cache.find(model);
  if (it == cache.end())
    it = cache.emplace(model, test::reference_render(make_builtin_scene("default"), small_default(model))).first;
  return it->second;
}

TEST(RenderReference, ExactMethodIsWithinOneLevelOfTheDoubleReference) {
  const Scene scene = make_builtin_scene("default");
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    FrameOptions o = small_default(model);
    o.cosn = "exact";
    const Rgba8Image fast = render_rgba8(scene, o);
    EXPECT_LE(test::max_level_difference(reference_for(model), fast.pixels), 1) << name_of(model);
    // The image is not trivially dark: the highlights reach well above mid grey.
    int brightest = 0;
    for (size_t i = 0; i < fast.pixels.size(); i += 4)
      brightest = std::max<int>(brightest, fast.pixels[i]);
    EXPECT_GT(brightest, 200) << name_of(model);
  }
}

// The world position is rebuilt from the sample and w under a perspective camera (the sample
// grid is width x ssaa wide) and interpolated under an orthographic one (pipeline.cpp): both stay
// within one level of the reference, which interpolates the mesh's positions in double.
TEST(RenderReference, ExactMethodIsWithinOneLevelWithSsaaAndAnOrthographicCamera) {
  Scene scene = make_builtin_scene("default");
  Camera ortho = scene.cameras[0];  // the same view: half extents at the spheres' distance
  ortho.type = Camera::Type::orthographic;
  ortho.xmag = 7.2f;
  ortho.ymag = 4.05f;
  ortho.zfar = 40.0f;
  scene.cameras.push_back(ortho);
  for (const int camera : {0, 1}) {
    for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
      FrameOptions o = small_default(model);
      o.width = 320;
      o.height = 180;
      o.ssaa = camera == 0 ? 2 : 1;
      o.camera = camera;
      o.cosn = "exact";
      const Rgba8Image fast = render_rgba8(scene, o);
      EXPECT_LE(test::max_level_difference(test::reference_render(scene, o), fast.pixels), 1)
          << name_of(model) << " camera " << camera;
      int brightest = 0;
      for (size_t i = 0; i < fast.pixels.size(); i += 4)
        brightest = std::max<int>(brightest, fast.pixels[i]);
      EXPECT_GT(brightest, 200) << name_of(model) << " camera " << camera;
    }
  }
}

TEST(RenderReference, ApproximateMethodsStayWithinTheirCertifiedBound) {
  const Scene scene = make_builtin_scene("default");
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    for (const cosn::Method* method : cosn::all_methods()) {
      FrameOptions o = small_default(model);
      o.cosn = std::string(method->name);
      const Rgba8Image fast = render_rgba8(scene, o);
      double allowed = 0;
      for (const MaterialChoice& c : fast.result.materials) allowed = std::max(allowed, c.bound_levels);
      // + 1: the float-vs-double rounding the exact method is allowed too.
      const int limit = static_cast<int>(std::floor(allowed)) + 1;
      EXPECT_LE(test::max_level_difference(reference_for(model), fast.pixels), limit)
          << name_of(model) << " " << method->name << " (bound " << allowed << " levels)";
    }
  }
}

TEST(RenderReference, AutoMethodIsWithinOneLevelOfTheExactRender) {
  const Scene scene = make_builtin_scene("default");
  FrameOptions exact;
  exact.width = 640;
  exact.height = 360;
  FrameOptions automatic = exact;
  automatic.cosn = "auto";
  automatic.tolerance = 1.0;
  const Rgba8Image a = render_rgba8(scene, exact), b = render_rgba8(scene, automatic);
  int worst = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
  EXPECT_LE(worst, 1);
  for (const MaterialChoice& c : b.result.materials) EXPECT_LE(c.bound_levels, 1.0) << c.material;
}

TEST(RenderReference, DefaultSceneDoesNotClipAndEverySphereIsDistinct) {
  const Scene scene = make_builtin_scene("default");
  FrameOptions o;
  o.width = 640;
  o.height = 360;
  const Rgba8Image img = render_rgba8(scene, o);
  int brightest = 0;
  for (size_t i = 0; i < img.pixels.size(); i += 4)
    for (int c = 0; c < 3; ++c) brightest = std::max<int>(brightest, img.pixels[i + c]);
  EXPECT_LT(brightest, 255);
  // Each sphere against each other one, over a 61x61 patch around its projected centre (inside
  // its disc, with its highlights): some pixel differs clearly.
  const FrameCamera camera = frame_camera(scene, o);
  std::vector<glm::ivec2> centres;
  for (const Instance& inst : scene.instances) {
    const glm::vec4 clip = clip_from_object(camera, inst) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const glm::ivec2 c(static_cast<int>((clip.x / clip.w + 1.0f) * 0.5f * o.width),
                       static_cast<int>((1.0f - clip.y / clip.w) * 0.5f * o.height));
    ASSERT_TRUE(c.x >= 30 && c.x + 30 < o.width && c.y >= 30 && c.y + 30 < o.height);
    centres.push_back(c);
  }
  ASSERT_EQ(centres.size(), 12u);
  const auto at = [&](glm::ivec2 p, int c) {
    return static_cast<int>(img.pixels[(static_cast<size_t>(p.y) * o.width + p.x) * 4 + c]);
  };
  for (size_t a = 0; a < centres.size(); ++a)
    for (size_t b = a + 1; b < centres.size(); ++b) {
      int most = 0;
      for (int dy = -30; dy <= 30; ++dy)
        for (int dx = -30; dx <= 30; ++dx)
          for (int c = 0; c < 3; ++c)
            most = std::max(most, std::abs(at(centres[a] + glm::ivec2(dx, dy), c) -
                                           at(centres[b] + glm::ivec2(dx, dy), c)));
      EXPECT_GE(most, 16) << "spheres " << a << " and " << b;
    }
}

}  // namespace
}  // namespace specula

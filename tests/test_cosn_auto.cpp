// `--cosn auto`: the cheapest method whose certified bound keeps every 8-bit level
// within the tolerance. The property: the auto render differs from the exact-pow render of the
// same frame by at most the tolerance (1 level), on the default scene and on every shared model;
// and auto really picks something cheaper than exact where it can.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/rgba8_image.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_import.h"
#include "tests/support/paths.h"

namespace specula {
namespace {

int max_difference(const Rgba8Image& a, const Rgba8Image& b) {
  int d = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    if (i % 4 != 3) d = std::max(d, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
  return d;
}

// Renders with exact and with auto; returns the max 8-bit difference; records auto's choices.
int auto_vs_exact(const Scene& scene, FrameOptions o, std::vector<MaterialChoice>* choices = nullptr) {
  o.cosn = "exact";
  const Rgba8Image exact = render_rgba8(scene, o);
  o.cosn = "auto";
  o.tolerance = 1.0;
  const Rgba8Image fast = render_rgba8(scene, o);
  if (choices) *choices = fast.result.materials;
  return max_difference(exact, fast);
}

TEST(CosnAuto, DefaultSceneStaysWithinOneLevelOfExactForBothModels) {
  const Scene scene = make_builtin_scene("default");
  for (const char* model : {"phong", "blinn"}) {
    FrameOptions o;
    o.width = 640;
    o.height = 360;
    o.overrides.has_model = true;
    o.overrides.model = std::string(model) == "phong" ? ShadingModel::phong : ShadingModel::blinn;
    std::vector<MaterialChoice> choices;
    EXPECT_LE(auto_vs_exact(scene, o, &choices), 1) << model;
    ASSERT_FALSE(choices.empty());
    const bool all_exact = std::all_of(choices.begin(), choices.end(),
                                       [](const MaterialChoice& c) { return c.method == "exact"; });
    EXPECT_FALSE(all_exact) << "auto never picked a cheaper method than exact";
    for (const MaterialChoice& c : choices) EXPECT_LE(c.bound_levels, 1.0) << c.material;
  }
}

// Auto skips the highlight where x^n is worth at most half the tolerance, and reports it: the
// skipped input lies above the method's own zero region, and the skipped tail, in levels, is
// within half the tolerance (bound_levels / bound is the material's levels per unit of S).
TEST(CosnAuto, SkippedHighlightTailIsWithinHalfTheTolerance) {
  const Scene scene = make_builtin_scene("default");
  FrameOptions o;
  o.cosn = "auto";
  for (double tolerance : {1.0, 0.25}) {
    o.tolerance = tolerance;
    const std::vector<MaterialChoice> choices = choose_cosn_methods(scene, o);
    ASSERT_EQ(choices.size(), scene.materials.size());
    for (size_t m = 0; m < choices.size(); ++m) {
      const MaterialChoice& c = choices[m];
      const double shader_n = cosn_exponent(effective_model(scene.materials[m], o.overrides), c.n);
      const double zero_below = cosn::prepare(*cosn::find_method(c.method), shader_n).zero_below;
      SCOPED_TRACE(::testing::Message() << c.material << " tolerance " << tolerance);
      EXPECT_GT(c.skip_below, zero_below);
      EXPECT_LE(c.skip_below, 1.0);
      ASSERT_GT(c.bound, 0.0);
      const double tail_levels = std::pow(c.skip_below, shader_n) * c.bound_levels / c.bound;
      EXPECT_LE(tail_levels, 0.5 * tolerance * (1 + 1e-9));
      EXPECT_GT(tail_levels, 0.49 * tolerance) << "the skip spends less of the tolerance than it may";
      EXPECT_LE(c.bound_levels, tolerance * (1 + 1e-9));
    }
  }
  // Named methods report no skipped tail.
  o.cosn = "pow-float";
  for (const MaterialChoice& c : choose_cosn_methods(scene, o)) EXPECT_EQ(c.skip_below, 0.0) << c.material;
}

// A material with no specular (ks = 0, nothing tinted) shows nothing of S: auto skips all of it
// (skip_below 1, so the shader never evaluates cos^n for it) and reports no error, and the image
// is the exact render's, bit for bit (ks·S = 0 whatever S). bench_frame's shade/ ceiling, the
// shade pass with no cos^n at all, is this scene.
TEST(CosnAuto, MaterialsWithoutSpecularSkipTheWholeHighlightAtNoError) {
  Scene scene = make_builtin_scene("default");
  for (Material& m : scene.materials) m.ks = m.ks_tinted = glm::vec3(0.0f);
  FrameOptions o;
  o.width = 320;
  o.height = 180;
  std::vector<MaterialChoice> choices;
  EXPECT_EQ(auto_vs_exact(scene, o, &choices), 0);
  ASSERT_EQ(choices.size(), scene.materials.size());
  for (const MaterialChoice& c : choices) {
    EXPECT_EQ(c.skip_below, 1.0) << c.material;
    EXPECT_EQ(c.bound_levels, 0.0) << c.material;
  }
}

TEST(CosnAuto, EverySharedModelStaysWithinOneLevelOfExact) {
  SPECULA_REQUIRE_MODELS();
  int models = 0;
  for (const std::filesystem::path& p : test::model_files()) {
    if (p.extension() != ".gltf" || p.parent_path().filename() != "glTF") continue;
    std::vector<std::string> warnings;
    const Scene scene = import_gltf(p, GltfImportOptions{}, warnings);
    FrameOptions o;
    o.width = 160;
    o.height = 120;
    EXPECT_LE(auto_vs_exact(scene, o), 1) << p.filename();
    ++models;
  }
  EXPECT_GT(models, 20) << "expected the Khronos sample models in " << test::models_dir();
}

}  // namespace
}  // namespace specula

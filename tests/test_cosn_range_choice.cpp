// `--cosn auto` for a material whose n varies per pixel: the choice is made over the material's
// range of n among the methods that take n per lane, its bound is the range's (of the method's
// kind) and within the tolerance, no cheaper such method fits, a named method that cannot take n
// per lane falls back to exact and says so, and materials without a range choose as before.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "renderer/cosn_choice.h"
#include "renderer/scene_shader.h"
#include "scene/builtin_scenes.h"
#include "shading/shading_material.h"

namespace specula {
namespace {

std::vector<ShininessRange> one_range(const Scene& scene, size_t m, float lo, float hi) {
  std::vector<ShininessRange> ranges(scene.materials.size());
  ranges[m] = {true, lo, hi};
  return ranges;
}

TEST(CosnRangeChoice, AutoChoosesTheCheapestPerLaneMethodWhoseRangeBoundFits) {
  const Scene scene = make_builtin_scene("default");
  FrameOptions o;
  o.cosn = "auto";
  o.width = 640;
  o.height = 360;
  for (float lo : {1.0f, 8.0f, 100.0f}) {
    for (float hi : {lo, 2 * lo, 1000.0f}) {
      const auto ranges = one_range(scene, 3, lo, hi);
      const MaterialChoice c = choose_cosn_methods(scene, o, ranges)[3];
      ASSERT_TRUE(c.varying_n);
      EXPECT_EQ(c.n_lo, lo);
      EXPECT_EQ(c.n_hi, hi);
      const cosn::Method* chosen = cosn::find_method(c.method);
      ASSERT_NE(chosen, nullptr);
      ASSERT_TRUE(chosen->supports_varying_n()) << c.method;
      EXPECT_EQ(c.bound_certified, chosen->bound_kind == cosn::BoundKind::certified);
      if (c.method != "exact") {
        EXPECT_LE(c.bound_levels, o.tolerance) << c.method;
      }
      // levels per unit of S, then every cheaper per-lane method's range bound is too large.
      const double per_unit = c.bound_levels / c.bound;
      const ShadingModel model = effective_model(scene.materials[3], o.overrides);
      for (const cosn::Method* m : cosn::all_methods()) {
        if (!m->supports_varying_n() || m->nominal_ns >= chosen->nominal_ns) continue;
        const cosn::PreparedRange r =
            cosn::prepare_range(*m, cosn_exponent(model, lo), cosn_exponent(model, hi));
        EXPECT_GT(r.bound * per_unit, o.tolerance) << m->name << " is cheaper and fits";
      }
      // The chosen method's bound covers its per-lane bound over the whole range.
      const cosn::PreparedRange r =
          cosn::prepare_range(*chosen, cosn_exponent(model, lo), cosn_exponent(model, hi));
      EXPECT_GE(c.bound, r.bound);
    }
  }
}

TEST(CosnRangeChoice, MaterialsWithoutARangeChooseAsBefore) {
  const Scene scene = make_builtin_scene("default");
  FrameOptions o;
  o.cosn = "auto";
  const std::vector<MaterialChoice> before = choose_cosn_methods(scene, o);
  const auto ranges = one_range(scene, 5, 10.0f, 20.0f);
  const std::vector<MaterialChoice> after = choose_cosn_methods(scene, o, ranges);
  ASSERT_EQ(before.size(), after.size());
  for (size_t m = 0; m < before.size(); ++m) {
    if (m == 5) {
      EXPECT_TRUE(after[m].varying_n);
      continue;
    }
    EXPECT_FALSE(after[m].varying_n);
    EXPECT_EQ(after[m].method, before[m].method);
    EXPECT_EQ(after[m].bound, before[m].bound);
    EXPECT_EQ(after[m].skip_below, before[m].skip_below);
  }
}

TEST(CosnRangeChoice, ChooserHandsTheShaderTheRangeInItsExponent) {
  const Scene scene = make_builtin_scene("default");
  FrameOptions o;
  o.cosn = "auto";
  std::vector<ShadingLight> lights;
  prepare_frame_lights(scene, o, lights);
  CosnChooser chooser;
  ChosenMethods chosen;
  const auto ranges = one_range(scene, 8, 16.0f, 400.0f);  // a Blinn material: n/2
  chooser.choose(scene, o, lights, chosen, ranges);
  ASSERT_EQ(scene.materials[8].model, ShadingModel::blinn);
  const cosn::PreparedRange& r = chosen.prepared_range[8];
  ASSERT_NE(r.method, nullptr);
  EXPECT_EQ(r.n_lo, 8.0f);
  EXPECT_EQ(r.n_hi, 200.0f);
  EXPECT_EQ(r.method->name, chosen.choices[8].method);
  EXPECT_EQ(chosen.prepared_range[0].method, nullptr);  // uniform n
  EXPECT_THROW(chooser.choose(scene, o, lights, chosen, std::vector<ShininessRange>(2)),
               std::invalid_argument);
}

TEST(CosnRangeChoice, NamedMethodWithoutPerLaneExponentFallsBackToExact) {
  const Scene scene = make_builtin_scene("default");
  FrameOptions o;
  o.cosn = "auto";
  o.cosn = "table";
  const auto ranges = one_range(scene, 2, 4.0f, 64.0f);
  const std::vector<MaterialChoice> c = choose_cosn_methods(scene, o, ranges);
  EXPECT_EQ(c[2].method, "exact");
  EXPECT_EQ(c[2].unsupported_request, "table");
  EXPECT_EQ(c[0].method, "table");
  o.cosn = "schlick";
  const MaterialChoice s = choose_cosn_methods(scene, o, ranges)[2];
  EXPECT_EQ(s.method, "schlick");
  EXPECT_FALSE(s.bound_certified);
  EXPECT_TRUE(s.unsupported_request.empty());
}

TEST(CosnRangeChoice, ShininessOverrideMakesNUniform) {
  const Scene scene = make_builtin_scene("default");
  FrameOptions o;
  o.cosn = "auto";
  o.overrides.has_shininess = true;
  o.overrides.shininess = 50.0f;
  const auto ranges = one_range(scene, 1, 4.0f, 64.0f);
  const MaterialChoice c = choose_cosn_methods(scene, o, ranges)[1];
  EXPECT_FALSE(c.varying_n);
  EXPECT_EQ(c.n, 50.0);
}

// A textured material's n varies per pixel only through a metallic-roughness texture whose
// range is more than one n, or a normal map (Toksvig lowers n towards 0); a base colour texture
// alone leaves n uniform, so its choice is the uniform one (any method, "n = ..." in reports).
TEST(CosnRangeChoice, TexturedMaterialsVaryOnlyWhereTheirNCan) {
  Scene scene = make_builtin_scene("default");
  ASSERT_GE(scene.materials.size(), 4u);
  for (Material& m : scene.materials) m.shininess_min = m.shininess_max = m.shininess;
  scene.materials[0].base_color_texture.texture = 0;  // colour only
  scene.materials[1].metallic_roughness_texture.texture = 0;
  scene.materials[1].shininess_min = 10.0f, scene.materials[1].shininess_max = 300.0f;
  scene.materials[2].metallic_roughness_texture.texture = 0;  // a constant texture: one n
  scene.materials[3].normal_texture.texture = 0;
  std::vector<ShininessRange> ranges;
  textured_shininess_ranges(scene, ranges);
  ASSERT_EQ(ranges.size(), scene.materials.size());
  EXPECT_FALSE(ranges[0].varying);
  EXPECT_TRUE(ranges[1].varying);
  EXPECT_EQ(ranges[1].lo, 10.0f);
  EXPECT_EQ(ranges[1].hi, 300.0f);
  EXPECT_FALSE(ranges[2].varying);
  EXPECT_TRUE(ranges[3].varying);
  EXPECT_EQ(ranges[3].lo, 0.0f);
  EXPECT_EQ(ranges[3].hi, scene.materials[3].shininess);
  for (size_t m = 4; m < ranges.size(); ++m) EXPECT_FALSE(ranges[m].varying) << m;
  FrameOptions o;
  o.cosn = "auto";
  const std::vector<MaterialChoice> choices = choose_cosn_methods(scene, o, ranges);
  EXPECT_FALSE(choices[0].varying_n);
  EXPECT_EQ(choices[0].n, scene.materials[0].shininess);
  EXPECT_TRUE(choices[1].varying_n);
}

}  // namespace
}  // namespace specula

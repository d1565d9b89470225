// The lane dispatch (docs/design.md "Lane dispatch"): lane_path() names the path SPECULA_LANES
// forces (ctest runs this test once per lane set with it set), any other value is an error
// value from every call that needs lanes, and the command line renders
// the same bytes on the AVX2 and the portable path: built-in scenes with and without
// supersampling and a glTF model.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "shading/cpu_support.h"
#include "specula/cosn.h"
#include "specula/lane_path.h"
#include "specula/renderer.h"
#include "tests/support/cli_fixture.h"
#include "tests/support/paths.h"

namespace specula::test {
namespace {

TEST(LanePath, IsTheForcedPathOrTheBestTheCpuRuns) {
  const char* forced = std::getenv("SPECULA_LANES");
  const Result<std::string_view> path = lane_path();
  ASSERT_TRUE(path.ok()) << path.error();
  if (forced != nullptr && *forced != '\0') {
    EXPECT_EQ(*path, forced);
  } else {
#if defined(SPECULA_LANE_SETS_AVX2)
    EXPECT_EQ(*path, cpu_has_avx2_fma() ? "avx2" : "portable");
#else
    EXPECT_EQ(*path, "portable");
#endif
  }
  EXPECT_TRUE(Renderer().status().ok());
  EXPECT_FALSE(cosn::list_methods().empty());
}

// Run by ctest with SPECULA_LANES=sse9 (tests/CMakeLists.txt); skips under the other values.
TEST(LanePath, UnknownForcedPathIsAnErrorValueEverywhere) {
  const char* forced = std::getenv("SPECULA_LANES");
  const std::string value = forced ? forced : "";
  if (value.empty() || value == "avx2" || value == "portable")
    GTEST_SKIP() << "needs SPECULA_LANES set to an unknown value";
  const std::string message = "SPECULA_LANES='" + value + "' is neither avx2 nor portable";
  const Result<std::string_view> path = lane_path();
  ASSERT_FALSE(path.ok());
  EXPECT_EQ(path.error(), message);
  EXPECT_EQ(Renderer().status().error(), message);
  const Result<cosn::PreparedMethod> prepared = cosn::prepare("exact", 8.0);
  ASSERT_FALSE(prepared.ok());
  EXPECT_EQ(prepared.error(), message);
  EXPECT_TRUE(cosn::list_methods().empty());
}

class LanePathCli : public CliTest {
 protected:
  // Renders `args` on both paths into this test's folder and expects the same PNG bytes.
  void expect_same_bytes_on_both_paths(const std::string& args) {
    const CommandResult avx2 = specula_with("SPECULA_LANES=avx2", args + " -o " + out("avx2.png"));
    ASSERT_EQ(avx2.exit_code, 0) << avx2.output;
    const CommandResult portable =
        specula_with("SPECULA_LANES=portable", args + " -o " + out("portable.png"));
    ASSERT_EQ(portable.exit_code, 0) << portable.output;
    const std::string avx2_png = read_file(dir / "avx2.png");
    EXPECT_FALSE(avx2_png.empty());
    EXPECT_TRUE(avx2_png == read_file(dir / "portable.png")) << args;
  }
  void SetUp() override {
    CliTest::SetUp();
    if (IsSkipped()) return;
#if !defined(SPECULA_LANE_SETS_AVX2) || !defined(SPECULA_LANE_SETS_PORTABLE)
    GTEST_SKIP() << "this build has one lane set (SPECULA_SIMD)";
#endif
    if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2: one path only";
  }
};

TEST_F(LanePathCli, DefaultSceneIsByteIdenticalOnBothPaths) {
  expect_same_bytes_on_both_paths("render default --width 640 --height 360");
}

TEST_F(LanePathCli, SupersampledSceneIsByteIdenticalOnBothPaths) {
  expect_same_bytes_on_both_paths("render default --width 320 --height 180 --ssaa 2 --cosn auto");
}

TEST_F(LanePathCli, LargeSceneIsByteIdenticalOnBothPaths) {
  expect_same_bytes_on_both_paths("render large --width 640 --height 360");
}

TEST_F(LanePathCli, GltfModelIsByteIdenticalOnBothPaths) {
  SPECULA_REQUIRE_MODELS();
  expect_same_bytes_on_both_paths("render " + q(model_path("Duck/glTF/Duck.gltf")) +
                                  " --width 320 --height 240");
}

}  // namespace
}  // namespace specula::test

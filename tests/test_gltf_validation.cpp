// The glTF 2.0 specification's rules that scene/gltf_validation.h checks: each case breaks one
// rule in a valid one-triangle file (tests/test_gltf_builder.h). A rule whose violation leaves
// the drawing undefined refuses the file naming the rule; any other is a warning naming the rule,
// and strict loading (GltfLoadOptions::strict) refuses it with the same words.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "specula/scene.h"
#include "tests/support/cli_fixture.h"
#include "tests/support/paths.h"
#include "tests/test_gltf_builder.h"

namespace specula {
namespace {

using test::GltfBuilder;

// The one-triangle file with min and max on its POSITION accessor: it breaks no rule.
GltfBuilder valid_triangle() {
  GltfBuilder g = test::one_triangle();
  g.accessors[0].insert(g.accessors[0].size() - 1, R"(, "min": [0, 0, 0], "max": [1, 1, 0])");
  return g;
}

Result<LoadedScene> load(const GltfBuilder& g, bool strict) {
  const std::string json = g.json("data:application/octet-stream;base64," + test::base64(g.bin));
  GltfLoadOptions options;
  options.strict = strict;
  return load_gltf(std::as_bytes(std::span(json.data(), json.size())), "case.gltf", {}, options);
}

int lines_containing(const std::vector<std::string>& lines, const std::string& words) {
  int n = 0;
  for (const std::string& l : lines) n += l.find(words) != std::string::npos;
  return n;
}

// `g` loads with exactly one warning containing `rule`, and strict loading refuses it naming it.
void expect_warning(const GltfBuilder& g, const std::string& rule) {
  const Result<LoadedScene> lenient = load(g, false);
  ASSERT_TRUE(lenient.ok()) << lenient.error();
  EXPECT_EQ(lines_containing(lenient->warnings, rule), 1) << "expected one warning with \"" << rule << "\"";
  const Result<LoadedScene> strict = load(g, true);
  ASSERT_FALSE(strict.ok()) << "strict loading accepted a file that breaks \"" << rule << "\"";
  EXPECT_NE(strict.error().find("case.gltf"), std::string::npos) << strict.error();
  EXPECT_NE(strict.error().find(rule), std::string::npos) << strict.error();
}

void expect_refused(const GltfBuilder& g, const std::string& rule) {
  for (const bool strict : {false, true}) {
    const Result<LoadedScene> r = load(g, strict);
    ASSERT_FALSE(r.ok()) << "loaded a file that breaks \"" << rule << "\"";
    EXPECT_NE(r.error().find(rule), std::string::npos) << r.error();
  }
}

TEST(GltfValidation, TheValidFileLoadsStrictlyWithoutASpecificationWarning) {
  const Result<LoadedScene> r = load(valid_triangle(), true);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(lines_containing(r->warnings, "glTF 2.0"), 0);
}

TEST(GltfValidation, AnotherMajorVersionOrAHigherMinVersionIsRefused) {
  // The builder writes asset.version "2.0"; the same JSON with another asset object.
  auto with_asset = [](const std::string& asset) {
    const GltfBuilder v = valid_triangle();
    std::string j = v.json("data:application/octet-stream;base64," + test::base64(v.bin));
    j.replace(j.find(R"({"version": "2.0"})"), std::string(R"({"version": "2.0"})").size(), asset);
    return j;
  };
  for (const auto& [asset, rule] : std::vector<std::pair<std::string, std::string>>{
           {R"({"version": "3.0"})", "asset.version \"3.0\""},
           {R"({"version": "1.0"})", "asset.version \"1.0\""},
           {R"({"version": "2.0", "minVersion": "2.1"})", "asset.minVersion \"2.1\""}}) {
    const std::string j = with_asset(asset);
    const auto r = load_gltf(std::as_bytes(std::span(j.data(), j.size())), "case.gltf");
    ASSERT_FALSE(r.ok()) << asset;
    EXPECT_NE(r.error().find(rule), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("§3.2"), std::string::npos) << r.error();
  }
  const std::string minor = with_asset(R"({"version": "2.1"})");
  EXPECT_TRUE(load_gltf(std::as_bytes(std::span(minor.data(), minor.size())), "case.gltf").ok())
      << "a later minor version is loaded (§3.2)";
}

TEST(GltfValidation, PositionWithoutMinAndMaxIsAWarning) {
  expect_warning(test::one_triangle(), "has no min and max (glTF 2.0 §3.7.2.1");
}

TEST(GltfValidation, AccessorWithCountZeroIsAWarning) {
  GltfBuilder g = valid_triangle();
  g.accessor(g.view(std::vector<float>{1.0f}), test::kF32, 0, "SCALAR");
  expect_warning(g, "accessor 2: count 0 is below the minimum 1");
}

TEST(GltfValidation, MisalignedAccessorOffsetsAreWarnings) {
  GltfBuilder g = valid_triangle();
  // A u16 accessor at an odd byte offset, and a u8 vertex attribute at an offset of 2.
  g.accessor(g.view(std::vector<uint16_t>{0, 1, 2, 3}), test::kU16, 1, "SCALAR", "", 1);
  expect_warning(g, "accessor 2: byteOffset 1 (bufferView offset");
  GltfBuilder h = valid_triangle();
  const int colours = h.accessor(h.view(std::vector<uint8_t>(16, 255)), test::kU8, 3, "VEC4",
                                 R"(, "normalized": true)", 2);
  h.meshes[0] = R"({"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": )" + std::to_string(colours) +
                R"(}, "indices": 1}]})";
  expect_warning(h, "byteOffset 2 of a vertex attribute is not a multiple of 4");
}

TEST(GltfValidation, MinAndMaxOfTheWrongLengthAreAWarning) {
  GltfBuilder g = test::one_triangle();
  g.accessors[0].insert(g.accessors[0].size() - 1, R"(, "min": [0, 0], "max": [1, 1, 0])");
  expect_warning(g, "accessor 0: min and max need 3 numbers");
}

TEST(GltfValidation, NormalizedFloatIsAWarning) {
  GltfBuilder g = valid_triangle();
  g.accessor(g.view(std::vector<float>{1.0f}), test::kF32, 1, "SCALAR", R"(, "normalized": true)");
  expect_warning(g, "accessor 2: normalized is set on a FLOAT");
}

TEST(GltfValidation, BufferViewStrideOutsideTheSchemaIsRefusedAndAnEmptyViewIsAWarning) {
  // tinygltf itself refuses a byteStride that is not a multiple of 4 in [4, 252].
  GltfBuilder g = valid_triangle();
  g.view(std::vector<float>(80, 0.0f), 256);
  expect_refused(g, "byteStride");
  GltfBuilder h = valid_triangle();
  h.view(std::vector<float>(8, 0.0f), 6);
  expect_refused(h, "byteStride");
  GltfBuilder e = valid_triangle();
  e.view(std::vector<float>{});
  expect_warning(e, "bufferView 2: byteLength 0 is below the minimum 1");
}

TEST(GltfValidation, MeshWithoutPrimitivesIsAWarning) {
  GltfBuilder g = valid_triangle();
  g.meshes.push_back(R"({"primitives": []})");
  expect_warning(g, "mesh 1 has no primitive");
}

TEST(GltfValidation, ARotationThatIsNotAUnitQuaternionIsAWarning) {
  GltfBuilder h = valid_triangle();
  h.nodes[0] = R"({"mesh": 0, "rotation": [0, 0, 0, 2]})";
  expect_warning(h, "node 0: rotation has length 2, not a unit quaternion");
}

TEST(GltfValidation, SceneWithoutNodesIsAWarning) {
  GltfBuilder g = valid_triangle();
  g.scenes = R"([{"nodes": [0]}, {"nodes": []}])";
  expect_warning(g, "scene 1 lists no node");
}

TEST(GltfValidation, MaterialFactorsOutsideTheUnitIntervalAreWarnings) {
  for (const auto& [material, rule] : std::vector<std::pair<std::string, std::string>>{
           {R"({"pbrMetallicRoughness": {"baseColorFactor": [1.5, 0, 0, 1]}})", "a baseColorFactor component 1.5"},
           {R"({"pbrMetallicRoughness": {"metallicFactor": -0.5}})", "metallicFactor -0.5"},
           {R"({"pbrMetallicRoughness": {"roughnessFactor": 2}})", "roughnessFactor 2"},
           {R"({"emissiveFactor": [0, 3, 0]})", "an emissiveFactor component 3"}}) {
    GltfBuilder g = valid_triangle();
    g.materials.push_back(material);
    expect_warning(g, "material 0: " + rule + " is outside [0, 1]");
  }
}

TEST(GltfValidation, TextureIndicesOutOfRangeAreWarnings) {
  GltfBuilder g = valid_triangle();
  g.materials.push_back(R"({"emissiveTexture": {"index": 4}})");
  expect_warning(g, "material 0: emissiveTexture index 4 is out of range (the file has 0 textures)");
  GltfBuilder t = valid_triangle();
  t.extra_top_level = R"("textures": [{"source": 2}], )";
  expect_warning(t, "texture 0: source 2 is out of range (the file has 0 images)");
}

TEST(GltfValidation, RequiredExtensionsMustBeUsed) {
  GltfBuilder g = valid_triangle();
  g.extra_top_level = R"("extensionsRequired": ["KHR_lights_punctual"], )";
  expect_warning(g, "extensionsRequired lists KHR_lights_punctual, which extensionsUsed does not (glTF 2.0 §3.12)");
}

TEST(GltfValidation, TheSampleModelsBreakNoRuleOrSayWhich) {
  SPECULA_REQUIRE_MODELS();
  int checked = 0;
  for (const std::filesystem::path& file : test::model_files()) {
    const Result<LoadedScene> lenient = load_gltf(file);
    if (!lenient.ok()) continue;  // refused for other reasons, checked by test_gltf_models
    ++checked;
    const int violations = lines_containing(lenient->warnings, "glTF 2.0");
    const Result<LoadedScene> strict = load_gltf(file, GltfLoadOptions{.scene = -1, .strict = true});
    EXPECT_EQ(strict.ok(), violations == 0) << file << ": " << (strict.ok() ? "" : strict.error());
  }
  EXPECT_GT(checked, 0);
}

class GltfValidationCli : public test::CliTest {};

TEST_F(GltfValidationCli, StrictRefusesWhatOtherwiseIsAWarningAndIndicesMustBeNonNegative) {
  const std::filesystem::path file = test::one_triangle().write_gltf(dir.path, "nominmax");
  const std::string render = "render " + q(file) + " --width 16 --height 16 -o " + out("x.png");
  auto r = specula(render);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: mesh 0 primitive 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("§3.7.2.1"), std::string::npos) << r.output;
  std::filesystem::remove(dir / "x.png");
  r = specula(render + " --strict");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nominmax.gltf"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("§3.7.2.1"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  for (const std::string option : {"--camera -1", "--scene -1", "--camera -7", "--scene -2"}) {
    r = specula(render + " " + option);
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.output;
    EXPECT_NE(r.output.find(option.substr(0, option.find(' '))), std::string::npos) << option << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png")) << option;
  }
}

}  // namespace
}  // namespace specula

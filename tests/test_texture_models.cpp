// The textured glTF sample models (SPECULA_MODELS_DIR; skipped when absent): what each model's
// README says must be seen, at specific pixels, and every model against the double reference
// renderer with the same texture sampling (tests/support/reference_texturing.h), and --cosn auto
// against exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "renderer/cosn_choice.h"
#include "renderer/rgba8_image.h"
#include "renderer/scene_shader.h"
#include "scene/gltf_import.h"
#include "tests/support/paths.h"
#include "tests/support/reference_renderer.h"

namespace specula {
namespace {

const char* const kTexturedModels[] = {
    "TextureCoordinateTest", "TextureSettingsTest", "TextureTransformTest", "MultiUVTest",
    "NormalTangentTest",     "BoxTextured",         "Duck",                "Avocado",
    "CesiumMilkTruck"};  // OrientationTest has no textures: test_render_models covers it

Scene load_model(const std::string& name) {
  std::vector<std::string> warnings;
  return import_gltf(test::model_path(name + "/glTF/" + name + ".gltf"), GltfImportOptions{}, warnings);
}

Rgba8Image render(const Scene& scene, int width, int height) {
  FrameOptions o;
  o.width = width;
  o.height = height;
  return render_rgba8(scene, o);
}

struct Rgb {
  int r, g, b;
};
Rgb pixel(const Rgba8Image& image, double fx, double fy) {  // fractions of the image size
  const int x = int(fx * image.width), y = int(fy * image.height);
  const uint8_t* p = &image.pixels[(size_t(y) * image.width + x) * 4];
  return {p[0], p[1], p[2]};
}

// Pixels where the image is clearly red (a failure marker of the Khronos test models).
int red_pixels(const Rgba8Image& image) {
  int n = 0;
  for (size_t i = 0; i < image.pixels.size(); i += 4)
    if (image.pixels[i] > 150 && image.pixels[i + 1] < 90 && image.pixels[i + 2] < 90) ++n;
  return n;
}

TEST(TextureModels, EveryModelLoadsWithTexturesAndNoTextureWarning) {
  SPECULA_REQUIRE_MODELS();
  for (const char* name : kTexturedModels) {
    std::vector<std::string> warnings;
    const Scene scene = import_gltf(test::model_path(std::string(name) + "/glTF/" + name + ".gltf"),
                                    GltfImportOptions{}, warnings);
    EXPECT_FALSE(scene.textures.empty()) << name;
    for (const Texture& t : scene.textures) {
      EXPECT_EQ(t.texels.size(), size_t(t.width) * t.height * 4) << name;
      if (t.sampler.mipmaps) {
        ASSERT_FALSE(t.mip_levels.empty()) << name;
        EXPECT_EQ(t.mip_levels.back().width, 1) << name;
        EXPECT_EQ(t.mip_levels.back().height, 1) << name;
      }
    }
    for (const std::string& w : warnings) EXPECT_EQ(w.find("textures"), std::string::npos) << w;
  }
}

// TextureSettingsTest: every "Test" box looks like its "Sample pass" box, all green: a wrong
// wrap mode or a single-sided polygon shown shows a red X or a red box.
TEST(TextureModels, TextureSettingsTestShowsNoRedFailureMarks) {
  SPECULA_REQUIRE_MODELS();
  const Rgba8Image image = render(load_model("TextureSettingsTest"), 400, 400);
  EXPECT_EQ(red_pixels(image), 0);
  // The clamp rows are solid green boxes (framing camera: the board fills the middle).
  const Rgb clamp_s = pixel(image, 0.525, 0.44);
  EXPECT_GT(clamp_s.g, 120);
  EXPECT_LT(clamp_s.r, 100);
}

// TextureCoordinateTest: the texture's top-left quarter (yellow, "Top Left") is on the quad at
// the top left, and so on: uv (0, 0) is the image's top-left corner.
TEST(TextureModels, TextureCoordinateTestQuartersAreWhereTheirLabelsSay) {
  SPECULA_REQUIRE_MODELS();
  const Rgba8Image image = render(load_model("TextureCoordinateTest"), 400, 400);
  const Rgb top_left = pixel(image, 0.38, 0.35), top_right = pixel(image, 0.70, 0.42);
  const Rgb bottom_left = pixel(image, 0.30, 0.55), bottom_right = pixel(image, 0.65, 0.65);
  EXPECT_GT(top_left.r, 150) << "yellow";
  EXPECT_GT(top_left.g, 150);
  EXPECT_LT(top_left.b, 100);
  EXPECT_GT(top_right.r, 150) << "red";
  EXPECT_LT(top_right.g, 120);
  EXPECT_GT(bottom_left.b, 150) << "blue";
  EXPECT_LT(bottom_left.r, 100);
  EXPECT_GT(bottom_right.g, 150) << "green";
  EXPECT_LT(bottom_right.r, 100);
}

// TextureTransformTest: the top row is green, blue and teal (a yellow image: offset not
// applied); the bottom row's arrows reach their green markers, whose centres are green.
TEST(TextureModels, TextureTransformTestOffsetsRotationAndScaleAreApplied) {
  SPECULA_REQUIRE_MODELS();
  const Rgba8Image image = render(load_model("TextureTransformTest"), 450, 350);
  const Rgb u = pixel(image, 0.28, 0.30), v = pixel(image, 0.48, 0.33), uv = pixel(image, 0.70, 0.36);
  EXPECT_GT(u.g, 120) << "offset u";
  EXPECT_LT(u.r, 100);
  EXPECT_GT(v.b, 120) << "offset v";
  EXPECT_LT(v.g, 100);
  EXPECT_GT(uv.g, 100) << "offset uv";
  EXPECT_GT(uv.b, 100);
  EXPECT_LT(uv.r, 100);
  // The arrows (dark grey) of the rotation, scale and combined quads run through these points
  // only when the transform is applied as specified (rotation counter-clockwise).
  for (const Rgb& c : {pixel(image, 0.29, 0.55), pixel(image, 0.45, 0.53), pixel(image, 0.645, 0.61)}) {
    EXPECT_LT(std::max({c.r, c.g, c.b}), 80);
    EXPECT_GT(c.r, 20);
  }
}

// NormalTangentTest (no TANGENT: tangents generated at load): each normal-mapped cell is lit like
// the real geometry beside it, brighter at the top under the default rig; a flipped green channel
// or a wrong bitangent sign darkens the top instead.
TEST(TextureModels, NormalTangentTestNormalMappedCellsAreLitLikeTheGeometry) {
  SPECULA_REQUIRE_MODELS();
  const Rgba8Image image = render(load_model("NormalTangentTest"), 600, 600);
  auto top_minus_bottom = [&](int cx, int cy) {
    double top = 0, bottom = 0;
    for (int y = -14; y < 14; ++y)
      for (int x = -14; x < 14; ++x) {
        const uint8_t* p = &image.pixels[(size_t(cy + y) * 600 + cx + x) * 4];
        (y < 0 ? top : bottom) += (p[0] + p[1] + p[2]) / (3.0 * 255.0 * 392.0);
      }
    return top - bottom;
  };
  // (geometry cell, normal-mapped cell) centres: the first two rows of the first column and the
  // first row of the second.
  const int cells[][4] = {{148, 123, 197, 125}, {152, 190, 200, 192}, {273, 135, 330, 140}};
  for (const auto& c : cells) {
    const double geometry = top_minus_bottom(c[0], c[1]), mapped = top_minus_bottom(c[2], c[3]);
    EXPECT_GT(geometry, 0.05);
    EXPECT_GT(mapped, 0.05);
    EXPECT_NEAR(mapped, geometry, 0.06);
  }
}

// Duck: a yellow body (its colour lives in the texture; the factor is white).
TEST(TextureModels, DuckIsYellow) {
  SPECULA_REQUIRE_MODELS();
  const Rgba8Image image = render(load_model("Duck"), 200, 200);
  const Rgb body = pixel(image, 0.5, 0.45);
  EXPECT_GT(body.r, 120);
  EXPECT_GT(body.g, 100);
  EXPECT_LT(body.b, body.g / 2);
}

TEST(TextureModels, EveryModelMatchesTheDoubleReference) {
  SPECULA_REQUIRE_MODELS();
  for (const char* name : kTexturedModels) {
    const Scene scene = load_model(name);
    FrameOptions o;
    o.width = 160;
    o.height = 120;
    const Rgba8Image fast = render_rgba8(scene, o);
    const test::ReferenceImage ref = test::reference_render(scene, o);
    // Texel and mip-level boundaries that float and double uv put on different sides differ by
    // more than a level at a few pixels; elsewhere the images agree within one level.
    int beyond_one = 0, worst = 0;
    for (size_t p = 0; p < size_t(o.width) * o.height; ++p) {
      int d = 0;
      for (int c = 0; c < 3; ++c)
        d = std::max(d, std::abs(int(std::lround(ref.srgb[p * 3 + c])) - int(fast.pixels[p * 4 + c])));
      worst = std::max(worst, d);
      if (d > 1) ++beyond_one;
    }
    EXPECT_LE(worst, 32) << name;
    EXPECT_LE(beyond_one, o.width * o.height / 200) << name;
  }
}

// --cosn auto on textured materials (n per pixel from a metallic-roughness texture, the method
// chosen over the texture's range of n): every channel within the tolerance of the exact render,
// plus the one level a rounding near a level boundary can add.
TEST(TextureModels, AutoRendersWithinTheToleranceOfTheExactRender) {
  SPECULA_REQUIRE_MODELS();
  int varying = 0;
  for (const char* name : kTexturedModels) {
    const Scene scene = load_model(name);
    FrameOptions o;
    o.width = 320;
    o.height = 240;
    o.cosn = "exact";
    const Rgba8Image exact = render_rgba8(scene, o);
    o.cosn = "auto";
    o.tolerance = 1.0;
    std::vector<ShininessRange> ranges;
    textured_shininess_ranges(scene, ranges);
    for (const MaterialChoice& c : choose_cosn_methods(scene, o, ranges)) {
      EXPECT_LE(c.bound_levels, o.tolerance) << name << " " << c.material;
      if (c.varying_n) ++varying;
    }
    const Rgba8Image automatic = render_rgba8(scene, o);
    ASSERT_EQ(exact.pixels.size(), automatic.pixels.size());
    int worst = 0;
    for (size_t i = 0; i < exact.pixels.size(); ++i)
      worst = std::max(worst, std::abs(int(exact.pixels[i]) - int(automatic.pixels[i])));
    EXPECT_LE(worst, 2) << name;
  }
  EXPECT_GT(varying, 0) << "no model had a material with n per pixel: the test shows nothing";
}

}  // namespace
}  // namespace specula

// Scenes at the edges of what the renderer takes, built in code and drawn through the public
// Renderer. Each test states its expected outcome; every render is also checked for a NaN or
// infinite pixel (RGBA32F) or, where the test says so, for a clear error value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "raster/srgb.h"
#include "specula/specula.h"

namespace specula {
namespace {

// One material, one point light in front of the camera (at the origin, looking down -Z), no
// meshes yet.
Scene empty_scene() {
  Scene s;
  s.materials.push_back(Material{});
  s.materials[0].kd = glm::vec3(0.6f);
  s.materials[0].ks = glm::vec3(0.3f);
  Light light;
  light.position = {0.0f, 1.0f, 1.0f};
  light.intensity = 4.0f;
  s.lights.push_back(light);
  s.cameras.push_back(Camera{});
  return s;
}

// Adds a mesh of the given triangles (normals facing +Z) and an instance of it.
void add_triangles(Scene& s, const std::vector<glm::vec3>& positions) {
  Mesh m;
  m.positions = positions;
  m.normals.assign(positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
  for (uint32_t i = 0; i < positions.size(); ++i) m.indices.push_back(i);
  s.meshes.push_back(std::move(m));
  s.instances.push_back(Instance{uint32_t(s.meshes.size() - 1), glm::mat4(1.0f)});
}

// A quad filling the view at depth 2, as two triangles.
void add_wall(Scene& s) {
  add_triangles(s, {{-3, -3, -2}, {3, -3, -2}, {3, 3, -2}, {-3, -3, -2}, {3, 3, -2}, {-3, 3, -2}});
}

struct FloatImage {
  Status status;
  std::vector<float> rgba;
  int width = 0, height = 0;
  bool all_finite() const {
    for (float v : rgba)
      if (!std::isfinite(v)) return false;
    return true;
  }
  int pixels_not(const glm::vec4& background) const {
    int n = 0;
    for (size_t p = 0; p < rgba.size(); p += 4)
      n += rgba[p] != background.r || rgba[p + 1] != background.g || rgba[p + 2] != background.b;
    return n;
  }
};

FloatImage render_float(const Scene& scene, RenderOptions options = {}, int width = 64, int height = 48) {
  Renderer renderer(RendererOptions{2, {}});
  FloatImage image;
  image.width = width;
  image.height = height;
  image.rgba.assign(size_t(width) * size_t(height) * 4, std::numeric_limits<float>::quiet_NaN());
  const ImageView view{image.rgba.data(), width, height, size_t(width) * 16, PixelFormat::rgba32f_linear};
  image.status = renderer.render(scene, options, view);
  return image;
}

TEST(ExtremeScenes, AnEmptySceneIsTheBackground) {
  // Expected: no mesh, no instance, no light: every pixel is the background.
  Scene s;
  RenderOptions o;
  o.background = {0.25f, 0.5f, 0.75f, 1.0f};
  const FloatImage image = render_float(s, o);
  ASSERT_TRUE(image.status.ok()) << image.status.error();
  EXPECT_EQ(image.pixels_not(o.background), 0);
  // A mesh without an instance draws nothing either.
  Scene unplaced = empty_scene();
  add_wall(unplaced);
  unplaced.instances.clear();
  const FloatImage nothing = render_float(unplaced, o);
  ASSERT_TRUE(nothing.status.ok()) << nothing.status.error();
  EXPECT_EQ(nothing.pixels_not(o.background), 0);
}

TEST(ExtremeScenes, HugeCoordinatesRenderFiniteOrAreRefused) {
  // Expected: a triangle with vertices at +-1e30 (and one at +-3e38, near FLT_MAX) covering the
  // view is drawn or dropped as invalid, never a NaN pixel and never a crash.
  for (const float big : {1e30f, 3e38f}) {
    Scene s = empty_scene();
    add_triangles(s, {{-big, -big, -2}, {big, -big, -2}, {0, big, -2}});
    add_triangles(s, {{-1, -1, -big}, {1, -1, -big}, {0, 1, -2}});
    add_triangles(s, {{-big, 0, -2}, {big, 0, -2}, {0, 1, big}});
    const FloatImage image = render_float(s);
    ASSERT_TRUE(image.status.ok()) << big << ": " << image.status.error();
    EXPECT_TRUE(image.all_finite()) << big;
  }
}

TEST(ExtremeScenes, SubnormalCoordinatesDrawNothingAndNoNaN) {
  // Expected: a triangle whose extent is subnormal (1e-40 m) covers no pixel centre; normals of
  // subnormal length shade as the zero-normal guard says: finite.
  Scene s = empty_scene();
  const float tiny = 1e-40f;
  add_triangles(s, {{0, 0, -2}, {tiny, 0, -2}, {0, tiny, -2}});
  add_wall(s);
  s.meshes[1].normals.assign(s.meshes[1].normals.size(), glm::vec3(0.0f, 0.0f, tiny));
  const FloatImage image = render_float(s);
  ASSERT_TRUE(image.status.ok()) << image.status.error();
  EXPECT_TRUE(image.all_finite());
  EXPECT_EQ(image.pixels_not({0, 0, 0, 1}), 64 * 48) << "the wall covers every pixel";
}

TEST(ExtremeScenes, ATriangleCrossingTheEyePlaneIsClippedAtTheNearPlane) {
  // Expected: one vertex behind the eye (z = +5), two in front: the near-plane clip keeps the
  // visible part, which covers pixels, all finite; a triangle wholly behind the eye draws nothing.
  // Double-sided, so that the test does not depend on the clipped winding.
  Scene s = empty_scene();
  s.materials[0].double_sided = true;
  add_triangles(s, {{-1, -1, -3}, {1, -1, -3}, {0, 0.5f, 5}});
  const FloatImage crossing = render_float(s);
  ASSERT_TRUE(crossing.status.ok()) << crossing.status.error();
  EXPECT_TRUE(crossing.all_finite());
  EXPECT_GT(crossing.pixels_not({0, 0, 0, 1}), 0);
  Scene behind = empty_scene();
  add_triangles(behind, {{-1, -1, 3}, {1, -1, 3}, {0, 1, 3}});
  const FloatImage none = render_float(behind);
  ASSERT_TRUE(none.status.ok()) << none.status.error();
  EXPECT_EQ(none.pixels_not({0, 0, 0, 1}), 0);
  // A vertex exactly in the eye plane (w = 0).
  Scene at_eye = empty_scene();
  add_triangles(at_eye, {{-1, -1, -3}, {1, -1, -3}, {0, 0, 0}});
  const FloatImage eye = render_float(at_eye);
  ASSERT_TRUE(eye.status.ok()) << eye.status.error();
  EXPECT_TRUE(eye.all_finite());
}

TEST(ExtremeScenes, SixtyFourLightsSumLikeOneLightOfTheirTotal) {
  // Expected: 64 equal point lights at one place shade like one light of 64x the intensity,
  // within float rounding of the 64-term sum (1e-4 relative), and stay finite.
  Scene many = empty_scene();
  add_wall(many);
  Scene one = many;
  const Light light = many.lights[0];
  many.lights.assign(64, light);
  for (Light& l : many.lights) l.intensity = light.intensity / 64.0f;
  const FloatImage a = render_float(many), b = render_float(one);
  ASSERT_TRUE(a.status.ok()) << a.status.error();
  ASSERT_TRUE(b.status.ok()) << b.status.error();
  ASSERT_TRUE(a.all_finite());
  float worst = 0.0f;
  for (size_t i = 0; i < a.rgba.size(); ++i)
    worst = std::max(worst, std::abs(a.rgba[i] - b.rgba[i]) / std::max(1e-3f, std::abs(b.rgba[i])));
  EXPECT_LT(worst, 1e-4f);
}

TEST(ExtremeScenes, ExponentsZeroAndTenThousandAreFiniteAndBeyondIsAnError) {
  // Expected: n = 0 makes cos^n 1 wherever N.H > 0 (the brightest highlight), n = 10000 a
  // pinpoint one; both finite and n = 0 at least as bright everywhere. n = 10001 is an error.
  Scene s = empty_scene();
  add_wall(s);
  RenderOptions o;
  o.shininess = 0.0f;
  const FloatImage flat = render_float(s, o);
  o.shininess = 10000.0f;
  const FloatImage sharp = render_float(s, o);
  ASSERT_TRUE(flat.status.ok()) << flat.status.error();
  ASSERT_TRUE(sharp.status.ok()) << sharp.status.error();
  EXPECT_TRUE(flat.all_finite());
  EXPECT_TRUE(sharp.all_finite());
  for (size_t i = 0; i < flat.rgba.size(); i += 4) ASSERT_GE(flat.rgba[i], sharp.rgba[i]) << i / 4;
  o.shininess = 10001.0f;
  const FloatImage refused = render_float(s, o);
  EXPECT_FALSE(refused.status.ok());
  EXPECT_NE(refused.status.error().find("shininess"), std::string::npos) << refused.status.error();
}

TEST(ExtremeScenes, SizesPastTheLimitsAreClearErrors) {
  // Expected: an error value naming the bad quantity, and the caller's pixels untouched.
  Scene s = empty_scene();
  add_wall(s);
  Renderer renderer(RendererOptions{1, {}});
  std::vector<uint8_t> pixels(16, 0xAB);
  // {width, height, ssaa, the words the error must contain}: sizes of the whole image
  // (the viewport), drawn into a 1 x 1 view; then sizes of the view itself.
  struct Case {
    int width, height, ssaa;
    const char* words;
  };
  for (const Case& c : {Case{16385, 1, 1, "16384"}, Case{1, 16385, 1, "16384"}, Case{8193, 1, 2, "ssaa"},
                        Case{4097, 1, 4, "ssaa"}, Case{0, 1, 1, "size 0x1"}, Case{1, -1, 1, "size 1x-1"}}) {
    RenderOptions o;
    o.ssaa = c.ssaa;
    const bool whole_image = c.width > 0 && c.height > 0;
    if (whole_image) o.viewport = {c.width, c.height, 0, 0};
    const ImageView view{pixels.data(), whole_image ? 1 : c.width, whole_image ? 1 : c.height, 4,
                         PixelFormat::rgba8_srgb};
    const Status st = renderer.render(s, o, view);
    ASSERT_FALSE(st.ok()) << c.width << "x" << c.height << " ssaa " << c.ssaa;
    EXPECT_NE(st.error().find(c.words), std::string::npos) << st.error();
    EXPECT_EQ(pixels, std::vector<uint8_t>(16, 0xAB));
  }
}

TEST(ExtremeScenes, TenMillionTinyTrianglesRender) {
  // Expected: a 2238 x 2238 vertex grid (10,008,338 triangles of about a hundredth of a pixel)
  // renders at 256 x 256 in seconds, all finite.
  constexpr int kSide = 2238;
  Scene s = empty_scene();
  Mesh m;
  m.positions.reserve(size_t(kSide) * kSide);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x)
      m.positions.push_back({-1.0f + 2.0f * x / (kSide - 1), -1.0f + 2.0f * y / (kSide - 1), -2.0f});
  m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
  m.indices.reserve(size_t(kSide - 1) * (kSide - 1) * 6);
  for (uint32_t y = 0; y + 1 < kSide; ++y)
    for (uint32_t x = 0; x + 1 < kSide; ++x) {
      const uint32_t v = y * kSide + x;
      m.indices.insert(m.indices.end(), {v, v + 1, v + kSide + 1, v, v + kSide + 1, v + kSide});
    }
  ASSERT_GE(m.indices.size() / 3, 10'000'000u);
  s.meshes.push_back(std::move(m));
  s.instances.push_back(Instance{0, glm::mat4(1.0f)});
  Renderer renderer(RendererOptions{2, {}});
  std::vector<float> rgba(256 * 256 * 4);
  FrameReport report;
  const Status st = renderer.render(s, {}, {rgba.data(), 256, 256, 256 * 16, PixelFormat::rgba32f_linear}, &report);
  ASSERT_TRUE(st.ok()) << st.error();
  EXPECT_EQ(report.triangles_in, 2u * (kSide - 1) * (kSide - 1));
  for (float v : rgba) ASSERT_TRUE(std::isfinite(v));
  EXPECT_GT(report.samples_shaded, 0u);
}

TEST(ExtremeScenes, SixteenKImageInStripsEqualsTheEightKSupersampledWhole) {
  // Expected: at 16384 x 16384 (the largest viewport) rendered in strips of 1024 rows, each 2 x 2
  // block of linear pixels, averaged and encoded to 8 bits, equals within one level the pixel of a
  // whole 8192 x 8192 render with ssaa 2, whose samples lie on the same 16384 grid.
  Scene s = empty_scene();
  add_wall(s);
  add_triangles(s, {{-3, -2.5f, -1.5f}, {2.5f, -3, -1.8f}, {0, 3, -1.6f}});  // spans the image
  Renderer renderer(RendererOptions{2, {}});
  constexpr int kBig = 16384, kHalf = 8192, kStrip = 1024;
  std::vector<uint8_t> whole(size_t(kHalf) * kHalf * 4);
  RenderOptions half;
  half.ssaa = 2;
  ASSERT_TRUE(renderer.render(s, half, {whole.data(), kHalf, kHalf, size_t(kHalf) * 4, PixelFormat::rgba8_srgb}).ok());
  std::vector<float> strip(size_t(kBig) * kStrip * 4);
  RenderOptions o;
  o.viewport = {kBig, kBig, 0, 0};
  long off_by_one = 0;
  for (int y0 = 0; y0 < kBig; y0 += kStrip) {
    o.viewport.y = y0;
    const Status st = renderer.render(s, o, {strip.data(), kBig, kStrip, size_t(kBig) * 16, PixelFormat::rgba32f_linear});
    ASSERT_TRUE(st.ok()) << st.error();
    for (int y = 0; y < kStrip; y += 2)
      for (int x = 0; x < kBig; x += 2)
        for (int c = 0; c < 3; ++c) {
          const size_t i = (size_t(y) * kBig + x) * 4 + c;
          const float mean = (strip[i] + strip[i + 4] + strip[i + size_t(kBig) * 4] + strip[i + size_t(kBig) * 4 + 4]) / 4.0f;
          ASSERT_TRUE(std::isfinite(mean));
          const int expected = whole[(size_t(y0 + y) / 2 * kHalf + x / 2) * 4 + c];
          const int got = raster::encode_srgb8(mean);
          ASSERT_LE(std::abs(got - expected), 1) << "pixel " << x / 2 << ", " << (y0 + y) / 2 << " channel " << c;
          off_by_one += got != expected;
        }
  }
  EXPECT_LT(off_by_one, long(kHalf) * kHalf / 100) << "levels off by one: rounding of the mean only";
}

}  // namespace
}  // namespace specula

// glTF files through the renderer (raster/pipeline.h): every shared model renders, and the
// features each model exists to test show in the image. Small images (320x240) keep it quick.
// Where a test needs exact pixel counts it uses an orthographic camera with a whole number of
// pixels per world unit, so that the expected coverage follows from the geometry.
#include "renderer/rgba8_image.h"
#include "scene/gltf_import.h"
#include "tests/support/paths.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>

namespace specula {
namespace {

constexpr int kWidth = 320, kHeight = 240;
// A background no lit model produces, to tell covered pixels apart: linear (1, 0, 1).
const glm::vec4 kBackground{1.0f, 0.0f, 1.0f, 1.0f};

Scene load(const std::string& relative, int scene = -1) {
  std::vector<std::string> warnings;
  GltfImportOptions options;
  options.scene = scene;
  return import_gltf(test::model_path(relative), options, warnings);
}

FrameOptions small(int threads = 1, int camera = -1) {
  FrameOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.threads = threads;
  o.camera = camera;
  o.background = kBackground;
  return o;
}

struct FloatImage {
  std::vector<float> rgba;  // 4 per pixel, rows top to bottom
  bool covered(int x, int y) const {
    const float* p = &rgba[(size_t(y) * kWidth + size_t(x)) * 4];
    return !(p[0] == kBackground.r && p[1] == kBackground.g && p[2] == kBackground.b);
  }
  int covered_count() const {
    int n = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) n += covered(x, y);
    return n;
  }
  // Mean of (r + g + b) / 3 over covered pixels.
  double mean_covered_level() const {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        if (covered(x, y)) {
          const float* p = &rgba[(size_t(y) * kWidth + size_t(x)) * 4];
          sum += (p[0] + p[1] + p[2]) / 3.0;
          ++n;
        }
    return n ? sum / n : 0.0;
  }
};

FloatImage render_float(const Scene& scene, const FrameOptions& options) {
  FloatImage img;
  img.rgba.assign(size_t(options.width) * size_t(options.height) * 4, -1.0f);
  raster::Target target;
  target.format = raster::Target::Format::rgba32f_linear;
  target.pixels = img.rgba.data();
  target.row_stride_bytes = size_t(options.width) * 4 * sizeof(float);
  render_scene(scene, options, target);
  return img;
}

// An orthographic camera at (cx, cy, 10) looking down -Z, 50 pixels per world unit at 320x240.
Camera ortho_camera(float cx, float cy, float pixels_per_unit = 50.0f) {
  Camera c;
  c.type = Camera::Type::orthographic;
  c.xmag = 0.5f * kWidth / pixels_per_unit;
  c.ymag = 0.5f * kHeight / pixels_per_unit;
  c.znear = 0.5f;
  c.zfar = 100.0f;
  c.world = glm::translate(glm::mat4(1.0f), glm::vec3(cx, cy, 10.0f));
  return c;
}

// Pixel (column, row from the top) whose centre shows world point (x, y) under ortho_camera.
glm::ivec2 pixel_of(float x, float y, float cx, float cy, float pixels_per_unit = 50.0f) {
  return {int(std::floor((x - cx) * pixels_per_unit + 0.5f * kWidth)),
          int(std::floor((cy - y) * pixels_per_unit + 0.5f * kHeight))};
}

TEST(GltfRender, EveryModelRendersDeterministicallyWithoutNan) {
  SPECULA_REQUIRE_MODELS();
  int files = 0;
  for (const std::filesystem::path& file : test::model_files()) {
    ++files;
    SCOPED_TRACE(file.string());
    std::vector<std::string> warnings;
    const Scene scene = import_gltf(file, {}, warnings);
    // The 1M-triangle stress model renders once (2 threads against the 1-thread run of every
    // other model): twice would double the suite's time under the sanitizers for no new case.
    const bool stress = triangle_count(scene) > 500000;
    const FloatImage two = render_float(scene, small(2));
    const FloatImage one = stress ? two : render_float(scene, small(1));
    EXPECT_GT(one.covered_count(), 0);
    for (float v : one.rgba) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);
    EXPECT_EQ(std::memcmp(one.rgba.data(), two.rgba.data(), one.rgba.size() * sizeof(float)), 0)
        << "1 and 2 threads differ";
  }
  EXPECT_GE(files, 25);
}

TEST(GltfRender, SimpleMeshesDrawsTwoEqualTriangles) {
  SPECULA_REQUIRE_MODELS();
  Scene both = load("SimpleMeshes/glTF/SimpleMeshes.gltf");
  both.cameras = {ortho_camera(1.0f, 0.5f)};
  Scene first = both;
  first.instances.resize(1);
  const int one = render_float(first, small()).covered_count();
  const int two = render_float(both, small()).covered_count();
  // Each right triangle with legs of 50 pixels covers about 50 * 50 / 2 pixels; the second is
  // the first moved by exactly 50 pixels, and they touch in one point only.
  EXPECT_NEAR(one, 1250, 60);
  EXPECT_EQ(two, 2 * one);
}

TEST(GltfRender, MultipleScenesRendersTheSceneAskedFor) {
  SPECULA_REQUIRE_MODELS();
  // Scene 0 is a triangle, scene 1 (the file's default) the unit square, both in [0,1]^2.
  Scene triangle = load("MultipleScenes/glTF/MultipleScenes.gltf", 0);
  Scene square = load("MultipleScenes/glTF/MultipleScenes.gltf");
  triangle.cameras = square.cameras = {ortho_camera(0.5f, 0.5f, 100.0f)};
  const int t = render_float(triangle, small()).covered_count();
  const int s = render_float(square, small()).covered_count();
  EXPECT_EQ(s, 100 * 100);  // the square's edges fall on pixel boundaries
  EXPECT_NEAR(t, 5000, 110);
}

TEST(GltfRender, SimpleSparseAccessorShowsTheDisplacedVertices) {
  SPECULA_REQUIRE_MODELS();
  Scene s = load("SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf");
  s.cameras = {ortho_camera(3.0f, 2.0f)};
  const FloatImage img = render_float(s, small());
  // The sparse values lift vertices 8, 10, 12 to y = 2, 3, 4: the peaks at x = 3 and 5 reach
  // above y = 2.5 and 3.5; between the peaks (x = 2) nothing rises above y = 2.
  const auto covered = [&](float x, float y) {
    const glm::ivec2 p = pixel_of(x, y, 3.0f, 2.0f);
    return img.covered(p.x, p.y);
  };
  EXPECT_TRUE(covered(3.1f, 2.5f));
  EXPECT_TRUE(covered(5.05f, 3.5f));
  EXPECT_TRUE(covered(1.02f, 1.8f));
  EXPECT_FALSE(covered(2.0f, 2.5f));
  EXPECT_FALSE(covered(4.0f, 2.0f));
  EXPECT_TRUE(covered(2.05f, 0.5f));  // the undisplaced strip
}

TEST(GltfRender, BoxInterleavedEqualsBoxPixelForPixel) {
  SPECULA_REQUIRE_MODELS();
  const Scene box = load("Box/glTF/Box.gltf");
  Scene interleaved = load("BoxInterleaved/glTF/BoxInterleaved.gltf");
  // The files differ in one more place: BoxInterleaved's material omits metallicFactor (so it
  // is metallic 1 by the spec) where Box says 0. Compare the geometry under Box's material.
  ASSERT_EQ(interleaved.materials.size(), 1u);
  EXPECT_NE(interleaved.materials[0].kd, box.materials[0].kd);
  interleaved.materials = box.materials;
  const Rgba8Image a = render_rgba8(box, small());
  const Rgba8Image b = render_rgba8(interleaved, small());
  EXPECT_EQ(a.pixels, b.pixels);
  const Rgba8Image c = render_rgba8(load("Box/glTF-Binary/Box.glb"), small());
  EXPECT_EQ(a.pixels, c.pixels);
}

TEST(GltfRender, CamerasRendersFromEachOfItsCameras) {
  SPECULA_REQUIRE_MODELS();
  const Scene s = load("Cameras/glTF/Cameras.gltf");
  ASSERT_EQ(s.cameras.size(), 2u);
  const FloatImage perspective = render_float(s, small(1, 0));
  const FloatImage orthographic = render_float(s, small(1, 1));
  EXPECT_GT(perspective.covered_count(), 0);
  EXPECT_GT(orthographic.covered_count(), 0);
  EXPECT_NE(perspective.rgba, orthographic.rgba);
}

TEST(GltfRender, LightsPunctualLampIsLitByItsOwnLightsWithoutClipping) {
  SPECULA_REQUIRE_MODELS();
  const Scene lit = load("LightsPunctualLamp/glTF/LightsPunctualLamp.gltf");
  ASSERT_EQ(lit.lights.size(), 5u);
  Scene dark = lit;
  dark.lights.clear();  // ambient and emission only
  const FloatImage with = render_float(lit, small());
  const FloatImage without = render_float(dark, small());
  EXPECT_EQ(with.covered_count(), without.covered_count());
  EXPECT_GT(with.mean_covered_level(), 2.0 * without.mean_covered_level());
  // The exposure keeps most of the lamp below white.
  int white = 0;
  for (size_t i = 0; i < with.rgba.size(); i += 4)
    white += with.rgba[i] >= 1.0f && with.rgba[i + 1] >= 1.0f && with.rgba[i + 2] >= 1.0f;
  EXPECT_LT(white, with.covered_count() / 10);
}

TEST(GltfRender, TwoSidedPlaneShowsItsBackFaceLitThroughTheFlippedNormal) {
  SPECULA_REQUIRE_MODELS();
  Scene s = load("TwoSidedPlane/glTF/TwoSidedPlane.gltf");
  ASSERT_TRUE(s.materials.at(0).double_sided);
  // The plane lies in y = 0. Look at it from below, lit by one light from below or from above.
  Camera below;
  below.world = glm::inverse(glm::lookAt(glm::vec3(0.3f, -3.0f, 0.2f), glm::vec3(0.0f), glm::vec3(0, 0, 1)));
  below.yfov = 1.0f;
  s.cameras = {below};
  Light light;
  light.type = LightType::directional;
  light.intensity = 1.0f;
  s.exposure = 1.0f;
  light.direction = {0, 1, 0};  // travels up: shines on the lower face
  s.lights = {light};
  const FloatImage from_below = render_float(s, small());
  light.direction = {0, -1, 0};
  s.lights = {light};
  const FloatImage from_above = render_float(s, small());
  EXPECT_GT(from_below.covered_count(), 1000);
  EXPECT_EQ(from_below.covered_count(), from_above.covered_count());
  EXPECT_GT(from_below.mean_covered_level(), 2.0 * from_above.mean_covered_level());
  // Single-sided, the same view culls the plane entirely.
  s.materials.at(0).double_sided = false;
  EXPECT_EQ(render_float(s, small()).covered_count(), 0);
}

// Mirrors a scene in x: instances, lights and cameras (each camera keeps a proper rotation:
// its position and forward vector are mirrored, not its handedness).
Scene mirrored_in_x(Scene s) {
  const glm::mat4 m = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
  for (Instance& inst : s.instances) inst.world = m * inst.world;
  for (Light& l : s.lights) {
    l.position.x = -l.position.x;
    l.direction.x = -l.direction.x;
  }
  return s;
}

TEST(GltfRender, NegativeScaleTestMirroredIsTheMirrorImage) {
  SPECULA_REQUIRE_MODELS();
  // A camera on the symmetry plane x = 0, looking down -Z: mirroring the world in x mirrors the
  // image left to right. Every instance's determinant changes sign, so if the pipeline ignored
  // it, the mirrored render would cull the wrong faces.
  for (const char* file : {"NegativeScaleTest/glTF/NegativeScaleTest.gltf", "Box/glTF/Box.gltf"}) {
    SCOPED_TRACE(file);
    Scene s = load(file);
    const Bounds b = world_bounds(s);
    Camera cam;
    cam.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f * (b.min.y + b.max.y),
                                                          b.max.z + 2.5f * (b.max.y - b.min.y)));
    cam.yfov = 0.9f;
    cam.znear = 0.1f;
    s.cameras = {cam};
    Scene m = mirrored_in_x(s);
    const FloatImage a = render_float(s, small());
    const FloatImage mirror = render_float(m, small());
    int differ = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const float* p = &a.rgba[(size_t(y) * kWidth + size_t(x)) * 4];
        const float* q = &mirror.rgba[(size_t(y) * kWidth + size_t(kWidth - 1 - x)) * 4];
        differ += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 0.02f;
      }
    EXPECT_GT(a.covered_count(), 1000);
    // Pixels along edges may differ (the top-left fill rule is not mirror-symmetric).
    EXPECT_LT(differ, a.covered_count() / 50) << differ << " of " << a.covered_count();
  }
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

// BoxVertexColors has COLOR_0 and no material, so it gets glTF's default material (metallic 1):
// kd = 0 and the colour must reach the image through the metal's specular colour. Regression:
// vertex colours used to multiply only kd and ka, and the box rendered plain white.
TEST(GltfRender, VertexColoursShowOnTheDefaultMetallicMaterial) {
  SPECULA_REQUIRE_MODELS();
  const FloatImage img = render_float(load("BoxVertexColors/glTF/BoxVertexColors.gltf"), small());
  int covered = 0, coloured = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!img.covered(x, y)) continue;
      const float* p = &img.rgba[(size_t(y) * kWidth + size_t(x)) * 4];
      const float hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      ++covered;
      coloured += hi > 0.02f && hi - lo > 0.25f * hi;  // clearly not grey
    }
  ASSERT_GT(covered, 1000);
  EXPECT_GT(coloured, covered / 4) << "vertex colours do not show";
}

}  // namespace
}  // namespace specula

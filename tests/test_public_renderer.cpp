// The public Renderer (include/specula/renderer.h) against the internal frame path: same bytes,
// strips of a big image equal to one whole render, no allocation after the first frame, errors as
// values, busy and cancel, the caller's floating-point mode kept.
// The counting operator new (tests/allocation_counter.h) calls malloc; GCC flags the std::free in
// operator delete as a mismatch when it inlines both into std containers, a pairing the standard
// allows.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <functional>
#include <new>
#include <thread>
#include <vector>

#include "renderer/rgba8_image.h"
#include "tests/allocation_counter.h"
#include "tests/support/paths.h"
#include "specula/specula.h"

namespace specula {
namespace {

Scene default_scene() {
  Result<Scene> s = builtin_scene("default");
  EXPECT_TRUE(s.ok()) << s.error();
  return std::move(s).value();
}

std::vector<uint8_t> render_public(Renderer& r, const Scene& scene, const RenderOptions& o,
                                   int width, int height, std::size_t stride_pixels = 0) {
  const std::size_t stride = (stride_pixels ? stride_pixels : width) * 4;
  std::vector<uint8_t> pixels(stride * height, 0xAB);
  const ImageView view{pixels.data(), width, height, stride, PixelFormat::rgba8_srgb};
  const Status s = r.render(scene, o, view);
  EXPECT_TRUE(s.ok()) << s.error();
  return pixels;
}

TEST(PublicRenderer, SameBytesAsTheInternalFramePathForAnyThreadCount) {
  const Scene scene = default_scene();
  FrameOptions internal;
  internal.width = 320, internal.height = 180, internal.cosn = "auto";
  const Rgba8Image expected = render_rgba8(scene, internal);
  for (int threads : {1, 2, 3}) {
    Renderer renderer(RendererOptions{threads, {}});
    ASSERT_TRUE(renderer.status().ok()) << renderer.status().error();
    EXPECT_EQ(renderer.threads(), threads);
    EXPECT_EQ(render_public(renderer, scene, {}, 320, 180), expected.pixels) << threads;
  }
}

TEST(PublicRenderer, PaddedRowsAreWrittenAndThePaddingIsLeftAlone) {
  const Scene scene = default_scene();
  Renderer renderer(RendererOptions{2, {}});
  const std::vector<uint8_t> tight = render_public(renderer, scene, {}, 200, 100);
  const std::vector<uint8_t> padded = render_public(renderer, scene, {}, 200, 100, 203);
  for (int y = 0; y < 100; ++y) {
    EXPECT_EQ(0, std::memcmp(&tight[y * 200 * 4], &padded[y * 203 * 4], 200 * 4)) << y;
    for (int x = 200 * 4; x < 203 * 4; ++x) ASSERT_EQ(padded[y * 203 * 4 + x], 0xAB) << y;
  }
}

// A big image drawn in strips (rows not aligned to tiles, a column window too) gives the bytes
// of one whole render.
TEST(PublicRenderer, StripsOfAnImageEqualTheWholeRender) {
  const Scene scene = default_scene();
  Renderer renderer;
  constexpr int kSize = 8192;
  const std::vector<uint8_t> whole = render_public(renderer, scene, {}, kSize, kSize);
  RenderOptions o;
  o.viewport = {kSize, kSize, 0, 0};
  constexpr int kStrip = 1000;  // not a multiple of the 64-row tiles
  std::vector<uint8_t> strip;
  for (int y = 0; y < kSize; y += kStrip) {
    const int rows = std::min(kStrip, kSize - y);
    o.viewport.y = y;
    strip = render_public(renderer, scene, o, kSize, rows);
    ASSERT_EQ(0, std::memcmp(strip.data(), &whole[static_cast<std::size_t>(y) * kSize * 4],
                             strip.size())) << "strip at row " << y;
  }
  o.viewport = {kSize, kSize, 3001, 4093};
  const std::vector<uint8_t> window = render_public(renderer, scene, o, 777, 555);
  for (int y = 0; y < 555; ++y)
    ASSERT_EQ(0, std::memcmp(&window[y * 777 * 4],
                             &whole[(static_cast<std::size_t>(4093 + y) * kSize + 3001) * 4],
                             777 * 4)) << "window row " << y;
}

// Two views of one scene topology, each drawn once: drawing either again, with other light and
// material values, allocates nothing (the frame's memory grew to the larger view's needs).
TEST(PublicRenderer, NoHeapAllocationOnceTheFrameMemoryHasGrown) {
  Scene scene = default_scene();
  Renderer renderer(RendererOptions{2, {}});
  std::vector<uint8_t> pixels(640 * 360 * 4);
  const ImageView view{pixels.data(), 640, 360, 640 * 4, PixelFormat::rgba8_srgb};
  RenderOptions o;
  FrameReport report;
  const auto move_things = [&](float d) {
    scene.cameras[0].world[3] += glm::vec4(d, 0.0f, 0.0f, 0.0f);
    scene.instances[1].world[3] += glm::vec4(0.0f, d, 0.0f, 0.0f);
  };
  ASSERT_TRUE(renderer.render(scene, o, view, &report).ok());
  move_things(0.1f);
  ASSERT_TRUE(renderer.render(scene, o, view, &report).ok());
  move_things(-0.1f);
  scene.lights[0].intensity *= 1.5f;
  scene.materials[2].kd *= 0.5f;
  g_allocations = 0;
  g_counting = true;
  Status s = renderer.render(scene, o, view, &report);
  move_things(0.1f);
  if (s.ok()) s = renderer.render(scene, o, view, &report);
  g_counting = false;
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(report.materials.size(), scene.materials.size());
  EXPECT_GT(report.samples_shaded, 0u);
}

TEST(PublicRenderer, TwoRenderersOnTwoThreadsShareOneScene) {
  const Scene scene = default_scene();
  Renderer first(RendererOptions{1, {}}), second(RendererOptions{2, {}});
  const std::vector<uint8_t> expected = render_public(first, scene, {}, 320, 180);
  std::vector<uint8_t> a, b;
  std::thread ta([&] { for (int i = 0; i < 3; ++i) a = render_public(first, scene, {}, 320, 180); });
  std::thread tb([&] { for (int i = 0; i < 3; ++i) b = render_public(second, scene, {}, 320, 180); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, expected);
  EXPECT_EQ(b, expected);
}

// The depth view: reversed-Z of the nearest sample, 0 where nothing is drawn; a strip's depth
// equals the whole render's rows.
TEST(PublicRenderer, DepthViewHoldsTheNearestSamplesReversedZ) {
  Scene scene;
  Mesh quad;  // a square at z = 0 facing +z, covering the left half of the view
  quad.positions = {{-1, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-1, 1, 0}};
  quad.normals.assign(4, {0, 0, 1});
  quad.indices = {0, 1, 2, 0, 2, 3};
  scene.meshes.push_back(quad);
  scene.materials.emplace_back();
  scene.instances.push_back({0, glm::mat4(1.0f)});
  Camera cam;  // orthographic from z = 2: depth (w - z) / (2w) of z_eye = -2 with near 1, far 5
  cam.type = Camera::Type::orthographic;
  cam.world[3] = glm::vec4(0, 0, 2, 1);
  cam.znear = 1.0f, cam.zfar = 5.0f;
  scene.cameras.push_back(cam);
  Renderer renderer(RendererOptions{1, {}});
  constexpr int kW = 64, kH = 48;
  std::vector<uint8_t> pixels(kW * kH * 4);
  std::vector<float> depth(kW * kH, -1.0f);
  const ImageView view{pixels.data(), kW, kH, kW * 4, PixelFormat::rgba8_srgb};
  const DepthView depth_view{depth.data(), kW, kH, kW * sizeof(float)};
  RenderOptions o;
  ASSERT_TRUE(renderer.render(scene, o, view, nullptr, &depth_view).ok());
  // glm::ortho maps z_eye = -2 to z_ndc = (2 * 2 - (5 + 1)) / (5 - 1) = -0.5, so depth 0.75.
  EXPECT_NEAR(depth[(kH / 2) * kW + kW / 4], 0.75f, 1e-6f);
  EXPECT_EQ(depth[(kH / 2) * kW + 3 * kW / 4], 0.0f);  // nothing drawn
  o.viewport = {kW, kH, 5, 7};
  std::vector<float> part(20 * 30, -1.0f);
  std::vector<uint8_t> part_pixels(20 * 30 * 4);
  const ImageView part_view{part_pixels.data(), 20, 30, 20 * 4, PixelFormat::rgba8_srgb};
  const DepthView part_depth{part.data(), 20, 30, 20 * sizeof(float)};
  ASSERT_TRUE(renderer.render(scene, o, part_view, nullptr, &part_depth).ok());
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 20; ++x) ASSERT_EQ(part[y * 20 + x], depth[(y + 7) * kW + x + 5]) << x << "," << y;
  const DepthView wrong{depth.data(), kW - 1, kH, kW * sizeof(float)};
  o.viewport = {};
  EXPECT_NE(renderer.render(scene, o, view, nullptr, &wrong).error().find("depth view"),
            std::string::npos);
}

TEST(PublicRenderer, BadArgumentsAreErrorValuesAndTheViewIsUntouched) {
  const Scene scene = default_scene();
  Renderer renderer(RendererOptions{1, {}});
  std::vector<uint8_t> pixels(64 * 64 * 4, 0xAB);
  const ImageView view{pixels.data(), 64, 64, 64 * 4, PixelFormat::rgba8_srgb};
  const auto error_of = [&](const RenderOptions& o, const ImageView& v) {
    const Status s = renderer.render(scene, o, v);
    EXPECT_FALSE(s.ok());
    return s.error();
  };
  RenderOptions o;
  o.cosn = "no-such-method";
  EXPECT_NE(error_of(o, view).find("unknown cos^n method 'no-such-method'"), std::string::npos);
  o = {};
  o.ssaa = 3;
  EXPECT_NE(error_of(o, view).find("ssaa 3"), std::string::npos);
  o = {};
  o.camera = 7;
  EXPECT_NE(error_of(o, view).find("camera 7 does not exist"), std::string::npos);
  o = {};
  o.material_cosn = {{99, "exact"}};
  EXPECT_NE(error_of(o, view).find("material 99"), std::string::npos);
  o = {};
  o.viewport = {100, 100, 50, 50};
  EXPECT_NE(error_of(o, view).find("do not fit"), std::string::npos);
  ImageView bad = view;
  bad.row_stride_bytes = 10;
  EXPECT_NE(error_of({}, bad).find("row stride 10"), std::string::npos);
  bad = view;
  bad.pixels = nullptr;
  EXPECT_NE(error_of({}, bad).find("null"), std::string::npos);
  for (uint8_t b : pixels) ASSERT_EQ(b, 0xAB);

  Scene broken = scene;
  broken.instances[0].mesh = 1000;
  const Status s = renderer.render(broken, {}, view);
  EXPECT_NE(s.error().find("mesh 1000"), std::string::npos) << s.error();
  EXPECT_FALSE(Renderer(RendererOptions{-1, {}}).status().ok());
  EXPECT_FALSE(builtin_scene("sphere:0").ok());
  EXPECT_FALSE(load_gltf("no/such/file.gltf").ok());
  EXPECT_NE(load_gltf("no/such/file.gltf").error().find("no/such/file.gltf"), std::string::npos);
}

// An executor that holds its tasks until released: render() is then inside the frame.
struct HeldExecutor {
  std::vector<std::function<void()>> tasks;
  std::function<void()> on_submit;
  Executor executor() {
    return Executor{2, [this](std::function<void()> task) {
                      if (on_submit) on_submit();
                      task();
                    }};
  }
};

TEST(PublicRenderer, ASecondRenderOnABusyRendererIsAnErrorValue) {
  const Scene scene = default_scene();
  HeldExecutor held;
  Renderer renderer(RendererOptions{0, held.executor()});
  std::vector<uint8_t> a(64 * 64 * 4), b(64 * 64 * 4, 0xAB);
  const ImageView va{a.data(), 64, 64, 64 * 4, PixelFormat::rgba8_srgb};
  const ImageView vb{b.data(), 64, 64, 64 * 4, PixelFormat::rgba8_srgb};
  std::string inner;
  held.on_submit = [&] { inner = renderer.render(scene, {}, vb).error(); };
  EXPECT_TRUE(renderer.render(scene, {}, va).ok());
  EXPECT_NE(inner.find("busy"), std::string::npos) << inner;
  for (uint8_t x : b) ASSERT_EQ(x, 0xAB);
  held.on_submit = nullptr;
  EXPECT_TRUE(renderer.render(scene, {}, vb).ok());  // free again
  EXPECT_EQ(a, b);
}

TEST(PublicRenderer, CancelFromInsideTheFrameStopsIt) {
  const Scene scene = default_scene();
  HeldExecutor held;
  Renderer renderer(RendererOptions{0, held.executor()});
  held.on_submit = [&] { renderer.cancel(); };
  std::vector<uint8_t> pixels(256 * 256 * 4);
  const ImageView view{pixels.data(), 256, 256, 256 * 4, PixelFormat::rgba8_srgb};
  EXPECT_EQ(renderer.render(scene, {}, view).error(), "cancelled");
  held.on_submit = nullptr;
  EXPECT_TRUE(renderer.render(scene, {}, view).ok());  // the next frame is not cancelled
}

TEST(PublicRenderer, CancelFromAnotherThreadStopsABigFrame) {
  const Scene scene = default_scene();
  Renderer renderer(RendererOptions{1, {}});
  constexpr int kSize = 4096;
  std::vector<uint8_t> pixels(static_cast<std::size_t>(kSize) * kSize * 4);
  const ImageView view{pixels.data(), kSize, kSize, kSize * 4, PixelFormat::rgba8_srgb};
  std::atomic<bool> done{false};
  Status result;
  std::thread render([&] {
    result = renderer.render(scene, {}, view);
    done = true;
  });
  // cancel() acts only on a frame in progress: keep asking until the frame has returned.
  while (!done) {
    renderer.cancel();
    std::this_thread::yield();
  }
  render.join();
  EXPECT_EQ(result.error(), "cancelled");
}

TEST(PublicRenderer, TheCallersFloatingPointModeIsRestored) {
  const Scene scene = default_scene();
  Renderer renderer(RendererOptions{2, {}});
  std::vector<uint8_t> pixels(64 * 64 * 4);
  const ImageView view{pixels.data(), 64, 64, 64 * 4, PixelFormat::rgba8_srgb};
  ASSERT_TRUE(renderer.render(scene, {}, view).ok());
  volatile float tiny = 1e-38f;
  const float subnormal = tiny * 1e-3f;  // 0 under flush-to-zero
  EXPECT_GT(subnormal, 0.0f);
}

TEST(PublicRenderer, AnEdgePixelUnderSupersamplingMixesCoverageAndBackground) {
  // One white, unlit-by-specular square covering the left half of a 4x4 image's column 1: with a
  // transparent black background, colour and alpha are the covered fraction (premultiplied).
  Scene scene;
  Mesh quad;
  quad.positions = {{-1, -1, 0}, {0.25f, -1, 0}, {0.25f, 1, 0}, {-1, 1, 0}};
  quad.normals.assign(4, {0, 0, 1});
  quad.indices = {0, 1, 2, 0, 2, 3};
  scene.meshes.push_back(quad);
  Material emissive;
  emissive.ka = emissive.kd = emissive.ks = glm::vec3(0.0f);
  emissive.emissive = glm::vec3(1.0f);
  scene.materials.push_back(emissive);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  Camera cam;
  cam.type = Camera::Type::orthographic;
  cam.world[3] = glm::vec4(0, 0, 1, 1);
  cam.xmag = cam.ymag = 1.0f;
  cam.znear = 0.1f, cam.zfar = 10.0f;
  scene.cameras.push_back(cam);
  Renderer renderer(RendererOptions{1, {}});
  RenderOptions o;
  o.ssaa = 2;
  o.background = glm::vec4(0.0f);
  std::vector<float> pixels(4 * 4 * 4);
  const ImageView view{pixels.data(), 4, 4, 4 * 16, PixelFormat::rgba32f_linear};
  ASSERT_TRUE(renderer.render(scene, o, view).ok());
  // x = 0.25 in NDC is pixel 2.5 of 4: pixel 2 has its left sample column covered (half).
  const float* p = &pixels[(1 * 4 + 2) * 4];
  EXPECT_FLOAT_EQ(p[3], 0.5f);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(p[c], 0.5f);
  EXPECT_FLOAT_EQ(pixels[(1 * 4 + 1) * 4 + 3], 1.0f);
  EXPECT_FLOAT_EQ(pixels[(1 * 4 + 3) * 4 + 3], 0.0f);
}

std::vector<std::byte> file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> bytes(chars.size());
  std::memcpy(bytes.data(), chars.data(), chars.size());
  return bytes;
}

// A .glb and a .gltf with an external buffer, loaded from memory, render the bytes of the same
// files loaded from disk; a broken buffer is an error value that carries the given name.
TEST(PublicScene, LoadingFromMemoryEqualsLoadingTheFile) {
  SPECULA_REQUIRE_MODELS();
  Renderer renderer(RendererOptions{2, {}});
  for (const char* model : {"Duck/glTF-Binary/Duck.glb", "Duck/glTF/Duck.gltf"}) {
    const std::filesystem::path path = test::model_path(model);
    const Result<LoadedScene> from_file = load_gltf(path);
    ASSERT_TRUE(from_file.ok()) << from_file.error();
    const std::vector<std::byte> bytes = file_bytes(path);
    const Result<LoadedScene> from_memory = load_gltf(bytes, "duck-in-memory", path.parent_path());
    ASSERT_TRUE(from_memory.ok()) << from_memory.error();
    EXPECT_EQ(from_memory->warnings, from_file->warnings);
    EXPECT_EQ(render_public(renderer, from_memory->scene, {}, 160, 120),
              render_public(renderer, from_file->scene, {}, 160, 120)) << model;
  }
  const std::vector<std::byte> glb = file_bytes(test::model_path("Duck/glTF-Binary/Duck.glb"));
  const std::span<const std::byte> truncated(glb.data(), glb.size() / 2);
  const Result<LoadedScene> broken = load_gltf(truncated, "half-a-duck.glb");
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error().rfind("half-a-duck.glb: ", 0), 0u) << broken.error();
}

TEST(PublicVersion, MacrosMatchTheLibrary) {
  EXPECT_STREQ(version(), SPECULA_VERSION_STRING);
  EXPECT_EQ(SPECULA_VERSION, SPECULA_VERSION_MAJOR * 10000 + SPECULA_VERSION_MINOR * 100 +
                                 SPECULA_VERSION_PATCH);
}

}  // namespace
}  // namespace specula

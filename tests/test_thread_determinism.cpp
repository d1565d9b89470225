// The bytes of a frame do not depend on the thread count (docs/design.md "Determinism"): the
// vertex pass, triangle setup and binning are split over the renderer's threads, and every tile
// must still see its triangles in submission order. Scenes where order shows: coplanar
// triangles drawn over each other at equal depth (the later one wins the >= test), triangles that
// pierce each other, a run of triangles that cross the near plane (clipping adds pieces, more
// than a setup thread's run has slots for, which sends the frame back to one thread), and the
// 1M-triangle sphere.
#include <gtest/gtest.h>

#include <sched.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "specula/renderer.h"
#include "specula/scene.h"

namespace specula {
namespace {

std::vector<unsigned char> render_with(const Scene& scene, int threads, int width, int height,
                                       int ssaa = 1) {
  RendererOptions ro;
  ro.threads = threads;
  Renderer renderer(ro);
  EXPECT_TRUE(renderer.status()) << renderer.status().error();
  RenderOptions o;
  o.ssaa = ssaa;
  std::vector<unsigned char> rgba(static_cast<size_t>(width) * height * 4);
  const ImageView view{rgba.data(), width, height, static_cast<size_t>(width) * 4,
                       PixelFormat::rgba8_srgb};
  FrameReport report;
  for (int frame = 0; frame < 2; ++frame) {  // the second frame reuses every array
    const Status s = renderer.render(scene, o, view, &report);
    EXPECT_TRUE(s) << s.error();
  }
  EXPECT_GT(report.triangles_rasterized, 0u);
  return rgba;
}

void expect_same_for_any_thread_count(const Scene& scene, int width, int height, int ssaa = 1) {
  const std::vector<unsigned char> one = render_with(scene, 1, width, height, ssaa);
  for (const int threads : {2, 3, 8}) {
    const std::vector<unsigned char> many = render_with(scene, threads, width, height, ssaa);
    ASSERT_EQ(one.size(), many.size());
    size_t differing = 0;
    for (size_t i = 0; i < one.size(); ++i) differing += one[i] != many[i];
    EXPECT_EQ(differing, 0u) << threads << " threads";
  }
}

Material material(glm::vec3 kd, bool double_sided) {
  Material m;
  m.kd = kd;
  m.ks = glm::vec3(0.5f);
  m.shininess = 64.0f;
  m.double_sided = double_sided;
  return m;
}

// `count` triangles with random vertices in [-1, 1]^2 x [z0, z1], and every other one repeated
// in place with the next material (the same plane: equal depths, so the later one must win).
Mesh random_triangles(std::mt19937& rng, int count, float z0, float z1, uint32_t mat) {
  std::uniform_real_distribution<float> xy(-1.0f, 1.0f), z(z0, z1), size(0.02f, 0.3f);
  Mesh m;
  m.material = mat;
  for (int t = 0; t < count; ++t) {
    const glm::vec3 c(xy(rng), xy(rng), z(rng));
    const float s = size(rng);
    glm::vec3 p[3];
    for (glm::vec3& v : p) v = c + glm::vec3(s * xy(rng), s * xy(rng), 0.3f * s * xy(rng));
    const glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    for (const glm::vec3& v : p) {
      m.indices.push_back(static_cast<uint32_t>(m.positions.size()));
      m.positions.push_back(v);
      m.normals.push_back(n);
    }
  }
  return m;
}

Scene overlapping_scene() {
  Scene scene;
  scene.materials = {material({0.8f, 0.2f, 0.2f}, false), material({0.2f, 0.8f, 0.2f}, true),
                     material({0.2f, 0.2f, 0.8f}, true)};
  std::mt19937 rng(22);
  // Two meshes over the same ground: the second draws the very same triangles after the first
  // (coplanar, equal depth) with another material; the third pierces them.
  const Mesh a = random_triangles(rng, 30000, -0.2f, 0.2f, 0);
  Mesh b = a;
  b.material = 1;
  std::mt19937 rng2(7);
  const Mesh c = random_triangles(rng2, 30000, -0.3f, 0.3f, 2);
  scene.meshes = {a, b, c};
  for (uint32_t m = 0; m < 3; ++m) scene.instances.push_back({m, glm::mat4(1.0f)});
  Light l;
  l.type = LightType::directional;
  l.direction = glm::normalize(glm::vec3(-0.3f, -0.5f, -1.0f));
  l.intensity = 2.0f;
  scene.lights = {l};
  Camera cam;
  cam.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 3.0f));
  cam.znear = 0.1f;
  cam.zfar = 100.0f;
  scene.cameras = {cam};
  return scene;
}

TEST(ThreadDeterminism, OverlappingAndIntersectingTrianglesGiveTheSameBytes) {
  const Scene scene = overlapping_scene();
  expect_same_for_any_thread_count(scene, 320, 200);
  expect_same_for_any_thread_count(scene, 160, 100, 2);
}

TEST(ThreadDeterminism, TrianglesAcrossTheNearPlaneGiveTheSameBytes) {
  // The camera sits inside the triangle cloud: many triangles cross the near plane and are
  // clipped into several pieces each, none culled (double-sided).
  Scene scene = overlapping_scene();
  for (Material& m : scene.materials) m.double_sided = true;
  scene.cameras[0].world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 0.05f));
  scene.cameras[0].znear = 0.05f;
  expect_same_for_any_thread_count(scene, 320, 200);
}

TEST(ThreadDeterminism, ClippingIntoMorePiecesThanTrianglesGivesTheSameBytes) {
  // Every triangle has two vertices in front of the camera and one behind: near-plane clipping
  // makes a quad of it, two pieces, so every setup thread's run needs twice the slots it has.
  Scene scene = overlapping_scene();
  constexpr int kTriangles = 40000;
  Mesh m;
  m.material = 1;  // double-sided: nothing culled
  for (int i = 0; i < kTriangles; ++i) {
    const float x = -1.0f + 2.0f * static_cast<float>(i) / kTriangles;
    const glm::vec3 p[3] = {{x, -1.0f, -2.0f}, {x + 0.05f, 1.0f, -2.0f}, {x, 0.0f, 4.0f}};
    for (const glm::vec3& v : p) {
      m.indices.push_back(static_cast<uint32_t>(m.positions.size()));
      m.positions.push_back(v);
      m.normals.push_back({0.0f, 0.0f, 1.0f});
    }
  }
  scene.meshes = {m};
  scene.instances = {{0, glm::mat4(1.0f)}};
  scene.cameras[0].world = glm::mat4(1.0f);
  RendererOptions ro;
  ro.threads = 2;
  Renderer renderer(ro);
  std::vector<unsigned char> rgba(320 * 200 * 4);
  FrameReport report;
  ASSERT_TRUE(renderer.render(scene, {}, {rgba.data(), 320, 200, 320 * 4, PixelFormat::rgba8_srgb},
                              &report));
  EXPECT_EQ(report.triangles_clipped, static_cast<uint64_t>(kTriangles));
  EXPECT_GT(report.triangles_rasterized, static_cast<uint64_t>(kTriangles));
  expect_same_for_any_thread_count(scene, 320, 200);
}

TEST(ThreadDeterminism, AnExecutorThatRunsEachTaskInsideSubmitGivesTheSameBytes) {
  // Worker 1's share runs before worker 0's, and each worker index is handed out once.
  const Result<Scene> scene = builtin_scene("default");
  ASSERT_TRUE(scene) << scene.error();
  for (const int size : {64, 320}) {
    const std::vector<unsigned char> one = render_with(*scene, 1, size, size);
    Executor inline_executor{2, [](std::function<void()> task) { task(); }};
    Renderer renderer(RendererOptions{0, inline_executor});
    std::vector<unsigned char> rgba(static_cast<size_t>(size) * size * 4);
    const ImageView view{rgba.data(), size, size, static_cast<size_t>(size) * 4,
                         PixelFormat::rgba8_srgb};
    ASSERT_TRUE(renderer.render(*scene, {}, view));
    EXPECT_EQ(one, rgba) << size;
  }
}

TEST(ThreadDeterminism, TheDefaultThreadCountIsTheCpusTheProcessMayRunOn) {
  cpu_set_t saved;
  ASSERT_EQ(sched_getaffinity(0, sizeof saved, &saved), 0);
  cpu_set_t one;
  CPU_ZERO(&one);
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &saved)) {
      CPU_SET(c, &one);
      break;
    }
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);  // this thread, as `taskset -c C` would
  const int pinned = Renderer().threads();
  ASSERT_EQ(sched_setaffinity(0, sizeof saved, &saved), 0);
  EXPECT_EQ(pinned, 1);
  EXPECT_EQ(Renderer().threads(), CPU_COUNT(&saved));
}

TEST(ThreadDeterminism, TheMillionTriangleSphereGivesTheSameBytes) {
  const Result<Scene> scene = builtin_scene("sphere:1000000:4");
  ASSERT_TRUE(scene) << scene.error();
  expect_same_for_any_thread_count(*scene, 1280, 720);
}

}  // namespace
}  // namespace specula

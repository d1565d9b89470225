// One Renderer drawing many frames, as an embedder's render loop does: the camera orbits (one
// turn every 100 frames), the lights change intensity and colour, the exponent n changes every
// frame, and the size changes every 2,500 frames (three sizes, then the first again). Expected:
// no heap allocation in any frame after the first 100 at a size (a change of size prepares the
// frame anew, which allocates), resident memory at the end within 8 MiB of frame 100, and the
// same open file descriptors and threads at the end as at frame 100.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "specula/specula.h"
#include "tests/allocation_counter.h"

namespace specula {
namespace {

long entries_in(const char* folder) {
  long n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(folder)) ++n;
  return n;
}

// Resident set size in bytes (/proc/self/statm, second field, in pages).
long resident_bytes() {
  long pages_total = 0, pages_resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) pages_resident = 0;
    std::fclose(f);
  }
  return pages_resident * 4096;
}

TEST(LongRun, TenThousandFramesAllocateNothingAndLeakNothing) {
  Result<Scene> loaded = builtin_scene("sphere:400:3");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  Scene scene = std::move(loaded).value();
  ASSERT_FALSE(scene.cameras.empty());
  const glm::mat4 camera0 = scene.cameras[0].world;
  Renderer renderer(RendererOptions{2, {}});
  constexpr int kSizes[3][2] = {{48, 27}, {64, 36}, {40, 40}};
  std::vector<uint8_t> pixels(64 * 40 * 4);
  constexpr int kFrames = 10000, kWarmUp = 100, kFramesPerSize = 2500;
  long allocations = 0, resident_at_warm_up = 0, fds_at_warm_up = 0, threads_at_warm_up = 0;
  for (int frame = 0; frame < kFrames; ++frame) {
    const float t = 6.2831853f * float(frame % 100) / 100.0f;
    scene.cameras[0].world = glm::rotate(glm::mat4(1.0f), t, glm::vec3(0, 1, 0)) * camera0;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
      scene.lights[i].intensity = 1.0f + 0.5f * std::sin(t + float(i));
      scene.lights[i].color = glm::vec3(0.5f + 0.5f * std::cos(t), 1.0f, 0.5f + 0.5f * std::sin(t));
    }
    const int* size = kSizes[frame / kFramesPerSize % 3];
    const ImageView view{pixels.data(), size[0], size[1], size_t(size[0]) * 4, PixelFormat::rgba8_srgb};
    RenderOptions options;
    options.shininess = float(1 + frame % 1000);
    g_allocations = 0;
    g_counting = frame % kFramesPerSize >= kWarmUp;
    const Status s = renderer.render(scene, options, view);
    g_counting = false;
    allocations += g_allocations;
    ASSERT_TRUE(s.ok()) << "frame " << frame << ": " << s.error();
    if (frame == kWarmUp) {
      resident_at_warm_up = resident_bytes();
      fds_at_warm_up = entries_in("/proc/self/fd");
      threads_at_warm_up = entries_in("/proc/self/task");
    }
  }
  EXPECT_EQ(allocations, 0) << "heap allocations after the first " << kWarmUp << " frames at a size";
  const long growth = resident_bytes() - resident_at_warm_up;
  EXPECT_LT(growth, 8l << 20) << "resident memory grew by " << growth << " bytes";
  EXPECT_EQ(entries_in("/proc/self/fd"), fds_at_warm_up);
  EXPECT_EQ(entries_in("/proc/self/task"), threads_at_warm_up);
}

}  // namespace
}  // namespace specula

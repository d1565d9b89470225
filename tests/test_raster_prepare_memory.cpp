// Frame::prepare()'s memory grows with the triangles, not with draws x triangles: the bin entries
// of a frame of many draws are not reallocated (and copied) once per draw. Counted here through
// the global operator new of this test executable.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "raster/frame.h"

namespace {
std::atomic<std::size_t> bytes_allocated{0};
}  // namespace

void* operator new(std::size_t size) {
  bytes_allocated += size;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace specula::test {
namespace {

using raster::DrawInput;
using raster::FrameDesc;

// Bytes operator new gave out during one prepare() of the draws.
std::size_t bytes_to_prepare(const std::vector<DrawInput>& draws) {
  FrameDesc desc;
  desc.width = 512, desc.height = 512;
  raster::Frame frame(desc);
  for (const DrawInput& d : draws) frame.add_draw(d);
  const std::size_t before = bytes_allocated;
  frame.prepare();
  return bytes_allocated - before;
}

TEST(RasterPrepareMemory, ManyDrawsAllocateAboutAsMuchAsOneDrawOfTheSameTriangles) {
  // 20 000 small front-facing triangles spread over the frame, each binned into one or two tiles.
  constexpr int kTriangles = 20000, kDraws = 400;
  auto at = [](double x, double y) {  // a 512 x 512 pixel position, at w = 1
    return glm::vec4(static_cast<float>(x / 256 - 1), static_cast<float>(1 - y / 256), 0.5f, 1.0f);
  };
  std::vector<glm::vec4> positions;
  for (int t = 0; t < kTriangles; ++t) {
    const double x = 4 + (t * 37) % 500, y = 4 + (t * 53) % 500;
    positions.push_back(at(x, y)), positions.push_back(at(x, y + 6)), positions.push_back(at(x + 6, y));
  }
  std::vector<uint32_t> indices(positions.size());
  for (std::size_t k = 0; k < indices.size(); ++k) indices[k] = static_cast<uint32_t>(k);
  DrawInput all;
  all.positions = positions, all.indices = indices, all.cull = raster::CullMode::none;
  std::vector<DrawInput> split;
  const std::size_t per_draw = indices.size() / kDraws;
  for (int d = 0; d < kDraws; ++d) {
    DrawInput part = all;
    part.indices = std::span<const uint32_t>(indices).subspan(d * per_draw, per_draw);
    split.push_back(part);
  }
  const std::size_t one = bytes_to_prepare({all}), many = bytes_to_prepare(split);
  EXPECT_GT(one, kTriangles * sizeof(uint64_t));  // the counter sees the frame's arrays
  // Reallocating the bin entries per draw: ~kDraws / 2 times their final size (~60 MB here).
  EXPECT_LT(many, 3 * one) << "one draw: " << one << " bytes, " << kDraws << " draws: " << many;
}

}  // namespace
}  // namespace specula::test

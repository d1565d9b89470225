// Degenerate input: NaN/inf coordinates, zero area, coincident vertices, w = 0, indices out of
// range. No crash, nothing drawn for the bad triangle, the good ones unaffected.
#include <gtest/gtest.h>

#include <limits>
#include <span>
#include <vector>

#include <sys/mman.h>

#include "raster/frame.h"
#include "tests/raster_test_helpers.h"
#include "tests/support/oracle_rasterizer.h"

namespace specula::test {
namespace {

using raster::DrawInput;
using raster::FrameDesc;

constexpr int kW = 96, kH = 80;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// The oracle's coverage of draw 0 as sorted (draw, sample index) pairs, the form record_coverage
// returns.
std::vector<std::pair<uint32_t, uint32_t>> oracle_hits(const DrawInput& d) {
  std::vector<std::pair<uint32_t, uint32_t>> hits;
  for (const OracleSample& s : oracle_rasterize(d, {kW, kH, true}))
    hits.push_back({0u, static_cast<uint32_t>(s.y * kW + s.x)});
  std::sort(hits.begin(), hits.end());
  return hits;
}

// A draw of these positions and indices, no culling.
DrawInput uncull_draw(std::span<const glm::vec4> clip, std::span<const uint32_t> indices) {
  DrawInput d;
  d.positions = clip, d.indices = indices, d.cull = raster::CullMode::none;
  return d;
}

FrameDesc frame_desc() {
  FrameDesc desc;
  desc.width = kW, desc.height = kH;
  return desc;
}

// A good triangle (vertices 0-2), then bad ones; `bad` holds 3 vertices per bad triangle.
struct Case {
  const char* name;
  std::vector<glm::vec4> bad;
  bool invalid;  // counted in triangles_invalid (else culled)
};

TEST(RasterDegenerate, BadTrianglesDrawNothingAndLeaveOthersIntact) {
  const glm::vec4 g0(-0.8f, -0.7f, 0.1f, 1.0f), g1(0.9f, -0.6f, 0.2f, 1.0f), g2(0.1f, 0.9f, 0.3f, 1.0f);
  const std::vector<Case> cases = {
      {"NaN x", {{kNaN, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1}}, true},
      {"NaN w", {{0, 0, 0, kNaN}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1}}, true},
      {"+inf y", {{0, kInf, 0, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1}}, true},
      {"-inf z", {{0, 0, -kInf, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1}}, true},
      {"zero area (collinear)", {{-0.5f, -0.5f, 0, 1}, {0, 0, 0, 1}, {0.5f, 0.5f, 0, 1}}, false},
      {"all vertices equal", {{0.1f, 0.2f, 0, 1}, {0.1f, 0.2f, 0, 1}, {0.1f, 0.2f, 0, 1}}, false},
      {"w = 0 everywhere", {{0.3f, 0.2f, 0.1f, 0}, {-0.2f, 0.5f, 0.1f, 0}, {0.1f, -0.4f, 0.1f, 0}}, false},
      {"w = 0 and z = 0 everywhere", {{0.3f, 0.2f, 0, 0}, {-0.2f, 0.5f, 0, 0}, {0.1f, -0.4f, 0, 0}}, false},
      {"behind the eye", {{0.3f, 0.2f, -2, -1}, {-0.2f, 0.5f, -2, -1}, {0.1f, -0.4f, -2, -1}}, false},
  };
  std::vector<int> bits = {0, 0, 0};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::vector<glm::vec4> clip = {g0, g1, g2};
    clip.insert(clip.end(), c.bad.begin(), c.bad.end());
    const std::vector<uint32_t> good_only = {0, 1, 2};
    const std::vector<uint32_t> with_bad = {3, 4, 5, 0, 1, 2, 5, 4, 3};  // bad, good, bad reversed
    DrawInput d;
    d.positions = clip, d.indices = with_bad, d.cull = raster::CullMode::none;
    FrameDesc desc;
    desc.width = kW, desc.height = kH;
    const auto hits = record_coverage(desc, {d});
    DrawInput good = d;
    good.indices = good_only;
    std::vector<std::pair<uint32_t, uint32_t>> expected;
    for (const OracleSample& s : oracle_rasterize(good, {kW, kH, true}))
      expected.push_back({0u, static_cast<uint32_t>(s.y * kW + s.x)});
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(hits, expected);
    EXPECT_GT(expected.size(), 1000u);
    raster::Frame frame(desc);
    frame.add_draw(d);
    frame.prepare();
    EXPECT_EQ(frame.stats().triangles_in, 3u);
    EXPECT_EQ(frame.stats().triangles_invalid, c.invalid ? 2u : 0u);
    EXPECT_EQ(frame.stats().triangles_rasterized, 1u);
  }
}

TEST(RasterDegenerate, IndexOutOfRangeIsInvalidNotRead) {
  const std::vector<glm::vec4> clip = {{-0.8f, -0.7f, 0, 1}, {0.9f, -0.6f, 0, 1}, {0.1f, 0.9f, 0, 1}};
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 1, 3, 7, 0xffffffffu, 1, 2, 1};  // + 2 stray
  DrawInput d;
  d.positions = clip, d.indices = indices, d.cull = raster::CullMode::none;
  FrameDesc desc;
  desc.width = kW, desc.height = kH;
  raster::Frame frame(desc);
  frame.add_draw(d);
  frame.prepare();
  EXPECT_EQ(frame.stats().triangles_in, 3u);
  EXPECT_EQ(frame.stats().triangles_invalid, 2u);
  EXPECT_EQ(frame.stats().triangles_rasterized, 1u);
}

// A vertex with w = 0 and z = 0 lies on the near plane at infinity: the triangle is clipped at
// w = kMinClipW, never divided by zero, and matches the oracle (which clips the same way).
TEST(RasterDegenerate, VertexAtWZeroIsClippedLikeTheOracle) {
  const std::vector<glm::vec4> clip = {{0.3f, 0.2f, 0, 0}, {-0.5f, -0.5f, 0.2f, 1}, {0.6f, -0.4f, 0.2f, 1}};
  const std::vector<uint32_t> indices = {0, 1, 2};
  const DrawInput d = uncull_draw(clip, indices);
  EXPECT_EQ(record_coverage(frame_desc(), {d}), oracle_hits(d));
}

// Huge but finite coordinates are a real (screen-covering) triangle: clipped, drawn like the oracle.
TEST(RasterDegenerate, HugeFiniteCoordinatesMatchTheOracle) {
  const std::vector<glm::vec4> clip = {{3e38f, 3e38f, 0, 1}, {-3e38f, 3e38f, 0, 1}, {3e38f, -3e38f, 0, 1e-38f},
                                       {-0.8f, -0.7f, 0.5f, 1}, {0.9f, -0.6f, 0.5f, 1}, {0.1f, 0.9f, 0.5f, 1}};
  const std::vector<uint32_t> indices = {0, 1, 2, 3, 4, 5};
  const DrawInput d = uncull_draw(clip, indices);
  EXPECT_EQ(record_coverage(frame_desc(), {d}), oracle_hits(d));
  std::vector<OracleSample> huge;
  oracle_rasterize_triangle(d, 0, {kW, kH, true}, huge);
  EXPECT_GT(huge.size(), 1000u);  // the huge one really reaches the screen
}

TEST(RasterDegenerate, BadFrameDescriptionsAreRejectedWithTheValue) {
  auto message = [](FrameDesc d) {
    try {
      raster::Frame f(d);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  FrameDesc d;
  d.width = 0, d.height = 10;
  EXPECT_NE(message(d).find("0x10"), std::string::npos) << message(d);
  d.width = 16385;
  EXPECT_NE(message(d).find("16385"), std::string::npos);
  d.width = 5000, d.ssaa = 4;
  EXPECT_NE(message(d).find("ssaa 4"), std::string::npos);
  d.width = 10, d.ssaa = 3;
  EXPECT_NE(message(d).find("ssaa must be 1, 2 or 4, not 3"), std::string::npos);
  d.ssaa = 1, d.num_varyings = raster::kMaxVaryings + 1;
  EXPECT_NE(message(d).find(std::to_string(raster::kMaxVaryings + 1)), std::string::npos);
}

// Setup indexes vertices in int32 lanes: a draw of 2^31 vertices is refused with its size, not
// drawn with wrapped indices. The positions are a 32 GiB reservation that is never read
// (PROT_NONE: any read would fault), so the check must come before anything touches them.
TEST(RasterDegenerate, DrawOfMoreVerticesThanInt32IndicesIsRejectedUnread) {
  const std::size_t count = std::size_t{1} << 31;
  const std::size_t bytes = count * sizeof(glm::vec4);
  void* reserved = mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (reserved == MAP_FAILED) GTEST_SKIP() << "cannot reserve " << bytes << " bytes of address space";
  FrameDesc d;
  d.width = 64, d.height = 64;
  raster::Frame frame(d);
  raster::DrawInput draw;
  draw.positions = std::span<const glm::vec4>(static_cast<const glm::vec4*>(reserved), count);
  draw.draw_id = 7;
  std::string message;
  try {
    frame.add_draw(draw);
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  munmap(reserved, bytes);
  EXPECT_NE(message.find("draw 7 has 2147483648 vertices, at most 2147483647"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace specula::test

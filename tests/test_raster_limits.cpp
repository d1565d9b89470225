// The largest viewport (16384 x 16384 samples) and guard-band-sized triangles: no overflow in
// the 24.8 / int64 edge arithmetic, exact coverage in the corner tiles and across the middle.
#include <gtest/gtest.h>

#include <vector>

#include "raster/frame.h"
#include "tests/raster_test_helpers.h"
#include "tests/support/oracle_rasterizer.h"

namespace specula::test {
namespace {

using raster::DrawInput;
using raster::FrameDesc;
constexpr int kN = raster::kMaxViewport;  // 16384
constexpr int kTilesX = kN / raster::kTileSize;

// Checks the recorded coverage of tiles [first, last) of the 16384^2 frame against the oracle
// restricted to the same window.
void check_tiles(const DrawInput& d, int first, int last) {
  FrameDesc desc;
  desc.width = kN, desc.height = kN;
  const auto hits = record_coverage(desc, {d}, first, last);
  std::vector<std::pair<uint32_t, uint32_t>> expected;
  for (int tile = first; tile < last; ++tile) {
    OracleOptions o{kN, kN, true};
    o.region_x0 = (tile % kTilesX) * 64, o.region_x1 = o.region_x0 + 64;
    o.region_y0 = (tile / kTilesX) * 64, o.region_y1 = o.region_y0 + 64;
    for (const OracleSample& s : oracle_rasterize(d, o))
      expected.push_back({0u, static_cast<uint32_t>(s.y) * kN + static_cast<uint32_t>(s.x)});
  }
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(hits.size(), expected.size()) << "tiles " << first << ".." << last;
  EXPECT_EQ(hits, expected);
}

const int kTiles[][2] = {
    {0, 2},                                  // top-left corner
    {kTilesX - 2, kTilesX},                  // top-right corner
    {kTilesX * (kTilesX / 2) + 100, kTilesX * (kTilesX / 2) + 104},  // middle row
    {kTilesX * kTilesX - 2, kTilesX * kTilesX},                    // bottom-right corner
};

TEST(RasterLimits, FullViewportQuadCoversEverySampleOnce) {
  const std::vector<glm::vec4> clip = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
  DrawInput d;
  d.positions = clip, d.indices = indices;
  for (const auto& t : kTiles) {
    FrameDesc desc;
    desc.width = kN, desc.height = kN;
    const auto hits = record_coverage(desc, {d}, t[0], t[1]);
    EXPECT_EQ(hits.size(), static_cast<std::size_t>(t[1] - t[0]) * 64 * 64);
    const auto c = hits_per_sample_max(hits);
    EXPECT_EQ(c, 1);
    check_tiles(d, t[0], t[1]);
  }
}

TEST(RasterLimits, GuardBandSizedTrianglesMatchTheOracle) {
  // Vertices at the guard band (+-32768 samples = NDC +-3 and -5 for a 16384 viewport), beyond it
  // (clipped), and a slanted edge through the whole viewport.
  const std::vector<glm::vec4> clip = {{-3, -3, 0, 1}, {3, -3, 0, 1}, {-3, 3, 0, 1},
                                       {-40, 1.3f, 0.2f, 1}, {35, -0.7f, 0.2f, 1}, {0.3f, 50, 0.2f, 1},
                                       {-0.999f, 0.9971f, 0.5f, 1}, {0.9993f, -0.9989f, 0.5f, 1}, {-2.9f, -2.7f, 0.5f, 1}};
  const std::vector<uint32_t> indices = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  for (uint32_t t = 0; t < 3; ++t) {
    DrawInput d;
    d.positions = clip;
    d.indices = std::span<const uint32_t>(indices).subspan(3 * t, 3);
    d.cull = raster::CullMode::none;
    for (const auto& range : kTiles) check_tiles(d, range[0], range[1]);
  }
}

}  // namespace
}  // namespace specula::test

// Frame::prepare() drops, before setup, the triangles whose sample box holds one sample centre
// that they do not cover: every (draw, sample) the rasterizer produces is the same with and
// without that cull, for triangles smaller than a sample in both windings and cull modes, and
// the cull does drop triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "raster/frame.h"
#include "raster_test_helpers.h"

namespace specula::test {
namespace {

struct Coverage {
  std::vector<std::pair<uint32_t, uint32_t>> hits;  // (draw, sample), sorted
  raster::FrameStats stats;
};

Coverage coverage(const raster::FrameDesc& desc, const std::vector<raster::DrawInput>& draws,
                  bool cull) {
  raster::Frame frame(desc);
  frame.set_cull_uncovering(cull);
  for (raster::DrawInput d : draws) {
    d.needs_discard = true;
    frame.add_draw(d);
  }
  frame.prepare();
  Coverage c;
  CoverageRecorder rec{desc.width * desc.ssaa, &c.hits};
  std::vector<uint8_t> image(static_cast<size_t>(desc.width) * desc.height * 4);
  raster::Target target{raster::Target::Format::rgba8_srgb, image.data(),
                        static_cast<size_t>(desc.width) * 4};
  raster::TileWorker worker;
  frame.render_tiles(rec, target, 0, frame.num_tiles(), worker);
  std::sort(c.hits.begin(), c.hits.end());
  c.stats = frame.stats();
  return c;
}

TEST(RasterCullUncovering, TinyTrianglesCoverTheSameSamplesWithAndWithoutTheCull) {
  // Triangles of 0.05 to 1.5 samples a side at random sub-sample positions (both windings), some
  // straddling the image border, on a 200 x 120 pixel frame.
  std::mt19937 rng(2022);
  std::uniform_real_distribution<float> pos(-0.02f, 1.02f), size(0.05f, 1.5f), unit(-1.0f, 1.0f);
  constexpr int kWidth = 200, kHeight = 120, kTriangles = 60000;
  std::vector<glm::vec4> positions;
  for (int t = 0; t < kTriangles; ++t) {
    const float cx = pos(rng) * kWidth, cy = pos(rng) * kHeight, s = size(rng);
    for (int k = 0; k < 3; ++k) {
      const float x = cx + s * unit(rng), y = cy + s * unit(rng);  // pixels, y down
      positions.push_back({2.0f * x / kWidth - 1.0f, 1.0f - 2.0f * y / kHeight, 0.5f, 1.0f});
    }
  }
  std::vector<uint32_t> indices(positions.size());
  for (size_t k = 0; k < indices.size(); ++k) indices[k] = static_cast<uint32_t>(k);
  for (const int ssaa : {1, 2}) {
    for (const raster::CullMode cull : {raster::CullMode::none, raster::CullMode::back}) {
      raster::FrameDesc desc;
      desc.width = kWidth, desc.height = kHeight, desc.ssaa = ssaa;
      raster::DrawInput draw;
      draw.positions = positions, draw.indices = indices, draw.cull = cull;
      const Coverage with = coverage(desc, {draw}, true), without = coverage(desc, {draw}, false);
      EXPECT_FALSE(with.hits.empty());
      EXPECT_EQ(with.hits, without.hits) << "ssaa " << ssaa;
      // The cull drops triangles that setup would have kept.
      EXPECT_GT(with.stats.triangles_culled, without.stats.triangles_culled + kTriangles / 50)
          << "ssaa " << ssaa;
      EXPECT_EQ(with.stats.triangles_culled + with.stats.triangles_rasterized,
                without.stats.triangles_culled + without.stats.triangles_rasterized);
    }
  }
}

}  // namespace
}  // namespace specula::test

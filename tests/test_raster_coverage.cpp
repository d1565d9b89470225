// Coverage of the fast rasterizer equals the scalar half-space oracle, sample for sample.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "raster/block_raster.h"
#include "raster/small_triangle_raster.h"
#include "raster/frame.h"
#include "raster/snap.h"
#include "tests/raster_test_helpers.h"
#include "tests/support/oracle_rasterizer.h"

namespace specula::test {
namespace {

using raster::CullMode;
using raster::DrawInput;
using raster::FrameDesc;

// 256 x 128 samples: powers of two, so screen positions with few bits map to exact NDC and the
// "on a pixel centre / tile border" cases are really on them. Tiles are 64 wide: 4 x 2 tiles.
constexpr int kW = 256, kH = 128;

glm::vec4 from_screen(double sx, double sy, double z_ndc, double w) {
  const double nx = 2.0 * sx / kW - 1.0, ny = 1.0 - 2.0 * sy / kH;
  return glm::vec4(static_cast<float>(nx * w), static_cast<float>(ny * w),
                   static_cast<float>(z_ndc * w), static_cast<float>(w));
}

// Triangle `i` of a mix of hard cases (category from i % 16; the two that cover most of the
// screen, 4 and 5, come half as often to keep the test fast).
void random_triangle(std::mt19937& rng, int i, glm::vec4 out[3]) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  const double z = in(-0.95, 0.95);
  constexpr int kCategory[16] = {0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3, 1, 2, 6, 7};
  switch (kCategory[i % 16]) {
    case 0:  // generic, partly off screen, perspective w
      for (int k = 0; k < 3; ++k) out[k] = from_screen(in(-30, kW + 30), in(-30, kH + 30), in(-0.9, 0.9), in(0.5, 4));
      break;
    case 1: {  // sliver: two vertices within half a sample
      const double x = in(0, kW), y = in(0, kH);
      out[0] = from_screen(x, y, z, 1);
      out[1] = from_screen(x + in(-0.5, 0.5), y + in(-0.5, 0.5), z, 1);
      out[2] = from_screen(in(-10, kW + 10), in(-10, kH + 10), z, 1);
      break;
    }
    case 2: {  // needle: long and a fraction of a sample wide
      const double x = in(0, kW), y = in(0, kH), a = in(0, 6.2832), len = in(20, 300);
      const double ex = x + len * std::cos(a), ey = y + len * std::sin(a), wd = in(0.01, 1.0);
      out[0] = from_screen(x, y, z, in(0.5, 2));
      out[1] = from_screen(ex, ey, z, in(0.5, 2));
      out[2] = from_screen(ex - wd * std::sin(a), ey + wd * std::cos(a), z, in(0.5, 2));
      break;
    }
    case 3: {  // sub-sample
      const double x = in(0, kW), y = in(0, kH);
      for (int k = 0; k < 3; ++k) out[k] = from_screen(x + in(-1.2, 1.2), y + in(-1.2, 1.2), z, 1);
      break;
    }
    case 4:  // huge, far outside the guard band (x/y clipping)
      for (int k = 0; k < 3; ++k) out[k] = from_screen(in(-2e5, 2e5), in(-2e5, 2e5), z, in(0.5, 3));
      break;
    case 5:  // arbitrary clip space: crosses the near plane and w = 0, or lies behind the eye
      for (int k = 0; k < 3; ++k)
        out[k] = glm::vec4(in(-3, 3), in(-3, 3), in(-4, 2), in(-2, 3));
      break;
    case 6: {  // vertices on sample centres and on tile borders
      auto pick = [&](int n) {
        const int c = static_cast<int>(in(0, n / 64 + 1)) * 64;
        return u(rng) < 0.5 ? c + 0.5 : static_cast<double>(static_cast<int>(in(0, n))) + 0.5 * (u(rng) < 0.5);
      };
      for (int k = 0; k < 3; ++k) out[k] = from_screen(pick(kW), pick(kH), z, 1);
      break;
    }
    default: {  // axis-aligned right triangles on sample corners and centres
      const double x = std::floor(in(-5, kW)), y = std::floor(in(-5, kH)) + 0.5 * (u(rng) < 0.5);
      const double dx = std::floor(in(1, 40)), dy = std::floor(in(1, 40));
      out[0] = from_screen(x, y, z, 1);
      out[1] = from_screen(u(rng) < 0.5 ? x + dx : x, u(rng) < 0.5 ? y : y + dy, z, 1);
      out[2] = from_screen(x + dx, y + dy, z, 1);
      break;
    }
  }
  if (u(rng) < 0.5) std::swap(out[1], out[2]);  // both windings
}

struct Batch {
  std::vector<glm::vec4> positions;
  std::vector<uint32_t> indices;
  std::vector<DrawInput> draws;
};

Batch make_batch(std::mt19937& rng, int first, int count) {
  Batch b;
  b.positions.resize(3 * static_cast<std::size_t>(count));
  b.indices.resize(b.positions.size());
  for (int i = 0; i < count; ++i) random_triangle(rng, first + i, &b.positions[3 * i]);
  for (std::size_t k = 0; k < b.indices.size(); ++k) b.indices[k] = static_cast<uint32_t>(k);
  std::uniform_int_distribution<int> mode(0, 2), bit(0, 1);
  for (int i = 0; i < count; ++i) {
    DrawInput d;
    d.positions = std::span(b.positions).subspan(3 * i, 3);
    d.indices = std::span<const uint32_t>(b.indices).subspan(0, 3);
    d.cull = static_cast<CullMode>(mode(rng));
    d.front_ccw = bit(rng) != 0;
    d.draw_id = static_cast<uint32_t>(i);
    b.draws.push_back(d);
  }
  return b;
}

// The draws covering each sample, sample by sample (a stable counting sort: within a sample the
// draws stay in the order produced, which is submission order for both rasterizers).
struct PerSample {
  std::vector<uint32_t> start, draws;
  bool operator==(const PerSample&) const = default;
};
PerSample per_sample(const std::vector<std::pair<uint32_t, uint32_t>>& hits) {
  PerSample p;
  p.start.assign(kW * kH + 1, 0);
  for (const auto& h : hits) ++p.start[h.second + 1];
  for (int i = 0; i < kW * kH; ++i) p.start[i + 1] += p.start[i];
  p.draws.resize(hits.size());
  std::vector<uint32_t> fill(p.start.begin(), p.start.end() - 1);
  for (const auto& h : hits) p.draws[fill[h.second]++] = h.first;
  return p;
}

TEST(RasterCoverage, RandomTrianglesMatchOracleSampleForSample) {
  std::mt19937 rng(12345);
  constexpr int kTriangles = 12000, kPerFrame = 1000;
  std::size_t total_samples = 0;
  for (int first = 0; first < kTriangles; first += kPerFrame) {
    const Batch b = make_batch(rng, first, kPerFrame);
    for (const bool far : {true, false}) {
      if (!far && first >= kPerFrame) continue;  // infinite far: one frame suffices
      FrameDesc desc;
      desc.width = kW, desc.height = kH, desc.far_plane = far;
      const PerSample fast = per_sample(record_coverage(desc, b.draws, 0, -1, false));
      std::vector<std::pair<uint32_t, uint32_t>> oracle_hits;
      OracleOptions opt{kW, kH, far};
      std::vector<OracleSample> samples;
      for (const DrawInput& d : b.draws) {
        samples.clear();
        oracle_rasterize_triangle(d, 0, opt, samples);
        for (const OracleSample& s : samples)
          oracle_hits.push_back({d.draw_id, static_cast<uint32_t>(s.y * kW + s.x)});
      }
      const PerSample oracle = per_sample(oracle_hits);
      ASSERT_EQ(fast.draws.size(), oracle.draws.size()) << "frame of triangles " << first << "+, far " << far;
      for (int i = 0; i < kW * kH; ++i) {
        const auto f0 = fast.draws.begin() + fast.start[i], f1 = fast.draws.begin() + fast.start[i + 1];
        const auto o0 = oracle.draws.begin() + oracle.start[i], o1 = oracle.draws.begin() + oracle.start[i + 1];
        ASSERT_TRUE(std::equal(f0, f1, o0, o1))
            << "sample " << i % kW << "," << i / kW << ": " << (f1 - f0) << " fast vs " << (o1 - o0)
            << " oracle triangles, first " << (f1 > f0 ? first + static_cast<int>(*f0) : -1) << " / "
            << (o1 > o0 ? first + static_cast<int>(*o0) : -1);
      }
      total_samples += fast.draws.size();
    }
  }
  EXPECT_GT(total_samples, 100000u);  // the cases really draw something
}

// One draw per triangle of `positions` (three vertices each, cull none, draw_id = triangle).
std::vector<DrawInput> draw_per_triangle(const std::vector<glm::vec4>& positions) {
  static const uint32_t kCorners[3] = {0, 1, 2};
  std::vector<DrawInput> draws;
  for (std::size_t t = 0; t < positions.size() / 3; ++t) {
    DrawInput d;
    d.positions = std::span<const glm::vec4>(positions).subspan(3 * t, 3);
    d.indices = kCorners;
    d.cull = CullMode::none;
    d.draw_id = static_cast<uint32_t>(t);
    draws.push_back(d);
  }
  return draws;
}

// The oracle's samples of `draws` as sorted (draw_id, sample index) pairs, like record_coverage.
std::vector<std::pair<uint32_t, uint32_t>> oracle_hits(const std::vector<DrawInput>& draws, int width) {
  std::vector<std::pair<uint32_t, uint32_t>> hits;
  for (const DrawInput& d : draws)
    for (const OracleSample& s : oracle_rasterize(d, {width, kH, true}))
      hits.push_back({d.draw_id, static_cast<uint32_t>(s.y * width + s.x)});
  std::sort(hits.begin(), hits.end());
  return hits;
}

// Triangles with vertex boxes of `extents` samples (in x and y), near tile borders and the right
// viewport edge, every fourth on half samples; both paths around `limit` (24.8) must match the
// oracle, and at least `min_below` triangles must be at most `limit` but above `floor`.
void expect_paths_around_limit_match_oracle(int32_t floor, int32_t limit, const double (&extents)[6],
                                             int min_below, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const int width : {kW, 250}) {
    // The power-of-two width keeps positions exact (the extents really are on the limit); 250
    // puts the right edge of the last tile at a sample that is not a multiple of 8.
    std::vector<glm::vec4> positions;
    int below = 0, above = 0, at_limit = 0;
    for (int i = 0; i < 600; ++i) {
      const double ex = extents[i % 6], ey = extents[(i / 6) % 6];
      // 24.8 positions; every fourth triangle on half samples (edges through sample centres).
      const double step = i % 4 == 0 ? 2.0 : 256.0;
      auto grid = [step](double v) { return std::round(v * step) / step; };
      // Vertex 0 near a tile border (multiples of 64 samples) or the right viewport edge.
      const double bx = i % 3 == 2 ? width - ex * u(rng) : 64.0 * static_cast<int>(u(rng) * 5) - ex * u(rng);
      const double x0 = grid(bx), y0 = grid(64.0 * static_cast<int>(u(rng) * 3) - ey * u(rng));
      const double sx[3] = {x0, x0 + ex, grid(x0 + ex * u(rng))};
      const double sy[3] = {y0, grid(y0 + ey * u(rng)), y0 + ey};
      int32_t min_x = INT32_MAX, max_x = INT32_MIN, min_y = INT32_MAX, max_y = INT32_MIN;
      for (int k = 0; k < 3; ++k) {
        const double nx = 2.0 * sx[k] / width - 1.0, ny = 1.0 - 2.0 * sy[k] / kH;
        positions.push_back(glm::vec4(static_cast<float>(nx), static_cast<float>(ny), 0.0f, 1.0f));
        const raster::SnappedVertex v = raster::snap_vertex(glm::dvec4(positions.back()), {width, kH});
        min_x = std::min(min_x, v.x), max_x = std::max(max_x, v.x);
        min_y = std::min(min_y, v.y), max_y = std::max(max_y, v.y);
      }
      const int32_t extent = std::max(max_x - min_x, max_y - min_y);
      below += extent > floor && extent <= limit;
      above += extent > limit;
      at_limit += extent == limit;
    }
    const std::vector<DrawInput> draws = draw_per_triangle(positions);
    FrameDesc desc;
    desc.width = width, desc.height = kH;
    const auto fast = record_coverage(desc, draws);
    const auto oracle = oracle_hits(draws, width);
    EXPECT_GT(below, min_below) << "width " << width;  // both paths really run
    EXPECT_GT(above, 100) << "width " << width;
    if (width == kW) {
      EXPECT_GT(at_limit, 50);
    }
    EXPECT_GT(oracle.size(), 100000u);
    ASSERT_EQ(fast.size(), oracle.size()) << "width " << width;
    for (std::size_t k = 0; k < fast.size(); ++k)
      ASSERT_EQ(fast[k], oracle[k]) << "width " << width << ", hit " << k << ": triangle "
                                    << fast[k].first << " sample " << fast[k].second % width << ","
                                    << fast[k].second / width;
  }
}

// Small triangles take the int32 block test (raster/block_raster.h), larger ones other paths;
// both must match the oracle, in particular at the size limit (vertex boxes of exactly 64 samples
// and 1/256 sample more), across tile borders, and at a right viewport edge that is not a
// multiple of 8 samples (the block path's last block reaches past it).
TEST(RasterCoverage, BlockPathMatchesOracleAtItsSizeLimitAndBorders) {
  constexpr double kLimit = raster::kBlockMaxExtent / 256.0;  // 64 samples
  const double extents[] = {kLimit, kLimit + 1.0 / 256, kLimit - 1.0 / 256, 10.0, 1.5, 40.0};
  expect_paths_around_limit_match_oracle(0, raster::kBlockMaxExtent, extents, 300, 2024);
}

// Medium triangles (vertex boxes above 64 and up to 128 samples) take the 8x8 block
// classification (block_raster.h), larger ones the span walk: blocks outside, inside and across
// edges, cut by tile borders and by a viewport edge that is not a multiple of 8, at the size limit.
TEST(RasterCoverage, Block8x8PathMatchesOracleAtItsSizeLimitAndBorders) {
  constexpr double kLimit = raster::kBlock8x8MaxExtent / 256.0;  // 128 samples
  constexpr double kSmall = raster::kBlockMaxExtent / 256.0;
  const double extents[] = {kLimit, kLimit + 1.0 / 256, kLimit - 1.0 / 256, kSmall + 1.0 / 256, 100.0, 70.0};
  expect_paths_around_limit_match_oracle(raster::kBlockMaxExtent, raster::kBlock8x8MaxExtent, extents, 250, 2025);
}

// The small path's set-up in lanes (raster/small_triangle_raster.h) equals the scalar one: the
// vertex box's larger side (any vertices of the guard band), and each edge's a, b and E
// (edge_from_vertex) at points around small triangles, horizontal and vertical edges included.
TEST(RasterCoverage, SmallPathLaneSetUpEqualsTheScalarOne) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int32_t> coord(-(1 << 23), 1 << 23), offset(-(1 << 13), 1 << 13);
  for (int i = 0; i < 20000; ++i) {
    raster::RasterTriangle t{};
    const int32_t x = coord(rng), y = coord(rng);
    const bool small = i % 2 == 0;  // E fits int32 around it: |a|, |b|, |X - Xi| <= 2^14
    for (int k = 0; k < 3; ++k) {
      t.x[k] = small ? x + offset(rng) : coord(rng);
      t.y[k] = small ? y + offset(rng) : coord(rng);
    }
    if (i % 7 == 0) t.y[1] = t.y[0];  // a horizontal edge
    if (i % 11 == 0) t.x[2] = t.x[1];  // a vertical one
    const I8 v = raster::vertex_lanes(t);
    ASSERT_EQ(raster::vertex_box_extent(v), raster::vertex_box_extent(t)) << "triangle " << i;
    if (!small) continue;
    const int32_t X = x + offset(rng), Y = y + offset(rng);
    const raster::EdgeLanes e = raster::edge_lanes(v, X, Y);
    for (int k = 0; k < 3; ++k) {
      const raster::EdgeFromVertex ref = raster::edge_from_vertex(t, k);
      ASSERT_EQ(e.a[k], ref.a) << "triangle " << i << " edge " << k;
      ASSERT_EQ(e.b[k], ref.b) << "triangle " << i << " edge " << k;
      ASSERT_EQ(e.e[k], int64_t{ref.a} * (X - ref.xi) + int64_t{ref.b} * (Y - ref.yi) - ref.bias)
          << "triangle " << i << " edge " << k;
    }
  }
}

// Binning keeps a triangle only in the tiles where its exact edge functions admit a sample, and
// the span walk drops the edges that every sample of the tile's part satisfies (a tile inside the
// triangle walks none): triangles with a vertex at or next to a tile corner, on sample centres
// and corners, so that a neighbouring tile gets a single sample (or a sample exactly on an edge,
// E = 0), and large ones with edges along tile borders that cover whole tiles.
TEST(RasterCoverage, TileCornerTrianglesMatchOracle) {
  std::mt19937 rng(4711);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<glm::vec4> positions;
  const double offsets[] = {-1.0, -0.5, 0.0, 0.5, 1.0};
  for (int i = 0; i < 1200; ++i) {
    const double cx = 64.0 * (1 + static_cast<int>(u(rng) * 3)), cy = 64.0;
    const double x0 = cx + offsets[i % 5], y0 = cy + offsets[(i / 5) % 5];
    // Half-sample grid: edges through sample centres. Every third triangle is large (span walk).
    const double len = i % 3 == 0 ? 70 + 200 * u(rng) : 2 + 60 * u(rng);
    auto grid = [](double v) { return std::round(v * 2.0) / 2.0; };
    const double a = 6.2832 * u(rng), b = a + 0.3 + 2.5 * u(rng);
    double sx[3] = {x0, grid(x0 + len * std::cos(a)), grid(x0 + len * std::cos(b))};
    double sy[3] = {y0, grid(y0 + len * std::sin(a)), grid(y0 + len * std::sin(b))};
    if (i % 7 == 0) {  // axis-aligned along the tile borders' sample centres: whole tiles inside
      sx[1] = x0 + (u(rng) < 0.5 ? -1 : 1) * grid(len), sy[1] = y0;
      sx[2] = x0, sy[2] = y0 + (u(rng) < 0.5 ? -1 : 1) * grid(len);
    }
    for (int k = 0; k < 3; ++k) positions.push_back(from_screen(sx[k], sy[k], 0.0, 1.0));
  }
  const std::vector<DrawInput> draws = draw_per_triangle(positions);
  FrameDesc desc;
  desc.width = kW, desc.height = kH;
  const auto fast = record_coverage(desc, draws);
  const auto oracle = oracle_hits(draws, kW);
  EXPECT_GT(oracle.size(), 200000u);
  ASSERT_EQ(fast.size(), oracle.size());
  for (std::size_t k = 0; k < fast.size(); ++k)
    ASSERT_EQ(fast[k], oracle[k]) << "hit " << k << ": triangle " << fast[k].first << " sample "
                                  << fast[k].second % kW << "," << fast[k].second / kW;
}

// Records (triangle, sample) through discard() like CoverageRecorder, the triangle read from
// varying 0 (every vertex of triangle t carries t, so it interpolates to t up to rounding).
struct TriangleRecorder {
  mutable std::vector<std::pair<uint32_t, uint32_t>>* hits = nullptr;
  void shade(const raster::PixelBatch&, F8 rgb[3]) const { rgb[0] = rgb[1] = rgb[2] = F8(0.0f); }
  M8 discard(const raster::PixelBatch& b) const {
    for (int i = 0; i < 8; ++i)
      if (b.mask[i])
        hits->push_back({static_cast<uint32_t>(std::lround(b.varying[0][i])),
                         static_cast<uint32_t>(b.y[i] * kW + b.x[i])});
    return M8(true);
  }
};

// Each sample's triangles (varying 0), in the order drawn, of a prepared kW x kH frame.
PerSample recorded_triangles(const raster::Frame& frame) {
  std::vector<std::pair<uint32_t, uint32_t>> hits;
  std::vector<uint8_t> image(kW * kH * 4);
  raster::TileWorker worker;
  frame.render_tiles(TriangleRecorder{&hits}, {raster::Target::Format::rgba8_srgb, image.data(), kW * 4},
                     0, frame.num_tiles(), worker);
  return per_sample(hits);
}

// Setup takes a draw's triangles eight at a time, and a group mixes triangles set up as they are,
// clipped ones (their pieces take their place), ones culled by outcode or facing and invalid ones
// (kept triangles are written without gaps): every triangle covers the oracle's samples, and per
// sample the triangles come in submission order.
TEST(RasterCoverage, MixedTrianglesOfOneDrawMatchOracleInSubmissionOrder) {
  std::mt19937 rng(8080);
  constexpr int kTriangles = 1600;
  const Batch b = make_batch(rng, 0, kTriangles);
  std::vector<uint32_t> indices = b.indices;
  for (int t = 5; t < kTriangles; t += 37) indices[3 * t + 1] = 0xffffffffu;  // invalid
  std::vector<float> ids(b.positions.size());
  for (std::size_t v = 0; v < ids.size(); ++v) ids[v] = static_cast<float>(v / 3);
  // Draws of 1 to 40 triangles, each with its own cull mode and winding.
  std::vector<DrawInput> draws;
  std::vector<int> first_triangle;
  std::uniform_int_distribution<int> length(1, 40), mode(0, 2), bit(0, 1);
  for (int t = 0; t < kTriangles;) {
    const int n = std::min(length(rng), kTriangles - t);
    DrawInput d;
    d.positions = b.positions, d.varyings = ids;
    d.indices = std::span<const uint32_t>(indices).subspan(3 * static_cast<std::size_t>(t), 3 * n);
    d.cull = static_cast<CullMode>(mode(rng)), d.front_ccw = bit(rng) != 0;
    d.needs_discard = true;
    draws.push_back(d), first_triangle.push_back(t);
    t += n;
  }
  FrameDesc desc;
  desc.width = kW, desc.height = kH, desc.num_varyings = 1;
  raster::Frame frame(desc);
  for (const DrawInput& d : draws) frame.add_draw(d);
  frame.prepare();
  const PerSample fast = recorded_triangles(frame);
  std::vector<std::pair<uint32_t, uint32_t>> oracle_hits;
  std::vector<OracleSample> samples;
  for (std::size_t i = 0; i < draws.size(); ++i)
    for (uint32_t t = 0; t < draws[i].indices.size() / 3; ++t) {
      samples.clear();
      oracle_rasterize_triangle(draws[i], t, {kW, kH, true}, samples);
      for (const OracleSample& s : samples)
        oracle_hits.push_back({static_cast<uint32_t>(first_triangle[i]) + t, static_cast<uint32_t>(s.y * kW + s.x)});
    }
  const PerSample oracle = per_sample(oracle_hits);
  EXPECT_GT(oracle.draws.size(), 100000u);
  ASSERT_EQ(fast.draws.size(), oracle.draws.size());
  EXPECT_GT(frame.stats().triangles_clipped, 50u);
  EXPECT_GT(frame.stats().triangles_culled, 300u);
  EXPECT_EQ(frame.stats().triangles_invalid, static_cast<uint64_t>((kTriangles - 5 + 36) / 37));
  for (int i = 0; i < kW * kH; ++i) {
    const auto f0 = fast.draws.begin() + fast.start[i], f1 = fast.draws.begin() + fast.start[i + 1];
    const auto o0 = oracle.draws.begin() + oracle.start[i], o1 = oracle.draws.begin() + oracle.start[i + 1];
    ASSERT_TRUE(std::equal(f0, f1, o0, o1))
        << "sample " << i % kW << "," << i / kW << ": " << (f1 - f0) << " fast vs " << (o1 - o0)
        << " oracle triangles, first " << (f1 > f0 ? static_cast<int>(*f0) : -1) << " / "
        << (o1 > o0 ? static_cast<int>(*o0) : -1);
  }
}

// Binning of small triangles within one draw (set up and binned eight at a time): boxes inside one
// tile, across one vertical or one horizontal tile border (binned from lanes without the edge
// test) and across a tile corner (the exact per-tile edge test), mixed within each batch of eight
// and overlapping, so that a wrong or missing bin entry, or one out of submission order, changes
// some sample's list of triangles.
TEST(RasterCoverage, SmallTrianglesAtTileBordersOfOneDrawMatchOracleInSubmissionOrder) {
  std::mt19937 rng(6464);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int kTriangles = 4000;
  std::vector<glm::vec4> positions;
  std::vector<float> ids;
  for (int i = 0; i < kTriangles; ++i) {
    // Near a tile border point (x on a vertical border, y on a horizontal one, or both).
    const double cx = 64.0 * (1 + static_cast<int>(u(rng) * 3)), cy = 64.0;
    const double px = i % 4 == 1 ? cx - 20 + 40 * u(rng) : cx + 24 * (u(rng) - 0.5);
    const double py = i % 4 == 2 ? cy - 20 + 40 * u(rng) : cy + 24 * (u(rng) - 0.5);
    const double size = 0.5 + 12 * u(rng);
    for (int k = 0; k < 3; ++k) {
      positions.push_back(from_screen(px + size * u(rng), py + size * u(rng), 0.0, 1.0));
      ids.push_back(static_cast<float>(i));
    }
  }
  std::vector<uint32_t> indices(positions.size());
  for (std::size_t k = 0; k < indices.size(); ++k) indices[k] = static_cast<uint32_t>(k);
  DrawInput d;
  d.positions = positions, d.varyings = ids, d.indices = indices;
  d.cull = CullMode::none, d.needs_discard = true;
  FrameDesc desc;
  desc.width = kW, desc.height = kH, desc.num_varyings = 1;
  raster::Frame frame(desc);
  frame.add_draw(d);
  frame.prepare();
  const PerSample fast = recorded_triangles(frame);
  std::vector<std::pair<uint32_t, uint32_t>> oracle_hits;
  std::vector<OracleSample> samples;
  for (uint32_t t = 0; t < kTriangles; ++t) {
    samples.clear();
    oracle_rasterize_triangle(d, t, {kW, kH, true}, samples);
    for (const OracleSample& s : samples) oracle_hits.push_back({t, static_cast<uint32_t>(s.y * kW + s.x)});
  }
  const PerSample oracle = per_sample(oracle_hits);
  EXPECT_GT(oracle.draws.size(), 10000u);
  ASSERT_EQ(fast.draws.size(), oracle.draws.size());
  for (int i = 0; i < kW * kH; ++i) {
    const auto f0 = fast.draws.begin() + fast.start[i], f1 = fast.draws.begin() + fast.start[i + 1];
    const auto o0 = oracle.draws.begin() + oracle.start[i], o1 = oracle.draws.begin() + oracle.start[i + 1];
    ASSERT_TRUE(std::equal(f0, f1, o0, o1)) << "sample " << i % kW << "," << i / kW;
  }
}

// prepare() once per draw appends each draw's bins after the earlier draws' (the same hits, in the
// same order, as one prepare() of all of them).
TEST(RasterCoverage, PreparingDrawByDrawKeepsSubmissionOrder) {
  std::mt19937 rng(4242);
  const Batch b = make_batch(rng, 0, 800);
  ASSERT_GT(b.draws.size(), 2u);
  FrameDesc desc;
  desc.width = kW, desc.height = kH;
  const auto once = record_coverage(desc, b.draws, 0, -1, false);
  const auto stepwise = record_coverage(desc, b.draws, 0, -1, false, true);
  EXPECT_GT(once.size(), 10000u);
  EXPECT_EQ(once, stepwise);
}

// The visibility-buffer path (no discard) covers the same samples as the oracle's union.
TEST(RasterCoverage, VisibilityPathCoversOracleUnion) {
  std::mt19937 rng(777);
  const Batch b = make_batch(rng, 0, 800);
  FrameDesc desc;
  desc.width = kW, desc.height = kH;
  raster::Frame frame(desc);
  for (const DrawInput& d : b.draws) frame.add_draw(d);
  frame.prepare();
  std::vector<float> image(kW * kH * 4, -1.0f);
  frame.render(VaryingShader{}, {raster::Target::Format::rgba32f_linear, image.data(), kW * 16});
  std::vector<int> covered(kW * kH, 0);
  for (const DrawInput& d : b.draws)
    for (const OracleSample& s : oracle_rasterize(d, {kW, kH, true})) covered[s.y * kW + s.x] = 1;
  int n = 0;
  for (int i = 0; i < kW * kH; ++i) {
    ASSERT_EQ(image[4 * i + 3], covered[i] ? 1.0f : 0.0f) << "sample " << i % kW << "," << i / kW;
    n += covered[i];
  }
  EXPECT_GT(n, kW * kH / 4);
  EXPECT_EQ(frame.stats().samples_shaded, static_cast<uint64_t>(n));  // each visible sample once
}


// (draw_id + 1, depth, 1) as linear colour: an RGBA32F target at ssaa 1 holds both exactly.
struct DrawAndDepthShader {
  void shade(const raster::PixelBatch& b, F8 rgb[3]) const {
    rgb[0] = to_float(I8(static_cast<int32_t>(b.draw + 1)));
    rgb[1] = b.depth;
    rgb[2] = F8(1.0f);
  }
};

// The visible samples of `draws` (depth tested, submission order), RGBA32F, alpha 0 where empty.
std::vector<float> render_visible(const std::vector<DrawInput>& draws) {
  FrameDesc desc;
  desc.width = kW, desc.height = kH;
  raster::Frame frame(desc);
  for (const DrawInput& d : draws) frame.add_draw(d);
  frame.prepare();
  std::vector<float> image(kW * kH * 4, 0.0f);
  frame.render(DrawAndDepthShader{}, {raster::Target::Format::rgba32f_linear, image.data(), kW * 16});
  return image;
}

// With the depth test, the raster pass skips 8x8 blocks and whole triangles behind its
// hierarchical depth (raster/depth_bound.h): that must not change what a sample shows. Oracle:
// each triangle drawn alone (nothing in front: nothing skipped) gives its samples and their exact
// float depths; a sample of all of them drawn together must show the greatest of those depths
// and, among the triangles at it, the last drawn (the test is >=). The hard cases of
// random_triangle (clipped, perspective, huge, slivers) at random depths.
TEST(RasterCoverage, VisibilityOfOverlappingTrianglesIsTheCompositeOfEachDrawnAlone) {
  std::mt19937 rng(31337);
  const Batch b = make_batch(rng, 0, 600);
  std::vector<float> best_depth(kW * kH, -INFINITY), best_draw(kW * kH, 0.0f);
  int hidden = 0;
  for (const DrawInput& d : b.draws) {
    const std::vector<float> alone = render_visible({d});
    for (int p = 0; p < kW * kH; ++p) {
      if (alone[4 * p + 3] == 0.0f) continue;
      if (alone[4 * p + 1] >= best_depth[p]) {
        best_depth[p] = alone[4 * p + 1], best_draw[p] = alone[4 * p];
      } else {
        ++hidden;
      }
    }
  }
  const std::vector<float> all = render_visible(b.draws);
  for (int p = 0; p < kW * kH; ++p) {
    ASSERT_EQ(all[4 * p + 3], best_draw[p] != 0.0f ? 1.0f : 0.0f) << "sample " << p % kW << "," << p / kW;
    if (best_draw[p] == 0.0f) continue;
    ASSERT_EQ(all[4 * p], best_draw[p]) << "sample " << p % kW << "," << p / kW;
    ASSERT_EQ(all[4 * p + 1], best_depth[p]) << "sample " << p % kW << "," << p / kW;
  }
  EXPECT_GT(hidden, 100000);  // triangles really are behind others
}

}  // namespace
}  // namespace specula::test

// Resolve: the sRGB8 table is exact against the double-precision formula; ssaa averages the
// samples of each pixel; RGBA8 alpha and background; each pixel gets its own samples' colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "raster/frame.h"
#include "raster/srgb.h"
#include "tests/support/oracle_rasterizer.h"

namespace specula::test {
namespace {

using raster::encode_srgb8;

int exact(float x) {  // floor(255 srgb(x) + 1/2) in double, straight from IEC 61966-2-1
  if (!(x > 0.0f)) return 0;
  if (x >= 1.0f) return 255;
  const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(static_cast<double>(x), 1.0 / 2.4) - 0.055;
  return static_cast<int>(std::floor(255.0 * s + 0.5));
}

TEST(RasterResolve, SrgbTableIsExactOnEveryCodeBoundaryAndASweep) {
  // A sweep over every 512th float in [0, 1].
  for (uint32_t bits = 0; bits <= 0x3f800000u; bits += 512) {
    const float x = std::bit_cast<float>(bits);
    ASSERT_EQ(encode_srgb8(x), exact(x)) << x;
  }
  // Around every code boundary: find it by bisection, check 64 floats either side.
  for (int k = 1; k < 256; ++k) {
    uint32_t lo = 0, hi = 0x3f800000u;
    while (hi - lo > 1) {
      const uint32_t mid = lo + (hi - lo) / 2;
      (exact(std::bit_cast<float>(mid)) >= k ? hi : lo) = mid;
    }
    for (uint32_t b = hi - 64; b < hi + 64; ++b) {
      const float x = std::bit_cast<float>(b);
      ASSERT_EQ(encode_srgb8(x), exact(x)) << "near code " << k << ": " << x;
    }
  }
  EXPECT_EQ(encode_srgb8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(encode_srgb8(-1.0f), 0);
  EXPECT_EQ(encode_srgb8(-0.0f), 0);
  EXPECT_EQ(encode_srgb8(std::numeric_limits<float>::denorm_min()), 0);
  EXPECT_EQ(encode_srgb8(1.0f), 255);
  EXPECT_EQ(encode_srgb8(7.0f), 255);
  EXPECT_EQ(encode_srgb8(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(encode_srgb8(0.5f), 188);  // 255 * 0.735357 = 187.52: the well-known value
}

// Every float from well below the first code boundary (1.5e-4; the 90 % of [0, 1]'s floats
// under it are in the coarse sweep) to 1 through the eight-lane encoder, against codes counted
// from boundaries this test finds itself by bisection against exact(); then a coarse sweep of
// all bit patterns (zero, subnormals, negatives, NaNs, infinities, above 1), lanes and scalar.
TEST(RasterResolve, SrgbLanesAreExactOnEveryFloatInTheUnitInterval) {
  uint32_t boundary[257];  // bits of the smallest float with code >= k; [256] past 1.0
  boundary[0] = 0, boundary[256] = UINT32_MAX;
  for (int k = 1; k < 256; ++k) {
    uint32_t lo = 0, hi = 0x3f800000u;
    while (hi - lo > 1) {
      const uint32_t mid = lo + (hi - lo) / 2;
      (exact(std::bit_cast<float>(mid)) >= k ? hi : lo) = mid;
    }
    boundary[k] = hi;
  }
  const raster::Srgb8Encoder srgb8;
  alignas(32) int32_t bits[8], codes[8];
  int code = 0;
  uint64_t wrong = 0;
  for (uint32_t b = (boundary[1] - (1u << 20)) & ~7u; b <= 0x3f800000u; b += 8) {
    for (int i = 0; i < 8; ++i) bits[i] = static_cast<int32_t>(b + i);
    srgb8(as_float(I8::load(bits))).store(codes);
    for (int i = 0; i < 8; ++i) {
      while (b + i >= boundary[code + 1]) ++code;
      wrong += codes[i] != (b + i < 0x3f800000u ? code : 255);
    }
  }
  EXPECT_EQ(wrong, 0u);
  for (uint64_t b = 0; b <= UINT32_MAX; b += 4099 * 8) {
    for (int i = 0; i < 8; ++i) bits[i] = static_cast<int32_t>(b + 509 * i);
    srgb8(as_float(I8::load(bits))).store(codes);
    for (int i = 0; i < 8; ++i) {
      const float x = std::bit_cast<float>(bits[i]);
      ASSERT_EQ(codes[i], exact(x)) << x;
      ASSERT_EQ(srgb8(x), exact(x)) << x;
    }
  }
}

struct ConstantShader {
  void shade(const raster::PixelBatch&, F8 rgb[3]) const {
    rgb[0] = F8(1.0f), rgb[1] = F8(0.5f), rgb[2] = F8(0.25f);
  }
};

// With a constant colour c and background b, a pixel resolves to f c + (1 - f) b where f is the
// fraction of its ssaa x ssaa samples the oracle says are covered.
TEST(RasterResolve, SsaaAveragesCoveredFractionWithBackground) {
  constexpr int kW = 70, kH = 45;
  const std::vector<glm::vec4> clip = {{-0.83f, -0.71f, 0, 1}, {0.92f, -0.33f, 0, 1}, {-0.1f, 0.87f, 0, 1}};
  const std::vector<uint32_t> indices = {0, 1, 2};
  raster::DrawInput d;
  d.positions = clip, d.indices = indices, d.cull = raster::CullMode::none;
  const glm::vec4 bg(0.125f, 0.0f, 0.75f, 0.5f);
  for (const int s : {1, 2, 4}) {
    raster::FrameDesc desc;
    desc.width = kW, desc.height = kH, desc.ssaa = s, desc.background = bg;
    raster::Frame frame(desc);
    frame.add_draw(d);
    frame.prepare();
    std::vector<float> image(kW * kH * 4);
    frame.render(ConstantShader{}, {raster::Target::Format::rgba32f_linear, image.data(), kW * 16});
    const std::vector<int> cov = oracle_coverage_count(d, {kW * s, kH * s, true});
    int partial = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        int n = 0;
        for (int j = 0; j < s; ++j)
          for (int i = 0; i < s; ++i) n += cov[(y * s + j) * kW * s + x * s + i];
        const double f = static_cast<double>(n) / (s * s);
        partial += n > 0 && n < s * s;
        const glm::vec4 c(1.0f, 0.5f, 0.25f, 1.0f);
        for (int ch = 0; ch < 4; ++ch)
          ASSERT_NEAR(image[4 * (y * kW + x) + ch], f * c[ch] + (1 - f) * bg[ch], 1e-6)
              << "ssaa " << s << " pixel " << x << "," << y << " channel " << ch;
      }
    if (s > 1) {
      EXPECT_GT(partial, 50);
    }
  }
}

TEST(RasterResolve, Rgba8WritesSrgbCodesAndCoverageAlphaWithinStride) {
  constexpr int kW = 33, kH = 21, kStride = kW * 4 + 12;
  const std::vector<glm::vec4> clip = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}};
  const std::vector<uint32_t> indices = {0, 1, 2};
  raster::DrawInput d;
  d.positions = clip, d.indices = indices, d.cull = raster::CullMode::none;
  raster::FrameDesc desc;
  desc.width = kW, desc.height = kH, desc.background = {0.0f, 0.2f, 1.0f, 0.0f};
  raster::Frame frame(desc);
  frame.add_draw(d);
  frame.prepare();
  std::vector<uint8_t> image(kStride * kH, 0xab);
  frame.render(ConstantShader{}, {raster::Target::Format::rgba8_srgb, image.data(), kStride});
  const std::vector<int> cov = oracle_coverage_count(d, {kW, kH, true});
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const uint8_t* p = &image[y * kStride + 4 * x];
      if (cov[y * kW + x]) {
        const int want[4] = {255, encode_srgb8(0.5f), encode_srgb8(0.25f), 255};
        for (int c = 0; c < 4; ++c) ASSERT_EQ(p[c], want[c]) << x << "," << y;
      } else {
        const int want[4] = {0, encode_srgb8(0.2f), 255, 0};
        for (int c = 0; c < 4; ++c) ASSERT_EQ(p[c], want[c]) << x << "," << y;
      }
    }
    for (int b = kW * 4; b < kStride; ++b) ASSERT_EQ(image[y * kStride + b], 0xab) << "padding written";
  }
}

// Writes the sample position and the depth it was shaded with: which sample a colour came from.
struct PositionDepthShader {
  void shade(const raster::PixelBatch& b, F8 rgb[3]) const {
    rgb[0] = to_float(b.x), rgb[1] = to_float(b.y), rgb[2] = b.depth;
  }
};

// Many small triangles in several draws, overlapping at distinct constant depths, on an image of
// partial tiles: every pixel gets exactly the colours of its own visible samples (the shading
// pass lists, sorts by draw and batches samples of many triangles; at ssaa 1 the colours are
// stored packed and unpacked by the resolve), and each sample is shaded with the depth of the
// triangle the oracle says is nearest there.
TEST(RasterResolve, EachPixelGetsTheColourOfItsOwnVisibleSamples) {
  constexpr int kW = 150, kH = 97, kDraws = 10, kPerDraw = 8;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-1.1f, 1.1f), size(0.05f, 0.4f);
  std::vector<int> depth_rank(kDraws * kPerDraw);
  for (int i = 0; i < kDraws * kPerDraw; ++i) depth_rank[i] = i;
  std::shuffle(depth_rank.begin(), depth_rank.end(), rng);
  std::vector<std::vector<glm::vec4>> clip(kDraws);
  std::vector<uint32_t> indices;
  for (uint32_t k = 0; k < 3 * kPerDraw; ++k) indices.push_back(k);
  std::vector<raster::DrawInput> draws(kDraws);
  for (int d = 0; d < kDraws; ++d) {
    for (int t = 0; t < kPerDraw; ++t) {
      const float x = pos(rng), y = pos(rng), sx = size(rng), sy = size(rng);
      const float z = -0.9f + 0.02f * static_cast<float>(depth_rank[d * kPerDraw + t]);
      clip[d].insert(clip[d].end(), {{x, y, z, 1}, {x + sx, y + 0.3f * sy, z, 1}, {x + 0.2f * sx, y + sy, z, 1}});
    }
    draws[d].positions = clip[d], draws[d].indices = indices, draws[d].cull = raster::CullMode::none;
    draws[d].draw_id = static_cast<uint32_t>(d);
  }
  for (const int s : {1, 2}) {
    const int gw = kW * s, gh = kH * s;
    // Per sample: the oracle's nearest depth (reversed-Z: greatest), -1 where nothing covers it.
    std::vector<double> nearest(static_cast<std::size_t>(gw) * gh, -1.0);
    for (const raster::DrawInput& d : draws)
      for (const OracleSample& o : oracle_rasterize(d, {gw, gh, true}))
        nearest[o.y * gw + o.x] = std::max(nearest[o.y * gw + o.x], o.depth);
    raster::FrameDesc desc;
    desc.width = kW, desc.height = kH, desc.ssaa = s;
    raster::Frame frame(desc);
    for (const raster::DrawInput& d : draws) frame.add_draw(d);
    frame.prepare();
    std::vector<float> image(kW * kH * 4);
    frame.render(PositionDepthShader{}, {raster::Target::Format::rgba32f_linear, image.data(), kW * 16});
    int covered_pixels = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        double want[4] = {0, 0, 0, 0};  // background 0: the covered samples' sum / s^2
        for (int j = 0; j < s; ++j)
          for (int i = 0; i < s; ++i) {
            const double depth = nearest[(y * s + j) * gw + x * s + i];
            if (depth < 0) continue;
            want[0] += x * s + i, want[1] += y * s + j, want[2] += depth, want[3] += 1;
          }
        covered_pixels += want[3] > 0;
        for (int ch = 0; ch < 4; ++ch)
          ASSERT_NEAR(image[4 * (y * kW + x) + ch], want[ch] / (s * s), ch == 2 ? 1e-6 : 1e-4)
              << "ssaa " << s << " pixel " << x << "," << y << " channel " << ch;
      }
    EXPECT_GT(covered_pixels, kW * kH / 4);
  }
}

}  // namespace
}  // namespace specula::test

// cos^n with n per lane (cosn::PreparedRange): a lane gives the per-n Prepared's bits where the
// method uses the same formula, the range bound holds against the double reference on dense
// samples of (x, n), lanes with different n in one call, clamping of n to the range, the span
// form, and the methods that cannot take n per lane refuse.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "shading/cosn/cosn.h"
#include "tests/cosn_grid.h"

namespace specula::cosn {
namespace {

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

std::vector<const Method*> varying_methods() {
  std::vector<const Method*> v;
  for (const Method* m : all_methods())
    if (m->supports_varying_n()) v.push_back(m);
  return v;
}

bool same_formula_per_lane(std::string_view name) {
  return name != "exp2-poly-fast" && name != "exp2-poly-mid" && name != "exp2-poly-precise";
}

// Exponents (floats) that the per-lane and per-n forms are compared at, eight different ones per
// call: the short-path switch of exp2-poly (1/4), integers and fractions, the ends of [0, 10000].
const float kExponents[] = {0.0f,  0.1f,   0.25f,  1.0f,   2.0f,   7.5f,   32.0f, 100.3f,
                            511.0f, 1000.0f, 4096.0f, 10000.0f, 0.7f, 13.0f, 257.25f, 3.0f};

TEST(CosnRange, PerLaneResultsEqualPerExponentResultsBitForBit) {
  const std::vector<float> xs = test::cosn_grid(4096, 0x1p-12f);
  for (bool ftz : {false, true}) {
    ScopedFlushDenormals mode(ftz);
    for (const Method* m : varying_methods()) {
      const PreparedRange range = prepare_range(*m, 0.0, 10000.0);
      std::vector<Prepared> per_n;
      for (float n : kExponents) per_n.push_back(prepare(*m, n));
      for (int shift = 0; shift < 16; shift += 8) {  // lane l gets kExponents[shift + l]
        alignas(32) float ns[8];
        for (int l = 0; l < 8; ++l) ns[l] = kExponents[shift + l];
        for (std::size_t i = 0; i < xs.size(); ++i) {
          const float x = xs[i];
          const F8 y = eval(range, F8(x), F8::load(ns));
          for (int l = 0; l < 8; ++l) {
            const float expected = eval(per_n[shift + l], F8(x))[0];
            if (same_formula_per_lane(m->name) || expected != 0.0f) {
              ASSERT_EQ(bits(y[l]), bits(expected))
                  << m->name << " x = " << x << " n = " << ns[l] << (ftz ? " FTZ" : " IEEE");
            } else {
              // exp2-poly's per-n short path zeroes below its threshold x0, where the general
              // path gives values just above 2^-24 (x0 covers the relative error of t near -24).
              ASSERT_LT(y[l], 0x1p-23f) << m->name << " x = " << x << " n = " << ns[l];
            }
          }
        }
      }
    }
  }
}

TEST(CosnRange, RangeBoundHoldsOnDenseSamplesOfXAndN) {
  ScopedFlushDenormals ftz(true);
  const std::vector<float> xs = test::cosn_grid(2048, 0x1p-13f);
  const double ranges[][2] = {{0.0, 1.0}, {1.0, 8.0}, {8.0, 1000.0}, {2.0, 2.0}, {100.0, 10000.0},
                              {0.0, 10000.0}};
  std::mt19937 rng(19);
  for (const Method* m : varying_methods()) {
    for (const auto& r : ranges) {
      const PreparedRange range = prepare_range(*m, r[0], r[1]);
      EXPECT_EQ(range.bound_kind(), m->bound_kind);
      ASSERT_GT(range.bound, 0.0);
      // n spread evenly in log(1 + n), so that small n are drawn from wide ranges too.
      std::uniform_real_distribution<double> spread(std::log1p(range.n_lo), std::log1p(range.n_hi));
      auto pick = [&](std::mt19937& g) {
        return std::clamp(static_cast<float>(std::expm1(spread(g))), range.n_lo, range.n_hi);
      };
      double worst = 0.0;
      for (int s = 0; s < 48; ++s) {
        alignas(32) float ns[8];
        for (int l = 0; l < 8; ++l) ns[l] = s == 0 ? (l % 2 ? range.n_hi : range.n_lo) : pick(rng);
        for (float x : xs) {
          const F8 y = eval(range, F8(x), F8::load(ns));
          for (int l = 0; l < 8; ++l) {
            const double e = std::abs(double(y[l]) - reference(x, ns[l]));
            worst = std::max(worst, e);
            ASSERT_LE(e, range.bound) << m->name << " range [" << r[0] << ", " << r[1]
                                      << "] x = " << x << " n = " << ns[l];
          }
        }
      }
      // The bound is not vacuous: within a factor of 100 of what the samples show.
      if (worst > 1e-6) {
        EXPECT_LT(range.bound, 100.0 * worst) << m->name << " range [" << r[0] << ", " << r[1] << "]";
      }
    }
  }
}

TEST(CosnRange, ZeroBelowHoldsForEveryExponentOfTheRange) {
  ScopedFlushDenormals ieee(false);
  for (const Method* m : varying_methods()) {
    const PreparedRange range = prepare_range(*m, 64.0, 2000.0);
    if (range.zero_below == 0.0f) continue;
    for (float n : {64.0f, 65.5f, 300.0f, 2000.0f}) {
      EXPECT_EQ(eval(range, F8(range.zero_below), F8(n))[0], 0.0f) << m->name << " n = " << n;
    }
    EXPECT_GT(eval(range, F8(std::nextafter(range.zero_below, 2.0f)), F8(64.0f))[0], 0.0f)
        << m->name << ": the largest such x";
  }
}

TEST(CosnRange, ExponentsOutsideTheRangeAreClampedToIt) {
  for (const Method* m : varying_methods()) {
    const PreparedRange range = prepare_range(*m, 40.0, 8.0);  // either order
    EXPECT_EQ(range.n_lo, 8.0f);
    EXPECT_EQ(range.n_hi, 40.0f);
    const float x = 0.97f;
    const float at_lo = eval(range, F8(x), F8(8.0f))[0], at_hi = eval(range, F8(x), F8(40.0f))[0];
    EXPECT_EQ(eval(range, F8(x), F8(1.0f))[0], at_lo) << m->name;
    EXPECT_EQ(eval(range, F8(x), F8(std::numeric_limits<float>::quiet_NaN()))[0], at_lo) << m->name;
    EXPECT_EQ(eval(range, F8(x), F8(5000.0f))[0], at_hi) << m->name;
    const PreparedRange clamped = prepare_range(*m, -5.0, 1e9);
    EXPECT_EQ(clamped.n_lo, 0.0f);
    EXPECT_EQ(clamped.n_hi, 10000.0f);
  }
}

TEST(CosnRange, SpanFormMatchesLanesForEveryTail) {
  std::vector<float> xs, ns;
  for (int i = 0; i < 37; ++i) {
    xs.push_back(1.0f - std::exp2(-0.4f * i));
    ns.push_back(kExponents[i % 16]);
  }
  for (const Method* m : varying_methods()) {
    const PreparedRange range = prepare_range(*m, 0.0, 10000.0);
    for (std::size_t count = 0; count <= xs.size(); ++count) {
      std::vector<float> y(count, -1.0f);
      eval(range, std::span<const float>(xs.data(), count), std::span<const float>(ns.data(), count),
           std::span<float>(y));
      for (std::size_t i = 0; i < count; ++i)
        ASSERT_EQ(bits(y[i]), bits(eval(range, F8(xs[i]), F8(ns[i]))[0])) << m->name << " i = " << i;
    }
    std::vector<float> y(3);
    EXPECT_THROW(eval(range, std::span<const float>(xs.data(), 3), std::span<const float>(ns.data(), 2),
                      std::span<float>(y)),
                 std::invalid_argument);
  }
}

TEST(CosnRange, MethodsWithoutPerLaneExponentRefuse) {
  for (const Method* m : all_methods()) {
    if (m->supports_varying_n()) continue;
    EXPECT_THROW(prepare_range(*m, 1.0, 2.0), std::invalid_argument) << m->name;
  }
  for (std::string_view name : {"exact", "pow-float", "square-multiply", "exp2-poly-fast",
                                "exp2-poly-mid", "exp2-poly-precise", "limit", "limit-corrected",
                                "limit-k4", "limit-k8", "schlick"})
    EXPECT_TRUE(find_method(name)->supports_varying_n()) << name;
  EXPECT_FALSE(find_method("table")->supports_varying_n());
  EXPECT_FALSE(find_method("sg")->supports_varying_n());
}

}  // namespace
}  // namespace specula::cosn

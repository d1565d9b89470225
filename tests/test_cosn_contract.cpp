// The cosn contract (docs/design.md, cosn.h) on special inputs, for every method: finite results in
// [0, 1]; 0 for x <= 0, -0 and NaN; 1 for x >= 1 and +inf when n > 0; results below 2^-24 are 0;
// n clamped to [0, 10000], fractional n and n in [0, 1) included; IEEE and FTZ/DAZ modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <vector>

#include "shading/cosn/cosn.h"

namespace specula::cosn {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
const double kExponents[] = {0.0, 1e-3, 0.25, 0.5, 0.999, 1.0, 1.5, 2.0, 7.3, 64.0,
                             1000.0, 4096.5, 10000.0, 20000.0, -3.0, std::nan("")};

void check_contract(const Method& m, double n) {
  const Prepared p = prepare(m, n);
  const float special[] = {-0.0f, 0.0f, -1.0f, -kInf, std::nanf(""), -std::nanf(""),
                           0x1p-149f, 0x1p-130f, 0x1.fffffep-127f, 0x1p-126f,
                           1.0f, 1.5f, kInf, 3e38f, 0.5f, 0.999f, 1e-20f, 0.9999999f};
  for (float x : special) {
    const float y = eval(p, F8(x))[0];
    SCOPED_TRACE(::testing::Message() << m.name << " n=" << n << " x=" << x << " -> " << y);
    EXPECT_TRUE(std::isfinite(y));
    EXPECT_GE(y, 0.0f);
    EXPECT_LE(y, 1.0f);
    EXPECT_TRUE(y == 0.0f || y >= 0x1p-24f) << "result below 2^-24 not flushed";
    if (!(x > 0.0f)) {
      EXPECT_EQ(y, 0.0f);
    }
    if (x >= 1.0f) {
      EXPECT_EQ(y, 1.0f);
    }
  }
  EXPECT_GE(p.n, 0.0f);
  EXPECT_LE(p.n, 10000.0f);
}

TEST(CosnContract, SpecialInputsGiveFiniteResultsInUnitIntervalIeee) {
  ScopedFlushDenormals ieee(false);
  for (const Method* m : all_methods())
    for (double n : kExponents) check_contract(*m, n);
}

TEST(CosnContract, SpecialInputsGiveFiniteResultsInUnitIntervalFtz) {
  ScopedFlushDenormals ftz(true);
  for (const Method* m : all_methods())
    for (double n : kExponents) check_contract(*m, n);
}

TEST(CosnContract, LanesAreIndependent) {
  // Mixed special and ordinary inputs in one register give the same per-lane results.
  alignas(32) const float xs[8] = {0.5f, std::nanf(""), 0.9f, -1.0f, kInf, 0.99f, 0x1p-140f, 1.0f};
  for (const Method* m : all_methods()) {
    const Prepared p = prepare(*m, 12.5);
    const F8 y = eval(p, F8::load(xs));
    for (int i = 0; i < 8; ++i) EXPECT_EQ(y[i], eval(p, F8(xs[i]))[0]) << m->name << " lane " << i;
  }
}

// Methods that return their polynomial's value without a min(y, 1) (the exp2-poly short path
// relies on P(0) < 1 and P increasing) stay <= 1 on every float where t = n log2 x is in
// [-1/2, 0], the only range where the result can reach 1.
TEST(CosnContract, ResultsStayAtMostOneOnEveryFloatJustBelowOne) {
  for (const Method* m : all_methods()) {
    if (m->name == "exact" || m->name == "pow-float") continue;  // slow, and rounded from double
    for (double n : {0.25, 3.0, 1000.0, 10000.0}) {
      const Prepared p = prepare(*m, n);
      std::vector<float> xs;
      for (float x = std::max(0.5f, static_cast<float>(std::exp2(-0.5 / n))); x < 1.0f;
           x = std::nextafter(x, 2.0f))
        xs.push_back(x);
      std::vector<float> ys(xs.size());
      eval(p, xs, ys);
      const float worst = *std::max_element(ys.begin(), ys.end());
      EXPECT_LE(worst, 1.0f) << m->name << " n = " << n;
    }
  }
}

TEST(CosnContract, ResultsNearTheFlushThresholdAreZeroOrAtLeastTwoToTheMinus24) {
  // Every float x around the true threshold (2^-24)^(1/n), where x^n passes 2^-24: results
  // there are 0 or >= 2^-24 (exp2-poly's short path keeps results only from a threshold x0 it
  // chooses so that no kept result falls below 2^-24) and within the method's bound.
  ScopedFlushDenormals ieee(false);
  const double exponents[] = {0.25, 0.7, 1.0, 3.3, 32.0, 1000.0, 10000.0};
  for (const Method* m : all_methods())
    for (double n : exponents) {
      const Prepared p = prepare(*m, n);
      const double threshold = std::pow(0x1p-24, 1.0 / n);
      // x^n from about 2^-24 / 1.02 to 2^-24 * 1.02, in at most ~4000 steps of whole floats.
      const float lo = static_cast<float>(threshold * (1.0 - 0.02 / std::max(n, 1.0)));
      const float hi = static_cast<float>(threshold * (1.0 + 0.02 / std::max(n, 1.0)));
      const double floats = static_cast<double>(std::bit_cast<int32_t>(hi) - std::bit_cast<int32_t>(lo));
      const int32_t step = std::max(1, static_cast<int>(floats / 4000.0));
      for (int32_t b = std::bit_cast<int32_t>(lo); b <= std::bit_cast<int32_t>(hi); b += step) {
        const float x = std::bit_cast<float>(b);
        const float y = eval(p, F8(x))[0];
        const double exact = std::pow(static_cast<double>(x), n);
        ASSERT_TRUE(y == 0.0f || y >= 0x1p-24f)
            << m->name << " n=" << n << " x=" << x << " -> " << y << " (exact " << exact << ")";
        ASSERT_LE(std::fabs(y - exact), p.bound) << m->name << " n=" << n << " x=" << x;
      }
    }
}

// Prepared::zero_below: eval is 0 on all of [0, zero_below] (every float just below it, and
// log-spaced down to FLT_MIN), in IEEE and FTZ/DAZ modes; the region is the largest (the next
// float up is not 0); exact and pow-float state it where x^n crosses the flush, 2^(-24/n).
void check_zero_region(const Method& m, double n) {
  const Prepared p = prepare(m, n);
  const float z = p.zero_below;
  SCOPED_TRACE(::testing::Message() << m.name << " n=" << n << " zero_below=" << z);
  ASSERT_GE(z, 0.0f);
  ASSERT_LT(z, 1.0f);
  if (z == 0.0f) return;
  ASSERT_GE(z, std::numeric_limits<float>::min());
  EXPECT_NE(eval(p, F8(std::nextafter(z, 1.0f)))[0], 0.0f) << "region not the largest";
  float x = z;
  for (int i = 0; i < 4096; ++i, x = std::nextafter(x, 0.0f))
    ASSERT_EQ(eval(p, F8(x))[0], 0.0f) << "x=" << x;
  const double decades = std::log2(z / std::numeric_limits<float>::min());
  for (int i = 0; i <= 4096; ++i) {
    const float xl = static_cast<float>(z * std::exp2(-decades * i / 4096.0));
    ASSERT_EQ(eval(p, F8(xl))[0], 0.0f) << "x=" << xl;
  }
}

TEST(CosnContract, ZeroRegionIsZeroAndMaximal) {
  const double exponents[] = {0.0, 0.1, 0.25, 1.0, 7.3, 16.0, 32.0, 500.0, 1000.0, 10000.0};
  for (bool ftz : {false, true}) {
    ScopedFlushDenormals mode(ftz);
    for (const Method* m : all_methods())
      for (double n : exponents) check_zero_region(*m, n);
  }
}

TEST(CosnContract, ExactMethodsStateTheirZeroRegionAtTheFlush) {
  for (const char* name : {"exact", "pow-float"})
    for (double n : {1.0, 8.0, 32.0, 1000.0}) {
      const double flush = std::pow(0x1p-24, 1.0 / n);
      const float z = prepare(*find_method(name), n).zero_below;
      EXPECT_NEAR(z, flush, 2e-7 * flush) << name << " n=" << n;
    }
  // n = 0.1: 2^-240 is below every float, so no region can be stated.
  EXPECT_EQ(prepare(*find_method("pow-float"), 0.1).zero_below, 0.0f);
  // limit-k4 at n = 32: the base 1 - 2 (1 - x) is clamped to 0 for x <= 1/2, and its 16th power
  // flushes up to about x = 1 - (1 - 2^-1.5) / 2 = 0.677 (the complement form rounds 1 - d to
  // multiples of 2^-24, which moves the region's end down to ~0.669).
  const float k4 = prepare(*find_method("limit-k4"), 32).zero_below;
  EXPECT_GT(k4, 0.66f);
  EXPECT_LT(k4, 0.678f);
}

TEST(CosnContract, ExponentIsClampedToTenThousand) {
  for (const Method* m : all_methods()) {
    EXPECT_EQ(prepare(*m, 20000).n, 10000.0f) << m->name;
    EXPECT_EQ(prepare(*m, -5).n, 0.0f) << m->name;
    EXPECT_EQ(prepare(*m, 20000).bound, prepare(*m, 10000).bound) << m->name;
  }
}

TEST(CosnContract, RegistryFindsEveryMethodByName) {
  EXPECT_GE(all_methods().size(), 12u);
  for (const Method* m : all_methods()) {
    EXPECT_EQ(find_method(m->name), m);
    EXPECT_FALSE(m->formula.empty());
    EXPECT_FALSE(m->source.empty());
    EXPECT_GT(m->nominal_ns, 0.0);
  }
  EXPECT_EQ(find_method("no-such-method"), nullptr);
}

}  // namespace
}  // namespace specula::cosn

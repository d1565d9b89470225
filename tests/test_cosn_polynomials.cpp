// The component bounds the certified exp2-poly bounds are built from: the float evaluation of
// each log2 polynomial over EVERY float of its reduced range [sqrt(1/2), sqrt(2)), and of each
// exp2 polynomial on a dense grid of [-1/2, 1/2], stay within the script's exact-arithmetic
// error plus the 2u slack (detail::kPolySlack) the bounds add.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shading/cosn/cosn_coefficients.h"
#include "shading/cosn/exp2_log2.h"

namespace specula::cosn {
namespace {
namespace k = coefficients;
constexpr double kSlack = detail::kPolySlack;

template <std::size_t N>
double log2_max_rel_error(const float (&q)[N]) {
  double worst = 0.0;
  alignas(32) float m[8];
  float x = std::sqrt(0.5f);
  const float end = std::sqrt(2.0f);
  while (x < end) {
    for (float& v : m) {
      v = x < end ? x : 1.5f;
      x = std::nextafter(x, 2.0f);
    }
    const F8 y = detail::log2_poly(F8::load(m), q);
    for (int i = 0; i < 8; ++i) {
      const double exact = std::log2(static_cast<double>(m[i]));
      if (exact != 0.0) worst = std::max(worst, std::abs(y[i] / exact - 1.0));
    }
  }
  return worst;
}

// max over f in [-1/2, 1/2] (2^18 + 1 points) of error(P(f) in float lanes, f).
template <std::size_t N, class Error>
double exp2_max_error(const float (&p)[N], Error error) {
  double worst = 0.0;
  constexpr int kPoints = 1 << 18;
  for (int i = 0; i <= kPoints; i += 8) {
    alignas(32) float f[8];
    for (int l = 0; l < 8; ++l) f[l] = static_cast<float>(-0.5 + static_cast<double>(i + l) / kPoints);
    const F8 y = detail::horner(p, F8::load(f));
    for (int l = 0; l < 8; ++l) worst = std::max(worst, error(static_cast<double>(y[l]), static_cast<double>(f[l])));
  }
  return worst;
}

template <std::size_t N>
double exp2_max_rel_error(const float (&p)[N]) {
  return exp2_max_error(p, [](double y, double f) { return std::abs(y / std::exp2(f) - 1.0); });
}

// max W(f) |P(f) - 2^f| of the float evaluation, W = 1 for f <= 0 and 1/2 for f > 0 (kExp2C*).
template <std::size_t N>
double exp2_max_weighted_error(const float (&p)[N]) {
  return exp2_max_error(p, [](double y, double f) {
    return (f <= 0.0 ? 1.0 : 0.5) * std::abs(y - std::exp2(f));
  });
}

TEST(CosnPolynomials, Log2RelativeErrorWithinFittedBoundOnEveryFloat) {
  EXPECT_LE(log2_max_rel_error(k::kLog2Q2), k::kLog2Q2RelError + kSlack);
  EXPECT_LE(log2_max_rel_error(k::kLog2Q4), k::kLog2Q4RelError + kSlack);
  EXPECT_LE(log2_max_rel_error(k::kLog2Q7), k::kLog2Q7RelError + kSlack);
}

TEST(CosnPolynomials, Exp2RelativeErrorWithinFittedBound) {
  EXPECT_LE(exp2_max_rel_error(k::kExp2P3), k::kExp2P3RelError + kSlack);
  EXPECT_LE(exp2_max_rel_error(k::kExp2P4), k::kExp2P4RelError + kSlack);
  EXPECT_LE(exp2_max_rel_error(k::kExp2P5), k::kExp2P5RelError + kSlack);
}

TEST(CosnPolynomials, ConstrainedExp2WeightedErrorWithinFittedBound) {
  EXPECT_LE(exp2_max_weighted_error(k::kExp2C3), k::kExp2C3WeightedError + kSlack);
  EXPECT_LE(exp2_max_weighted_error(k::kExp2C5), k::kExp2C5WeightedError + kSlack);
}

// The exp2-poly short path returns exactly 1 at x = 1 and at most 1 for f in [-1/2, 0] (the last
// Horner step is fma(R(f), f, 1) with R > 0 and f <= 0).
template <std::size_t N>
void expect_one_at_zero_and_at_most_one_below(const float (&p)[N]) {
  EXPECT_EQ(detail::horner(p, F8(0.0f))[0], 1.0f);
  for (int i = 0; i <= 1 << 20; ++i) {
    const float f = -0.5f * static_cast<float>(i) / static_cast<float>(1 << 20);
    ASSERT_LE(detail::horner(p, F8(f))[0], 1.0f) << "f = " << f;
  }
}

TEST(CosnPolynomials, ConstrainedExp2IsOneAtZeroAndAtMostOneBelowZero) {
  expect_one_at_zero_and_at_most_one_below(k::kExp2C3);
  expect_one_at_zero_and_at_most_one_below(k::kExp2C5);
}

TEST(CosnPolynomials, Log2OfSubnormalsAndPowersOfTwoIsExactInTheExponent) {
  for (int e = -149; e <= 0; e += 7) {
    const float x = std::ldexp(1.0f, e);
    EXPECT_NEAR(detail::log2_poly(F8(x), k::kLog2Q7)[0], e, 1e-4) << "x = 2^" << e;
  }
}

}  // namespace
}  // namespace specula::cosn

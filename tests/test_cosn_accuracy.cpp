// Accuracy of every cos^n method against the double reference: the documented max abs error
// (the table in README "cos^n methods" and each method's header) is the assertion, so an
// accuracy regression fails. Also the issue-2 targets that are accuracy properties.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>

#include "shading/cosn/cosn.h"
#include "tests/cosn_grid.h"

namespace specula::cosn {
namespace {

using test::cosn_grid;
using test::cosn_max_error;

const std::vector<float>& grid() {
  static const std::vector<float> xs = cosn_grid(1 << 15, 1.0f / 256);
  return xs;
}

// Documented max abs error per method at n = 0.5, 1, 2, 5, 8, 32, 128, 512, 1000 (measured by
// `specula cosn accuracy` on the full grid, rounded up in the second digit).
constexpr double kN[] = {0.5, 1, 2, 5, 8, 32, 128, 512, 1000};
const std::map<std::string, std::vector<double>>& documented() {
  static const std::map<std::string, std::vector<double>> table = {
      {"exact", {6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8}},
      {"pow-float", {6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8, 6.0e-8}},
      {"square-multiply", {1.6e-7, 6.0e-8, 6.0e-8, 1.4e-7, 9.0e-8, 1.1e-7, 1.4e-7, 1.5e-7, 1.8e-7}},
      {"exp2-poly-precise", {1.4e-7, 1.2e-7, 1.7e-7, 1.7e-7, 1.6e-7, 1.3e-7, 1.5e-7, 1.4e-7, 1.5e-7}},
      {"exp2-poly-mid", {7.2e-5, 7.3e-5, 7.6e-5, 8.3e-5, 8.5e-5, 8.2e-5, 8.1e-5, 8.0e-5, 8.0e-5}},
      {"exp2-poly-fast", {4.3e-4, 5.6e-4, 8.9e-4, 9.0e-4, 9.8e-4, 6.4e-4, 4.8e-4, 4.3e-4, 4.2e-4}},
      {"limit-corrected", {3.8e-1, 6.0e-8, 6.0e-8, 4.2e-3, 9.0e-8, 1.1e-7, 1.4e-7, 1.5e-7, 1.5e-7}},
      {"limit", {5.0e-1, 6.0e-8, 6.0e-8, 1.6e-2, 9.0e-8, 1.1e-7, 1.4e-7, 1.5e-7, 6.5e-6}},
      {"limit-k8", {6.1e-1, 3.7e-1, 1.7e-1, 5.7e-2, 3.5e-2, 7.5e-3, 1.1e-3, 5.3e-4, 7.9e-4}},
      {"limit-k4", {6.1e-1, 3.6e-1, 1.5e-1, 4.1e-2, 1.9e-2, 8.8e-3, 1.6e-2, 1.7e-2, 1.8e-2}},
      {"sg", {2.3e-1, 1.5e-1, 7.0e-2, 2.7e-2, 1.7e-2, 4.0e-3, 9.9e-4, 2.5e-4, 1.3e-4}},
      {"table", {1.6e-2, 6.0e-8, 4.0e-6, 3.6e-5, 8.4e-5, 3.3e-4, 4.9e-4, 5.4e-4, 5.5e-4}},
      {"schlick", {1.4e-1, 6.0e-8, 9.1e-2, 1.6e-1, 1.8e-1, 2.0e-1, 2.1e-1, 2.1e-1, 2.1e-1}},
  };
  return table;
}

TEST(CosnAccuracy, EveryMethodHasADocumentedErrorRow) {
  for (const Method* m : all_methods())
    EXPECT_TRUE(documented().count(std::string(m->name))) << m->name;
}

TEST(CosnAccuracy, MaxErrorWithinDocumentedFigure) {
  for (const Method* m : all_methods()) {
    const auto row = documented().find(std::string(m->name));
    ASSERT_NE(row, documented().end()) << m->name;
    for (std::size_t i = 0; i < std::size(kN); ++i) {
      const auto e = cosn_max_error(prepare(*m, kN[i]), kN[i], grid());
      EXPECT_LE(e.max, row->second[i]) << m->name << " n=" << kN[i] << " at x=" << e.at;
    }
  }
}

// Issue 2: square-and-multiply max abs error <= 2e-5 for integer n <= 1000.
TEST(CosnAccuracy, SquareMultiplyWithin2e5ForIntegerExponents) {
  const Method& m = *find_method("square-multiply");
  const auto xs = cosn_grid(1 << 12, 1.0f / 64);
  std::mt19937 rng(2);
  std::vector<int> ns = {1, 2, 3, 7, 255, 256, 511, 767, 999, 1000};
  for (int i = 0; i < 30; ++i) ns.push_back(std::uniform_int_distribution<int>(1, 1000)(rng));
  for (int n : ns) {
    const auto e = cosn_max_error(prepare(m, n), n, xs);
    EXPECT_LE(e.max, 2e-5) << "n=" << n << " at x=" << e.at;
    EXPECT_LE(prepare(m, n).bound, 2e-5) << "certified bound, n=" << n;
  }
}

// The accurate fast tier: <= 1e-4 for every n in [1, 1000] (random n, fractional too).
TEST(CosnAccuracy, Exp2PolyMidWithin1e4ForEveryExponentUpTo1000) {
  const Method& m = *find_method("exp2-poly-mid");
  const auto xs = cosn_grid(1 << 12, 1.0f / 64);
  std::mt19937 rng(3);
  for (int i = 0; i < 40; ++i) {
    const double n = std::exp(std::uniform_real_distribution<double>(0.0, std::log(1000.0))(rng));
    EXPECT_LE(cosn_max_error(prepare(m, n), n, xs).max, 1e-4) << "n=" << n;
    EXPECT_LE(prepare(m, n).bound, 1e-4) << "n=" << n;
  }
}

TEST(CosnAccuracy, Exp2PolyTiersMeetTheirTargets) {
  EXPECT_LE(prepare(*find_method("exp2-poly-precise"), 100).bound, 1e-6);
  EXPECT_LE(prepare(*find_method("exp2-poly-mid"), 100).bound, 1e-4);
  EXPECT_LE(prepare(*find_method("exp2-poly-fast"), 100).bound, 1.1e-3);
}

TEST(CosnAccuracy, ReferenceFollowsTheCosnRule) {
  EXPECT_EQ(reference(-0.5, 8), 0.0);
  EXPECT_EQ(reference(0.0, 0), 0.0);
  EXPECT_EQ(reference(std::nan(""), 8), 0.0);
  EXPECT_EQ(reference(1.0, 8), 1.0);
  EXPECT_EQ(reference(2.0, 0), 1.0);
  EXPECT_EQ(reference(0.5, 0), 1.0);
  EXPECT_DOUBLE_EQ(reference(0.5, 3), 0.125);
  EXPECT_DOUBLE_EQ(reference(0.5, 20000), std::pow(0.5, 10000));  // n clamped to 10000
  EXPECT_EQ(reference(0.5, -3), 1.0);                              // n clamped to 0
}

}  // namespace
}  // namespace specula::cosn

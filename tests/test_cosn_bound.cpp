// The certified bound of prepare(n) is never below the measured error: for the tabulated n and
// for random fractional n over [0, 10000], every method.
#include <gtest/gtest.h>

#include <random>

#include "shading/cosn/cosn.h"
#include "tests/cosn_grid.h"

namespace specula::cosn {
namespace {

TEST(CosnBound, BoundNeverBelowMeasuredErrorForRandomExponents) {
  const auto xs = test::cosn_grid(1 << 12, 1.0f / 128);
  std::mt19937 rng(7);
  std::vector<double> ns = {0, 0.25, 0.5, 0.999, 1, 2, 3, 5.5, 8, 683, 1000, 1500.25, 10000};
  for (int i = 0; i < 12; ++i)
    ns.push_back(std::exp(std::uniform_real_distribution<double>(-3.0, std::log(10000.0))(rng)));
  for (int i = 0; i < 4; ++i) ns.push_back(std::uniform_real_distribution<double>(0.0, 1.0)(rng));
  for (const Method* m : all_methods()) {
    for (double n : ns) {
      const Prepared p = prepare(*m, n);
      const auto e = test::cosn_max_error(p, n, xs);
      EXPECT_LE(e.max, p.bound) << m->name << " n=" << n << " at x=" << e.at;
      EXPECT_GT(p.bound, 0.0) << m->name;
      EXPECT_LE(p.bound, 1.01) << m->name;
    }
  }
}

TEST(CosnBound, BoundCoversErrorNearTheWorstPointOfTheReference) {
  // Dense in the lobe where x^n falls from 1 to 0, where every method's error peaks.
  for (const Method* m : all_methods()) {
    for (double n : {7.0, 100.5, 777.0}) {
      const Prepared p = prepare(*m, n);
      std::vector<float> xs;
      const double width = 20.0 / n;
      for (int i = 0; i < 4096; ++i)
        xs.push_back(static_cast<float>(1.0 - width * (i + 0.5) / 4096));
      EXPECT_LE(test::cosn_max_error(p, n, xs).max, p.bound) << m->name << " n=" << n;
    }
  }
}

}  // namespace
}  // namespace specula::cosn

// Accuracy of every cos^n method against the double reference, checked against the committed
// table docs/data/cosn_accuracy.csv (`specula cosn accuracy --csv`, the one source of the
// measured figures; the README's table is generated from it by scripts/cosn_tables.py): each
// measured max abs error reproduces on the same grid, and each method's bound is at least its
// measured error. A change that moves any figure fails here until the table is regenerated.
// Also the accuracy targets of the fast methods.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "shading/cosn/accuracy_grid.h"
#include "shading/cosn/cosn.h"
#include "tests/cosn_grid.h"

namespace specula::cosn {
namespace {

using test::cosn_grid;
using test::cosn_max_error;

// A measured figure may move by this much, relative, before the committed table is stale: room
// for another libm's std::pow in the reference and the table's 7 printed digits, far below any
// change of a method.
constexpr double kRelativeSlack = 1e-3;

struct CommittedRow {
  std::string method, bound_kind;
  double n = 0, max_abs_error = 0, bound = 0;
};

std::vector<CommittedRow> committed_table() {
  std::ifstream in(SPECULA_COSN_ACCURACY_CSV);
  EXPECT_TRUE(in) << "cannot read " << SPECULA_COSN_ACCURACY_CSV;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  std::vector<CommittedRow> rows;
  for (std::string row; std::getline(in, row);) {
    std::map<std::string, std::string> field;
    std::stringstream ss(row);
    for (const std::string& name : header) std::getline(ss, field[name], ',');
    rows.push_back({field["method"], field["bound_kind"], std::stod(field["n"]),
                    std::stod(field["max_abs_error"]), std::stod(field["bound"])});
  }
  return rows;
}

TEST(CosnAccuracy, CommittedTableHasARowForEveryMethodAndTabulatedExponent) {
  const auto rows = committed_table();
  std::map<std::string, int> per_method;
  for (const auto& r : rows) {
    EXPECT_NE(find_method(r.method), nullptr) << "the table names an unknown method " << r.method;
    ++per_method[r.method];
  }
  for (const Method* m : all_methods())
    EXPECT_GE(per_method[std::string(m->name)], 9) << m->name << " is missing from the table";
}

TEST(CosnAccuracy, MeasuredMaxErrorReproducesTheCommittedTable) {
  ScopedFlushDenormals ieee(false);  // the table is measured in IEEE mode
  std::vector<float> xs = accuracy_grid();
  while (xs.size() % 8) xs.push_back(1.0f);  // padding: eval(1) = 1 = reference(1), no error
  for (const auto& r : committed_table()) {
    const Method* m = find_method(r.method);
    ASSERT_NE(m, nullptr) << r.method;
    const double measured = cosn_max_error(prepare(*m, r.n), r.n, xs).max;
    EXPECT_NEAR(measured, r.max_abs_error, kRelativeSlack * r.max_abs_error + 1e-12)
        << r.method << " n = " << r.n
        << ": regenerate docs/data/cosn_accuracy.csv and the README (scripts/cosn_tables.py)";
  }
}

TEST(CosnAccuracy, BoundIsAtLeastTheMeasuredErrorAndOfTheMethodsKind) {
  for (const auto& r : committed_table()) {
    const Method* m = find_method(r.method);
    ASSERT_NE(m, nullptr) << r.method;
    const Prepared p = prepare(*m, r.n);
    EXPECT_GE(p.bound, r.max_abs_error) << r.method << " n = " << r.n;
    EXPECT_NEAR(p.bound, r.bound, kRelativeSlack * r.bound) << r.method << " n = " << r.n;
    EXPECT_EQ(r.bound_kind, to_string(m->bound_kind)) << r.method;
  }
}

// square-multiply: max abs error <= 2e-5 for integer n <= 1000 (random n too).
TEST(CosnAccuracy, SquareMultiplyWithin2e5ForIntegerExponents) {
  const Method& m = *find_method("square-multiply");
  const auto xs = cosn_grid(1 << 12, 1.0f / 64);
  std::mt19937 rng(2);
  std::vector<int> ns = {1, 2, 3, 7, 255, 256, 511, 767, 999, 1000};
  for (int i = 0; i < 30; ++i) ns.push_back(std::uniform_int_distribution<int>(1, 1000)(rng));
  for (int n : ns) {
    const auto e = cosn_max_error(prepare(m, n), n, xs);
    EXPECT_LE(e.max, 2e-5) << "n=" << n << " at x=" << e.at;
    EXPECT_LE(prepare(m, n).bound, 2e-5) << "bound, n=" << n;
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

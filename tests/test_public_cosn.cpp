// The public cos^n API (include/specula/cosn.h) as an embedder sees it: this file includes only
// that header, GoogleTest and the standard library. Every method is listed and preparable, bad
// arguments are error values, and each prepared bound holds against reference() on a grid.
#include <specula/cosn.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace {

namespace cosn = specula::cosn;

// 4097 uniform x in [0, 1], plus every float in [1 - 2^-8, 1) (where x^n changes fastest).
std::vector<float> grid() {
  std::vector<float> xs;
  for (int i = 0; i <= 4096; ++i) xs.push_back(static_cast<float>(i) / 4096);
  for (float x = 1.0f - 0x1p-8f; x < 1.0f; x = std::nextafter(x, 2.0f)) xs.push_back(x);
  return xs;
}

TEST(PublicCosn, EveryMethodIsListedDescribedAndPreparable) {
  const std::vector<cosn::MethodInfo> methods = cosn::list_methods();
  ASSERT_GE(methods.size(), 12u);
  std::set<std::string> names;
  for (const cosn::MethodInfo& m : methods) {
    EXPECT_TRUE(names.insert(std::string(m.name)).second) << "listed twice: " << m.name;
    EXPECT_FALSE(m.formula.empty()) << m.name;
    EXPECT_FALSE(m.source.empty()) << m.name;
    EXPECT_GT(m.nominal_ns, 0.0) << m.name;
    const auto p = cosn::prepare(m.name, 8.0);
    ASSERT_TRUE(p.ok()) << m.name << ": " << p.error();
    EXPECT_EQ(p->method().name, m.name);
    EXPECT_EQ(p->bound_kind(), m.bound_kind) << m.name;
  }
  EXPECT_TRUE(names.count("exact") && names.count("exp2-poly-mid") && names.count("schlick"));
}

TEST(PublicCosn, BothBoundKindsOccurAndHaveNames) {
  std::set<cosn::BoundKind> kinds;
  for (const cosn::MethodInfo& m : cosn::list_methods()) kinds.insert(m.bound_kind);
  EXPECT_EQ(kinds.size(), 2u);
  EXPECT_EQ(cosn::to_string(cosn::BoundKind::certified), "certified");
  EXPECT_EQ(cosn::to_string(cosn::BoundKind::estimated), "estimated");
  // The exact references are proved; Schlick's rational function is only sampled.
  EXPECT_EQ(cosn::prepare("exact", 8)->bound_kind(), cosn::BoundKind::certified);
  EXPECT_EQ(cosn::prepare("schlick", 8)->bound_kind(), cosn::BoundKind::estimated);
}

TEST(PublicCosn, UnknownMethodIsAnErrorNamingItAndListingTheMethods) {
  const auto p = cosn::prepare("no-such-method", 8.0);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().find("no-such-method"), std::string::npos) << p.error();
  for (const cosn::MethodInfo& m : cosn::list_methods())
    EXPECT_NE(p.error().find(std::string(m.name)), std::string::npos) << p.error();
  EXPECT_FALSE(cosn::prepare("", 8.0).ok());
}

TEST(PublicCosn, ExponentOutsideTheRangeOrNanIsAnError) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double n : {-1.0, -0x1p-30, 10000.5, 1e300, inf, -inf, std::nan("")}) {
    const auto p = cosn::prepare("exp2-poly-mid", n);
    ASSERT_FALSE(p.ok()) << "n = " << n;
    EXPECT_NE(p.error().find("[0, 10000]"), std::string::npos) << p.error();
  }
  for (double n : {0.0, 0.25, 10000.0}) EXPECT_TRUE(cosn::prepare("exp2-poly-mid", n).ok()) << n;
}

TEST(PublicCosn, PreparedReportsItsExponentAndABoundInTheUnitInterval) {
  for (const cosn::MethodInfo& m : cosn::list_methods()) {
    for (double n : {0.0, 7.3, 1000.0}) {
      const auto p = cosn::prepare(m.name, n);
      ASSERT_TRUE(p.ok());
      EXPECT_EQ(p->exponent(), static_cast<float>(n)) << m.name;
      EXPECT_GT(p->bound(), 0.0) << m.name << " n = " << n;
      EXPECT_LE(p->bound(), 1.01) << m.name << " n = " << n;
    }
  }
}

TEST(PublicCosn, MismatchedSizesAreAnErrorAndWriteNothing) {
  const auto p = cosn::prepare("exp2-poly-mid", 64.0);
  ASSERT_TRUE(p.ok());
  const std::vector<float> x(9, 0.5f);
  std::vector<float> y(8, -1.0f);
  const specula::Status s = cosn::eval(*p, x, y);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find('9'), std::string::npos) << s.error();
  EXPECT_NE(s.error().find('8'), std::string::npos) << s.error();
  for (float v : y) EXPECT_EQ(v, -1.0f);
  EXPECT_TRUE(cosn::eval(*p, std::span<const float>(), std::span<float>()).ok());
}

TEST(PublicCosn, EvalKeepsTheContractOnSpecialInputsAndWorksInPlace) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> x = {std::nanf(""), -inf, -1.0f, -0.0f, 0.0f, 0x1p-149f, 1.0f, 2.0f, inf};
  for (const cosn::MethodInfo& m : cosn::list_methods()) {
    const auto p = cosn::prepare(m.name, 37.5);
    std::vector<float> y = x;
    ASSERT_TRUE(cosn::eval(*p, y, y).ok());  // in place
    for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(y[i], 0.0f) << m.name << " x = " << x[i];
    for (std::size_t i = 6; i < x.size(); ++i) EXPECT_EQ(y[i], 1.0f) << m.name << " x = " << x[i];
  }
}

TEST(PublicCosn, BoundHoldsAgainstTheReferenceOnAGrid) {
  const std::vector<float> xs = grid();
  std::vector<float> ys(xs.size());
  for (const cosn::MethodInfo& m : cosn::list_methods()) {
    for (double n : {0.5, 1.0, 3.0, 8.0, 100.5, 1000.0, 10000.0}) {
      const auto p = cosn::prepare(m.name, n);
      ASSERT_TRUE(p.ok());
      ASSERT_TRUE(cosn::eval(*p, xs, ys).ok());
      for (std::size_t i = 0; i < xs.size(); ++i)
        ASSERT_LE(std::abs(ys[i] - cosn::reference(xs[i], n)), p->bound())
            << m.name << " n = " << n << " x = " << xs[i];
    }
  }
}

TEST(PublicCosn, ReferenceFollowsTheCosnRule) {
  EXPECT_EQ(cosn::reference(-0.5, 8), 0.0);
  EXPECT_EQ(cosn::reference(std::nan(""), 8), 0.0);
  EXPECT_EQ(cosn::reference(0.0, 0), 0.0);
  EXPECT_EQ(cosn::reference(0.5, 0), 1.0);
  EXPECT_EQ(cosn::reference(1.0, 8), 1.0);
  EXPECT_EQ(cosn::reference(0.5, 3), 0.125);
}

}  // namespace

// The public cos^n API is the internal library, not a copy of it: the same methods in the same
// order, the same bound and bound kind, and eval bit for bit equal to the internal span entry.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "shading/cosn/cosn.h"
#include "specula/cosn.h"

namespace specula::cosn {
namespace {

TEST(PublicCosnInternal, ListIsTheRegistryInOrder) {
  const std::vector<MethodInfo> listed = list_methods();
  ASSERT_EQ(listed.size(), all_methods().size());
  for (std::size_t i = 0; i < listed.size(); ++i) {
    const Method& m = *all_methods()[i];
    EXPECT_EQ(listed[i].name, m.name);
    EXPECT_EQ(listed[i].formula, m.formula);
    EXPECT_EQ(listed[i].source, m.source);
    EXPECT_EQ(listed[i].bound_kind, m.bound_kind);
    EXPECT_EQ(listed[i].nominal_ns, m.nominal_ns);
  }
}

TEST(PublicCosnInternal, EvalBoundAndKindEqualTheInternalOnesBitForBit) {
  std::vector<float> xs;
  for (int i = 0; i <= 2000; ++i) xs.push_back(static_cast<float>(i) / 2000);
  for (int i = 0; i < 203; ++i) xs.push_back(1.0f - std::exp2(-0.12f * i));  // not a multiple of 8
  for (const Method* m : all_methods()) {
    for (double n : {0.0, 0.3, 1.0, 7.3, 100.0, 1000.0, 10000.0}) {
      const Prepared internal = m->prepare(n);
      const auto pub = prepare(m->name, n);
      ASSERT_TRUE(pub.ok()) << pub.error();
      EXPECT_EQ(pub->bound(), internal.bound) << m->name << " n = " << n;
      EXPECT_EQ(pub->bound_kind(), internal.bound_kind()) << m->name;
      EXPECT_EQ(pub->exponent(), internal.n) << m->name;
      std::vector<float> expected(xs.size()), got(xs.size());
      eval(internal, xs, expected);
      ASSERT_TRUE(eval(*pub, xs, got).ok());
      for (std::size_t i = 0; i < xs.size(); ++i)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(got[i]), std::bit_cast<std::uint32_t>(expected[i]))
            << m->name << " n = " << n << " x = " << xs[i];
    }
  }
}

}  // namespace
}  // namespace specula::cosn

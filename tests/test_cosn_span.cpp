// The span entry (Method::eval_span, cosn::eval over spans) gives bit for bit the results of the
// eight-lane eval for every method, every tail length 0..33 and unaligned buffers, writes nothing
// outside its output, works in place, and rejects mismatched sizes.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "shading/cosn/cosn.h"

namespace specula::cosn {
namespace {

constexpr float kGuard = -12345.0f;  // no method returns a negative value

// 41 inputs: the special values of the contract, then a spread over [0, 1] dense near 1.
std::vector<float> span_inputs() {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> xs = {std::numeric_limits<float>::quiet_NaN(), -inf, -1.0f, -0.0f, 0.0f,
                           0x1p-149f, 0x1p-130f, 0x1p-126f, 1.0f, 1.5f, inf};
  for (int i = 0; xs.size() < 41; ++i)
    xs.push_back(i % 2 ? static_cast<float>(i) / 30.0f : 1.0f - std::exp2(-0.8f * i));
  return xs;
}

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

TEST(CosnSpan, SpanMatchesEightLaneEvalBitForBitForEveryTail) {
  const std::vector<float> xs = span_inputs();
  for (bool ftz : {false, true}) {
    ScopedFlushDenormals mode(ftz);
    for (const Method* m : all_methods()) {
      for (double n : {0.0, 0.3, 1.0, 7.3, 100.0, 1000.0, 10000.0}) {
        const Prepared p = prepare(*m, n);
        // Expected: the eight-lane eval, one lane at a time (lane 0 of a broadcast).
        std::vector<float> expected(xs.size());
        for (std::size_t i = 0; i < xs.size(); ++i) expected[i] = eval(p, F8(xs[i]))[0];
        for (std::size_t start : {0u, 1u, 3u}) {  // unaligned starts
          for (std::size_t count = 0; count <= 33; ++count) {
            std::vector<float> y(count + 2, kGuard);  // y[0] and y[count + 1] are guards
            m->eval_span(p, xs.data() + start, y.data() + 1, count);
            for (std::size_t i = 0; i < count; ++i)
              ASSERT_EQ(bits(y[1 + i]), bits(expected[start + i]))
                  << m->name << " n = " << n << " count = " << count << " start = " << start
                  << " i = " << i << (ftz ? " FTZ" : " IEEE");
            ASSERT_EQ(y[0], kGuard) << m->name << " wrote before its output";
            ASSERT_EQ(y[count + 1], kGuard) << m->name << " wrote past its output, count = " << count;
          }
        }
      }
    }
  }
}

TEST(CosnSpan, SpanOverloadWorksInPlace) {
  ScopedFlushDenormals ieee(false);
  const std::vector<float> xs = span_inputs();
  for (const Method* m : all_methods()) {
    const Prepared p = prepare(*m, 37.5);
    std::vector<float> expected(xs.size()), y = xs;
    eval(p, xs, expected);
    eval(p, y, y);
    for (std::size_t i = 0; i < xs.size(); ++i)
      ASSERT_EQ(bits(y[i]), bits(expected[i])) << m->name << " i = " << i;
  }
}

TEST(CosnSpan, SpanOverloadRejectsMismatchedSizesAndWritesNothing) {
  const Prepared p = prepare(*find_method("exp2-poly-mid"), 64.0);
  const std::vector<float> xs(9, 0.5f);
  std::vector<float> y(8, kGuard);
  EXPECT_THROW(eval(p, xs, y), std::invalid_argument);
  for (float v : y) EXPECT_EQ(v, kGuard);
}

}  // namespace
}  // namespace specula::cosn

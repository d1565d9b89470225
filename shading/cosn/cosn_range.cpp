// n per lane: the entry points over each method's per-lane kernel, and the pieces the methods'
// range bounds share (docs/cosn.md "n per lane").
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "shading/cosn/method_support.h"

namespace specula::cosn {

PreparedRange prepare_range(const Method& m, double n_lo, double n_hi) {
  if (!m.supports_varying_n())
    throw std::invalid_argument("cosn method '" + std::string(m.name) +
                                "' cannot take n per lane (docs/cosn.md)");
  return m.prepare_range_for(m, n_lo, n_hi);
}

void eval(const PreparedRange& p, std::span<const float> x, std::span<const float> n,
          std::span<float> y) {
  if (x.size() != y.size() || n.size() != y.size())
    throw std::invalid_argument("cosn::eval: " + std::to_string(x.size()) + " inputs, " +
                                std::to_string(n.size()) + " exponents but " +
                                std::to_string(y.size()) + " outputs");
  p.method->eval_varying_span(p, x.data(), n.data(), y.data(), y.size());
}

namespace detail {

float zero_region_of_monotone_range(const PreparedRange& range) {
  const Prepared at_lo = range.method->prepare(range.n_lo);
  return zero_region_of_monotone(at_lo);
}

double sampled_range_bound(const Method& m, float n_lo, float n_hi) {
  double best = 0.0;
  auto sample = [&](double n) {
    if (n >= n_lo && n <= n_hi) best = std::max(best, m.prepare(static_cast<float>(n)).bound);
  };
  constexpr int kSamples = 65;
  const double lo = std::log1p(n_lo), hi = std::log1p(n_hi);
  for (int i = 0; i < kSamples; ++i) sample(std::expm1(lo + (hi - lo) * i / (kSamples - 1)));
  sample(n_lo);
  sample(n_hi);
  // Sixteen per octave from 2^-10 up, where per-n errors change fastest for small n.
  for (int j = -160; j <= 16 * 14; ++j) sample(std::exp2(j / 16.0));
  // Where methods change their constants with n (the limit family's N = 2^k): each power of two,
  // the point 4/3 2^k between 2^k and 2^(k+1) that is equally near both in 1/N, and the floats
  // either side of both.
  for (int k = -2; k <= 14; ++k)
    for (double n : {std::ldexp(1.0, k), std::ldexp(4.0 / 3.0, k)}) {
      const float f = static_cast<float>(n);
      sample(f);
      sample(std::nextafter(f, 0.0f));
      sample(std::nextafter(f, 2e4f));
    }
  return best * 1.01;
}

}  // namespace detail
}  // namespace specula::cosn

// The method registry and the sampled error estimate shared by methods whose bound is not
// derived analytically (the double reference is public glue: renderer/cosn_api.cpp).
#include "shading/cosn/cosn.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "shading/cosn/method_support.h"

namespace specula::cosn {

// The registry, the one place that lists the methods. Each is defined in its family's .cpp;
// adding a method is defining it there and naming it in these two lists.
extern const Method kExact, kPowFloat, kSquareMultiply, kExp2PolyPrecise, kExp2PolyMid,
    kExp2PolyFast, kLimitCorrected, kLimit, kLimitK8, kLimitK4, kSg, kTable, kSchlick;

namespace {
// Table order: the references first, then roughly from most to least accurate.
const std::array kMethods = {
    &kExact,          &kPowFloat, &kSquareMultiply, &kExp2PolyPrecise, &kExp2PolyMid,
    &kExp2PolyFast,   &kLimitCorrected, &kLimit, &kLimitK8, &kLimitK4, &kSg, &kTable,
    &kSchlick,
};
}  // namespace

std::span<const Method* const> all_methods() { return kMethods; }

const Method* find_method(std::string_view name) {
  for (const Method* m : kMethods)
    if (m->name == name) return m;
  return nullptr;
}

namespace detail {

float zero_region_of_monotone(const Prepared& p) {
  const auto is_zero = [&](uint32_t bits) {
    return p.method->eval(p, F8(std::bit_cast<float>(bits)))[0] == 0.0f;
  };
  uint32_t lo = 0, hi = std::bit_cast<uint32_t>(1.0f);  // eval(0) == 0 (contract)
  if (is_zero(hi)) return 0.0f;  // n = 0 aside, eval(1) = 1; nothing to state otherwise
  while (hi - lo > 1) {  // invariant: eval(lo) == 0, eval(hi) != 0
    const uint32_t mid = lo + (hi - lo) / 2;
    (is_zero(mid) ? lo : hi) = mid;
  }
  const float x = std::bit_cast<float>(lo);
  return x >= std::numeric_limits<float>::min() ? x : 0.0f;
}

double sampled_max_error(double n, double (*f)(const Prepared& p, double x), const Prepared& p) {
  // At x <= 0 and x >= 1 the contract, not the model, gives the value.
  auto err = [&](double x) {
    const double y = x <= 0.0 ? 0.0 : x >= 1.0 ? 1.0 : f(p, x);
    return std::abs(y - reference(x, n));
  };
  // Samples: uniform in x, and log-spaced in 1 - x from 1 down to 2^-26 (where x^n changes
  // fastest for large n), in increasing order. They do not depend on n: made once (auto
  // prepares every candidate method for every material of every frame).
  constexpr int kUniform = 2048, kNearOne = 2048, kCount = kUniform + kNearOne + 1;
  static const std::array<double, kCount> xs = [] {
    std::array<double, kCount> v;
    int count = 0;
    for (int i = 0; i <= kUniform; ++i) v[count++] = static_cast<double>(i) / kUniform;
    for (int i = 0; i < kNearOne; ++i) v[count++] = 1.0 - std::exp2(-26.0 * (i + 0.5) / kNearOne);
    std::sort(v.begin(), v.end());
    return v;
  }();
  std::array<double, kCount> errors;
  for (int i = 0; i < kCount; ++i) errors[i] = err(xs[i]);
  double best = 0.0;
  std::array<int, 4> top{};  // indices of the largest local maxima
  std::array<double, 4> top_err{};
  for (int i = 0; i < kCount; ++i) {
    const double e = errors[i];
    best = std::max(best, e);
    const double left = i > 0 ? errors[i - 1] : -1.0, right = i + 1 < kCount ? errors[i + 1] : -1.0;
    if (e >= left && e >= right) {
      auto slot = std::min_element(top_err.begin(), top_err.end());
      if (e > *slot) {
        top[slot - top_err.begin()] = i;
        *slot = e;
      }
    }
  }
  // Golden-section refinement of each local maximum between its neighbours.
  for (int t = 0; t < 4; ++t) {
    if (top_err[t] <= 0.0) continue;
    const int i = top[t];
    double a = xs[std::max(i - 1, 0)], b = xs[std::min(i + 1, kCount - 1)];
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - g * (b - a), d = a + g * (b - a);
    double ec = err(c), ed = err(d);
    for (int it = 0; it < 60 && b - a > 1e-17; ++it) {
      if (ec > ed) {
        b = d, d = c, ed = ec, c = b - g * (b - a), ec = err(c);
      } else {
        a = c, c = d, ec = ed, d = a + g * (b - a), ed = err(d);
      }
    }
    best = std::max({best, ec, ed});
  }
  return best;
}

}  // namespace detail
}  // namespace specula::cosn

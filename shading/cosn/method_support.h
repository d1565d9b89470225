// Pieces every cos^n method shares: the contract applied to a raw result, exponent clamping,
// float rounding constants, the two eval entries written over a kernel, and the error
// estimate of methods whose bound is not derived analytically.
// Internal to shading/cosn (not part of the cosn.h API).
#pragma once

#include <cmath>
#include <cstddef>

#include "shading/cosn/cosn.h"

namespace specula::cosn::detail {

// Results below this are returned as 0 (contract), so no method produces subnormals.
inline constexpr float kFlushBelow = 0x1p-24f;
// Unit roundoff of float round-to-nearest: |fl(a op b) - a op b| <= kUnitRoundoff * |a op b|.
inline constexpr double kUnitRoundoff = 0x1p-24;
// Largest error the flush rule itself adds: a true value just below 2^-24 returned as 0.
inline constexpr double kFlushError = 0x1p-24 * (1.0 + 0x1p-20);

// n clamped to [0, 10000]; NaN counts as 0 (the CLI rejects NaN before it gets here).
inline double clamp_exponent(double n) {
  if (!(n > 0.0)) return 0.0;
  return n < 10000.0 ? n : 10000.0;
}

// A Prepared with the fields every method fills: method, n (clamped, as float).
inline Prepared prepared_for(const Method& m, double n) {
  Prepared p;
  p.method = &m;
  p.n = static_cast<float>(clamp_exponent(n));
  return p;
}

// The contract applied to y, a method's value of x^n that is meaningful for x in (0, 1):
// NaN or below 2^-24 -> 0, above 1 -> 1; x <= 0 or NaN -> 0; x >= 1 (and +inf) -> 1.
inline F8 apply_contract(F8 x, F8 y) {
  const M8 keep = (y >= F8(kFlushBelow)) & (x > F8::zero());  // both false on NaN
  y = mask_to_zero(keep, min(y, F8(1.0f)));
  return select(x >= F8(1.0f), F8(1.0f), y);
}

// The two eval entries of a Method, written once over the method's inline kernel: a type whose
// constructor takes the Prepared and loads its per-exponent constants into lanes, and whose
// `F8 operator()(F8 x) const` evaluates eight lanes (contract included). In eval_span the kernel
// is inlined into the loop, so its constants stay in registers across the whole span.
template <class Kernel>
F8 eval_lanes(const Prepared& p, F8 x) {
  return Kernel(p)(x);
}

template <class Kernel>
void eval_span(const Prepared& p, const float* x, float* y, std::size_t count) {
  const Kernel kernel(p);
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) kernel(F8::loadu(x + i)).storeu(y + i);
  if (i < count) {
    // Lanes past the end read as 0 (no memory touched), are evaluated and never stored.
    const M8 tail = M8::first(static_cast<int>(count - i));
    store_masked(y + i, tail, kernel(load_masked(x + i, tail)));
  }
}

// Prepared::zero_below of a method whose eval is non-decreasing in x over [0, 1] (by
// construction: a monotone formula of correctly rounded operations, or pow-float, whose 1e-11
// relative error is far below the ~6e-8 relative step between floats): the largest float x with
// eval(p, x) == 0, by bisection over the bit patterns of the floats in [0, 1] (ordered like
// their values). 0 when that region does not reach FLT_MIN (subnormal inputs read as 0 under
// DAZ, so a region found there would not hold in IEEE mode). p.method must be set.
float zero_region_of_monotone(const Prepared& p);

// A PreparedRange with the fields every method fills: method, n_lo <= n_hi (clamped, as float).
inline PreparedRange prepared_range_for(const Method& m, double n_lo, double n_hi) {
  PreparedRange p;
  p.method = &m;
  const float a = static_cast<float>(clamp_exponent(n_lo)), b = static_cast<float>(clamp_exponent(n_hi));
  p.n_lo = a < b ? a : b;
  p.n_hi = a < b ? b : a;
  return p;
}

// Each lane's n clamped to the range; NaN -> n_lo (max returns its second operand on NaN).
inline F8 clamp_to_range(const PreparedRange& p, F8 n) {
  return min(max(n, F8(p.n_lo)), F8(p.n_hi));
}

// The per-lane eval entries of a Method, over a kernel type constructed from the PreparedRange
// whose `F8 operator()(F8 x, F8 n) const` evaluates eight lanes with n already in the range.
template <class Kernel>
F8 eval_varying_lanes(const PreparedRange& p, F8 x, F8 n) {
  return Kernel(p)(x, clamp_to_range(p, n));
}

template <class Kernel>
void eval_varying_span(const PreparedRange& p, const float* x, const float* n, float* y,
                       std::size_t count) {
  const Kernel kernel(p);
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8)
    kernel(F8::loadu(x + i), clamp_to_range(p, F8::loadu(n + i))).storeu(y + i);
  if (i < count) {
    const M8 tail = M8::first(static_cast<int>(count - i));
    store_masked(y + i, tail,
                 kernel(load_masked(x + i, tail), clamp_to_range(p, load_masked(n + i, tail))));
  }
}

// PreparedRange::zero_below of a method whose eval is non-decreasing in x and non-increasing in
// n for x in [0, 1] (x^n falls with n there; exact and pow-float round a value within far less
// than a float step of it): zero_region_of_monotone at n = n_lo, whose zero region every larger
// n contains. p.method must be set.
float zero_region_of_monotone_range(const PreparedRange& p);

// PreparedRange::bound of a method with an ESTIMATED per-n bound: the largest Prepared::bound
// over the exponents of [n_lo, n_hi] among 65 spread evenly in log(1 + n) (both ends included),
// sixteen per octave from 2^-10 up, and those where the limit family's constants change (powers of two, 4/3 times them, and their
// neighbouring floats), times 1.01 for the exponents between samples. An estimate in n on top of
// the per-n estimate in x.
double sampled_range_bound(const Method& m, float n_lo, float n_hi);

// Max over x in [0, 1] of |f(x) - x^n| for a smooth f, estimated by dense sampling (uniform in x
// and log-spaced in 1 - x) and golden-section refinement around the largest samples. An
// ESTIMATE, not a proof: methods that use it have BoundKind::estimated.
double sampled_max_error(double n, double (*f)(const Prepared& p, double x), const Prepared& p);

}  // namespace specula::cosn::detail


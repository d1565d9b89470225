// Lane kernels for x^n = exp2(n * log2 x) with the minimax polynomials of cosn_coefficients.h,
// and the certified error bound of that composition. Used by the exp2-poly methods, the
// fractional part of square-multiply and the spherical Gaussian.
//
// Reduction (after musl's logf/exp2f, Szabolcs Nagy 2017):
//   x = m * 2^e with m in [sqrt(1/2), sqrt(2)) read from the float bits (subnormal x scaled by
//   2^24 first, exactly); log2 x = e + r*Q(r), r = m - 1 (exact, Sterbenz);
//   t = n * log2 x, clamped to [-25, 0]; t = i + f with i = round(t), f in [-1/2, 1/2] exact;
//   2^t = P(f) * 2^i, the 2^i applied to the float's exponent bits (P(f)*2^i >= 2^-26: normal).
//
// Error (proved in the comment of pow_exp2_log2_bound): if the computed t has relative error
// rho (log2 polynomial plus roundings), |2^t' - 2^t| <= max over T >= 0 of 2^-T (2^(rho T) - 1)
// = rho/(1 - rho) * 2^-T*, T* = -log2(1 - rho)/rho, about rho/e: INDEPENDENT of n. This is why
// log2 is fitted in relative error.
#pragma once

#include <cstddef>

#include "shading/cosn/method_support.h"

namespace specula::cosn::detail {

// Float rounding allowed on top of each polynomial's exact-arithmetic error (cosn_coefficients.h)
// when its evaluation below is used in a bound; tests/test_cosn_polynomials.cpp checks it.
inline constexpr double kPolySlack = 2.0 * kUnitRoundoff;

// Horner with explicit fma; c lowest order first.
template <std::size_t N>
inline F8 horner(const float (&c)[N], F8 r) {
  F8 acc(c[N - 1]);
  for (std::size_t i = N - 1; i-- > 0;) acc = fma(acc, r, F8(c[i]));
  return acc;
}

// x = m * 2^e for NORMAL positive x (or +inf, x > 1: finite garbage that callers replace):
// r = m - 1 (exact, Sterbenz) with m in [sqrt(1/2), sqrt(2)), and e as a float.
struct Log2Reduction {
  F8 r, e;
};
inline Log2Reduction reduce_log2(F8 x) {
  const I8 bits = as_int(x);
  // k = floor(log2(x / sqrt(1/2))): the exponent that puts m in [sqrt(1/2), sqrt(2)).
  const I8 k = (bits - I8(0x3f3504f3)) >> 23;
  const F8 m = as_float(bits - (k << 23));
  return {m - F8(1.0f), to_float(k)};
}

// log2 x for normal positive x, with the relative error of Q plus the rounding of the Horner
// evaluation (tests/test_cosn_polynomials.cpp checks every float of the reduced range).
template <std::size_t NQ>
inline F8 log2_poly_normal(F8 x, const float (&q)[NQ]) {
  const Log2Reduction red = reduce_log2(x);
  return fma(red.r, horner(q, red.r), red.e);
}

// log2 x for positive x (normal or subnormal), as log2_poly_normal.
// Other inputs give a finite or NaN value that apply_contract masks.
template <std::size_t NQ>
inline F8 log2_poly(F8 x, const float (&q)[NQ]) {
  // Subnormal x (only matters for n < 0.2, where x^n can exceed 2^-24): scaled by 2^24 on a
  // branch that is almost never taken, to keep the common path short.
  const M8 subnormal = x < F8(0x1p-126f);
  if (!any(subnormal)) return log2_poly_normal(x, q);
  const Log2Reduction red = reduce_log2(select(subnormal, x * F8(0x1p24f), x));
  return fma(red.r, horner(q, red.r), red.e - mask_to_zero(subnormal, F8(24.0f)));
}

// 2^t for t in [-125, 0] (a normal result), with the relative error of P plus the Horner
// rounding; t > 0 gives garbage (possibly inf or NaN bits) that callers replace.
template <std::size_t NP>
inline F8 exp2_poly(F8 t, const float (&p)[NP]) {
  const F8 i = round(t);
  const F8 f = t - i;  // exact: |f| <= 1/2 and t, i are multiples of ulp(t)
  const F8 y = horner(p, f);
  return as_float(as_int(y) + (to_int(i) << 23));
}

// 2^t for t clamped to [-25, +inf), as exp2_poly.
template <std::size_t NP>
inline F8 exp2_poly_clamped(F8 t, const float (&p)[NP]) {
  // NaN -> -25 (max returns its second operand). t > 0 only for x > 1, which the contract
  // replaces by 1, so there is no upper clamp.
  return exp2_poly(max(t, F8(-25.0f)), p);
}

// x^n, before the contract (callers apply_contract).
template <std::size_t NQ, std::size_t NP>
inline F8 pow_exp2_log2(F8 x, F8 n, const float (&q)[NQ], const float (&p)[NP]) {
  return exp2_poly_clamped(n * log2_poly(x, q), p);
}

// Certified bound of max |pow_exp2_log2(x, n) - x^n| over x in [0, 1] after apply_contract, for
// any n in [0, 10000], given
//   log_rel: max relative error of the float evaluation of log2_poly over the reduced range;
//   exp_rel: max relative error of the float evaluation of P over f in [-1/2, 1/2].
// t is n (rounded to float: u) times (e + log2 m) (the sum rounds: u; log2 m: log_rel), rounded
// (u); for e != 0, |log2 m| <= 1/2 <= |e + log2 m|, so in every case |t' - t| <= rho |t| with
// rho = log_rel + 3u (+ second order). Then |2^t' - 2^t| <= 2^-T (2^(rho T) - 1), T = |t|,
// maximised at T* above; the clamp to [-25, 0] only moves t' toward the true value or into the
// flushed range. P adds exp_rel of a value <= 1; the flush adds < 2^-24 where it applies.
double pow_exp2_log2_bound(double log_rel, double exp_rel);

}  // namespace specula::cosn::detail

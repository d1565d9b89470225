// exp2-poly-fast | exp2-poly-mid | exp2-poly-precise: x^n = exp2(n * log2 x) with our own
// minimax polynomials (scripts/fit_cosn.py, Remez; log2 in relative error, exp2 with P(0) = 1 in
// weighted absolute error), kernel in exp2_log2.h.
//
// Formula: 2^(n*(e + r*Q(r))) with r = m - 1, 2^f = P(f) = 1 + f R(f); degrees (Q, P): fast
// (2, 3), mid (4, 3), precise (7, 5).  Source: the reduction of musl logf/exp2f (Szabolcs Nagy,
// 2017), coefficients fitted here; the n-independent relative-error argument is in exp2_log2.h.
// Cost (n >= 1/4, the short path below): deg Q + deg P + 2 fma/mul plus 12 other lane ops
// (mid: 23 in all).
// Bound: certified, every n in [0, 10000] and independent of n (pow_exp2_log2_bound_weighted
// over the fitted polynomials' errors); measured errors: docs/data/cosn_accuracy.csv.
// Valid for every x and n in [0, 10000]; subnormal x handled exactly in IEEE mode for n < 1/4
// (read as 0 under DAZ; for n >= 1/4 their x^n < 2^-31 flushes); no subnormal intermediates.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "shading/cosn/cosn_coefficients.h"
#include "shading/cosn/exp2_log2.h"

namespace specula::cosn {

namespace detail {
namespace {
// max over T >= 0 of |2^t' - 2^t| for |t' - t| <= rho |t|, t = -T (exp2_log2.h).
double error_from_t(double log_rel) {
  const double u = kUnitRoundoff;
  const double rho = (log_rel + 3.0 * u) * (1.0 + 1e-6);
  const double t_star = -std::log2(1.0 - rho) / rho;
  return rho / (1.0 - rho) * std::exp2(-t_star);
}
}  // namespace

double pow_exp2_log2_bound(double log_rel, double exp_rel) {
  // 2^t' (1 + exp_rel) with 2^t' <= 1: the exp2 polynomial adds at most exp_rel.
  const double from_t = error_from_t(log_rel);
  return from_t * (1.0 + exp_rel) + exp_rel + kFlushError;
}

double pow_exp2_log2_bound_weighted(double log_rel, double exp_weighted) {
  // y = 2^i P(f), i = round(t') <= 0: i = 0 only with f <= 0 (weight 1), i <= -1 halves the
  // error of any f (weight 1/2 covers f > 0), so |y - 2^t'| <= exp_weighted.
  return error_from_t(log_rel) + exp_weighted + kFlushError;
}
}  // namespace detail

namespace {
namespace k = coefficients;

// Exponents from which the short path applies (see Exp2LogKernel): n >= 1/4, so that its
// threshold x0 (about 2^(-24/n) >= 2^-97) is normal and every subnormal x lies below it.
constexpr float kShortPathFrom = 0.25f;

// The short path's threshold: the smallest float x0 with x0^n >= 2^-24 / ((1 - rel_t)(1 - rel_p)),
// so that the computed result is >= 2^-24 for every x in [x0, 1] (no flush needed there).
// rel_t: relative error of 2^t' against x^n for |t| <= 25 (|t' - t| <= rho |t|, exp2_log2.h);
// rel_p: relative error of P(f) (weighted absolute error w: at most w / P(-1/2) for f <= 0 and
// 2w / P(0) for f > 0, so 2w covers both).
double short_path_threshold(double n, double log_rel, double exp_weighted) {
  const double rho = (log_rel + 3.0 * detail::kUnitRoundoff) * (1.0 + 1e-6);
  const double rel_t = 25.0 * rho * std::numbers::ln2 * (1.0 + 1e-3);
  const double rel_p = 2.0 * exp_weighted;
  const double target = 0x1p-24 / ((1.0 - rel_t) * (1.0 - rel_p)) * (1.0 + 1e-9);
  const double x0 = std::pow(target, 1.0 / n);
  float x0f = static_cast<float>(x0);
  if (static_cast<double>(x0f) < x0) x0f = std::nextafter(x0f, 2.0f);
  return x0f;
}

struct Exp2PolyConstants {
  static constexpr Family kFamily = Family::exp2_poly;
  bool short_path;  // n >= kShortPathFrom
  float x0;         // the short path's threshold (short_path_threshold); 0 without it
};

Prepared prepare_tier(const Method& m, double n, double q_err, double p_err) {
  Prepared p = detail::prepared_for(m, n);
  const double log_rel = q_err + detail::kPolySlack, exp_weighted = p_err + detail::kPolySlack;
  // The Horner rounding of P (relative 2u of a value <= 1) is absolute <= kPolySlack.
  p.bound = detail::pow_exp2_log2_bound_weighted(log_rel, exp_weighted);
  p.set_constants(Exp2PolyConstants{false, 0.0f});
  if (p.n >= kShortPathFrom) {
    const double nc = detail::clamp_exponent(n);
    const double x0 = short_path_threshold(nc, log_rel, exp_weighted);
    p.set_constants(Exp2PolyConstants{true, static_cast<float>(x0)});
    // Below x0 the result is 0 where the true value is up to x0^n (a little above 2^-24): that
    // replaces the flush's share of the bound.
    const double zeroed = std::pow(x0, nc) * (1.0 + 1e-9);
    p.bound += std::max(0.0, zeroed - detail::kFlushError);
  }
  return p;
}

Prepared prepare_fast(const Method& self, double n) {
  return prepare_tier(self, n, k::kLog2Q2RelError, k::kExp2C3WeightedError);
}
Prepared prepare_mid(const Method& self, double n) {
  return prepare_tier(self, n, k::kLog2Q4RelError, k::kExp2C3WeightedError);
}
Prepared prepare_precise(const Method& self, double n) {
  return prepare_tier(self, n, k::kLog2Q7RelError, k::kExp2C5WeightedError);
}

// One tier: log2 polynomial Q, exp2 polynomial P with P(0) = 1 exactly (kExp2C*).
// Short path (n >= 1/4), the whole contract in one clamp and one mask: the result is kept where
// x >= x0 (short_path_threshold) and 0 elsewhere; the compare is false for NaN, x <= 0, subnormal
// and tiny x, and true for x >= 1 and +inf, which the upper clamp turns into 1 (r = 0, t = 0,
// f = 0 and P(0) = 1 give exactly 1). x0 makes every kept result >= 2^-24 (no flush) and keeps
// t >= -25 (a normal 2^i). Lanes below x0 compute finite garbage from their bits (negative x,
// -NaN) that the mask drops; +NaN clamps to 1 and is dropped too. The compare runs beside the
// polynomials instead of after them, which shortens the dependency chain (no lower clamp of x
// and no flush of y on it). For x in [x0, 1) the results are the general path's bit
// for bit. y <= 1 without a min: t <= 0; for t in [-1/2, 0] (i = 0) the last Horner step is
// fma(R(f), f, 1) with R > 0 (R ~ ln 2) and f <= 0, which rounds to at most 1; for i <= -1,
// y <= P(1/2)/2 (tests/test_cosn_contract.cpp checks every float where t is in [-1/2, 0]).
template <const auto& Q, const auto& P>
struct Exp2LogKernel {
  static_assert(P[0] == 1.0f, "the short path needs P(0) = 1 exactly (kExp2C*)");
  static constexpr int32_t kOneBits = std::bit_cast<int32_t>(1.0f);
  F8 n, x0;
  bool short_path;
  explicit Exp2LogKernel(const Prepared& p)
      : n(p.n),
        x0(p.constants<Exp2PolyConstants>().x0),
        short_path(p.constants<Exp2PolyConstants>().short_path) {}
  F8 operator()(F8 x) const {
    if (!short_path) return detail::apply_contract(x, detail::pow_exp2_log2(x, n, Q, P));
    // The upper clamp in integer lanes (the same order as floats for x >= 0; negative x keep
    // their negative bits and are dropped by the mask).
    const F8 xc = as_float(min(as_int(x), I8(kOneBits)));
    const F8 y = detail::exp2_poly(n * detail::log2_poly_normal(xc, Q), P);
    return mask_to_zero(x >= x0, y);
  }
};
using FastKernel = Exp2LogKernel<k::kLog2Q2, k::kExp2C3>;
using MidKernel = Exp2LogKernel<k::kLog2Q4, k::kExp2C3>;
using PreciseKernel = Exp2LogKernel<k::kLog2Q7, k::kExp2C5>;

// n per lane: the general path (t = n log2 x per lane, then the contract), the per-n kernel's
// bits wherever that kernel takes the general path (n < 1/4, or x at or above its short path's
// threshold x0(n)); below x0 the per-n kernel returns 0 where this one may return a value just
// above 2^-24. Bound: pow_exp2_log2_bound_weighted, certified and independent of n, so it holds
// for every n of the range at once.
template <const auto& Q, const auto& P>
struct Exp2LogVaryingKernel {
  explicit Exp2LogVaryingKernel(const PreparedRange&) {}
  F8 operator()(F8 x, F8 n) const {
    return detail::apply_contract(x, detail::pow_exp2_log2(x, n, Q, P));
  }
};

PreparedRange prepare_range_tier(const Method& m, double n_lo, double n_hi, double q_err,
                                 double p_err) {
  PreparedRange p = detail::prepared_range_for(m, n_lo, n_hi);
  p.bound = detail::pow_exp2_log2_bound_weighted(q_err + detail::kPolySlack,
                                                 p_err + detail::kPolySlack);
  return p;
}
PreparedRange prepare_range_fast(const Method& self, double n_lo, double n_hi) {
  return prepare_range_tier(self, n_lo, n_hi, k::kLog2Q2RelError, k::kExp2C3WeightedError);
}
PreparedRange prepare_range_mid(const Method& self, double n_lo, double n_hi) {
  return prepare_range_tier(self, n_lo, n_hi, k::kLog2Q4RelError, k::kExp2C3WeightedError);
}
PreparedRange prepare_range_precise(const Method& self, double n_lo, double n_hi) {
  return prepare_range_tier(self, n_lo, n_hi, k::kLog2Q7RelError, k::kExp2C5WeightedError);
}
using FastVaryingKernel = Exp2LogVaryingKernel<k::kLog2Q2, k::kExp2C3>;
using MidVaryingKernel = Exp2LogVaryingKernel<k::kLog2Q4, k::kExp2C3>;
using PreciseVaryingKernel = Exp2LogVaryingKernel<k::kLog2Q7, k::kExp2C5>;

}  // namespace

extern const Method kExp2PolyFast{{"exp2-poly-fast",
                                   "exp2(n log2 x), log2 deg 3, exp2 deg 3 (minimax)",
                                   "minimax fit (this project), musl reduction (Nagy 2017)",
                                   BoundKind::certified, 4.6},
                                  Family::exp2_poly, prepare_fast, detail::eval_lanes<FastKernel>,
                                  detail::eval_span<FastKernel>, prepare_range_fast,
                                  detail::eval_varying_lanes<FastVaryingKernel>,
                                  detail::eval_varying_span<FastVaryingKernel>};
extern const Method kExp2PolyMid{{"exp2-poly-mid", "exp2(n log2 x), log2 deg 5, exp2 deg 3 (minimax)",
                                  "minimax fit (this project), musl reduction (Nagy 2017)",
                                  BoundKind::certified, 5.2},
                                 Family::exp2_poly, prepare_mid, detail::eval_lanes<MidKernel>,
                                 detail::eval_span<MidKernel>, prepare_range_mid,
                                 detail::eval_varying_lanes<MidVaryingKernel>,
                                 detail::eval_varying_span<MidVaryingKernel>};
extern const Method kExp2PolyPrecise{{"exp2-poly-precise",
                                      "exp2(n log2 x), log2 deg 8, exp2 deg 5 (minimax)",
                                      "minimax fit (this project), musl reduction (Nagy 2017)",
                                      BoundKind::certified, 6.8},
                                     Family::exp2_poly, prepare_precise,
                                     detail::eval_lanes<PreciseKernel>,
                                     detail::eval_span<PreciseKernel>, prepare_range_precise,
                                     detail::eval_varying_lanes<PreciseVaryingKernel>,
                                     detail::eval_varying_span<PreciseVaryingKernel>};

}  // namespace specula::cosn

// exp2-poly-fast | exp2-poly-mid | exp2-poly-precise: x^n = exp2(n * log2 x) with our own
// minimax polynomials (scripts/fit_cosn.py, Remez; log2 in relative error), kernel in
// exp2_log2.h.
//
// Formula: 2^(n*(e + r*Q(r))) with r = m - 1, 2^f = P(f); degrees (Q, P): fast (2, 3),
// mid (4, 3), precise (7, 5).  Source: the reduction of musl logf/exp2f (Szabolcs Nagy, 2017),
// coefficients fitted here; the n-independent relative-error argument is in exp2_log2.h.
// Cost: (deg Q + deg P + 2) fma plus ~15 integer/compare lane ops: ~5-7 ns per eight lanes on
// the reference machine, 6.4x faster than SLEEF powf8_u10 for mid (README "cos^n methods").
// Certified bound (every n in [0, 10000]; n-independent): fast 1.015e-3, mid 9.36e-5,
// precise 5.27e-7 (pow_exp2_log2_bound).  Measured max abs error, n in {0.5 .. 10000}
// (specula cosn accuracy): fast 3.9e-4 (n = 0.5) .. 9.6e-4 (n = 8) .. 4.1e-4 (n = 1000);
// mid 7.3e-5 for every n; precise 1.9e-7 for every n.
// Valid for every x and n in [0, 10000]; subnormal x handled exactly in IEEE mode (read as 0
// under DAZ); no subnormal intermediates (t is clamped to [-25, 0]).
#include <cmath>

#include "shading/cosn/cosn_coefficients.h"
#include "shading/cosn/exp2_log2.h"

namespace specula::cosn {

namespace detail {
double pow_exp2_log2_bound(double log_rel, double exp_rel) {
  const double u = kUnitRoundoff;
  const double rho = (log_rel + 3.0 * u) * (1.0 + 1e-6);
  const double t_star = -std::log2(1.0 - rho) / rho;
  const double from_t = rho / (1.0 - rho) * std::exp2(-t_star);
  // 2^t' (1 + exp_rel) with 2^t' <= 1: the exp2 polynomial adds at most exp_rel.
  return from_t * (1.0 + exp_rel) + exp_rel + kFlushError;
}
}  // namespace detail

namespace {
namespace k = coefficients;

// Exponents from which the short path applies (see Exp2LogKernel): n >= 1/4, so that
// 2^(-25/n) >= 2^-100 is normal and subnormal x, whose x^n < 2^-31, may be flushed with it.
constexpr float kShortPathFrom = 0.25f;

// c[0] = x0 = 2^(-25/n) rounded to float, k = 1 where the short path applies (n >= 1/4).
Prepared prepare_tier(const Method& m, double n, double q_err, double p_err) {
  Prepared p = detail::prepared_for(m, n);
  if (p.n >= kShortPathFrom) {
    p.k = 1;
    p.c[0] = static_cast<float>(std::exp2(-25.0 / p.n));
  }
  p.bound = detail::pow_exp2_log2_bound(q_err + detail::kPolySlack, p_err + detail::kPolySlack);
  return p;
}

Prepared prepare_fast(double n) {
  return prepare_tier(kExp2PolyFast, n, k::kLog2Q2RelError,
                                                             k::kExp2P3RelError);
}
Prepared prepare_mid(double n) {
  return prepare_tier(kExp2PolyMid, n, k::kLog2Q4RelError,
                                                            k::kExp2P3RelError);
}
Prepared prepare_precise(double n) {
  return prepare_tier(kExp2PolyPrecise, n, k::kLog2Q7RelError,
                                                                k::kExp2P5RelError);
}

// One tier: log2 polynomial Q, exp2 polynomial P.
// Short path (n >= 1/4): x is raised to x0 = 2^(-25/n) first. That maps NaN, x <= 0, subnormal
// and tiny x to x0, whose result (~2^-25, true value below 2^-25 (1 + 1e-3)) the flush turns
// into 0, and it keeps t = n log2 x >= -25 (1 + rho) without clamping t. Results for x in
// [x0, 1) are the ones of the general path bit for bit (there t >= -25 needs no clamp; below
// x0 both flush). y <= 1 needs no min where P(0) < 1, P increasing on [-1/2, 0] (then for
// t in [-1/2, 0], Horner rounds a value below P(0) to at most P(0); for t < -1/2, y <= P(1/2)/2).
template <const auto& Q, const auto& P>
struct Exp2LogKernel {
  static constexpr bool kMayExceedOne = !(P[0] < 1.0f);
  F8 n, x0;
  bool short_path;
  explicit Exp2LogKernel(const Prepared& p) : n(p.n), x0(p.c[0]), short_path(p.k == 1) {}
  F8 operator()(F8 x) const {
    if (!short_path) return detail::apply_contract(x, detail::pow_exp2_log2(x, n, Q, P));
    F8 y = detail::exp2_poly(n * detail::log2_poly_normal(max(x, x0), Q), P);  // NaN -> x0
    if constexpr (kMayExceedOne) y = min(y, F8(1.0f));
    y = mask_to_zero(y >= F8(detail::kFlushBelow), y);
    return select(x >= F8(1.0f), F8(1.0f), y);  // x > 1 and +inf: y is garbage there
  }
};
using FastKernel = Exp2LogKernel<k::kLog2Q2, k::kExp2P3>;
using MidKernel = Exp2LogKernel<k::kLog2Q4, k::kExp2P3>;
using PreciseKernel = Exp2LogKernel<k::kLog2Q7, k::kExp2P5>;

}  // namespace

const Method kExp2PolyFast{"exp2-poly-fast", "exp2(n log2 x), log2 deg 3, exp2 deg 3 (minimax)",
                           "minimax fit (this project), musl reduction (Nagy 2017)", 4.6,
                           prepare_fast, detail::eval_lanes<FastKernel>,
                           detail::eval_span<FastKernel>};
const Method kExp2PolyMid{"exp2-poly-mid", "exp2(n log2 x), log2 deg 5, exp2 deg 3 (minimax)",
                          "minimax fit (this project), musl reduction (Nagy 2017)", 5.2,
                          prepare_mid, detail::eval_lanes<MidKernel>,
                          detail::eval_span<MidKernel>};
const Method kExp2PolyPrecise{"exp2-poly-precise",
                              "exp2(n log2 x), log2 deg 8, exp2 deg 5 (minimax)",
                              "minimax fit (this project), musl reduction (Nagy 2017)", 6.8,
                              prepare_precise, detail::eval_lanes<PreciseKernel>,
                              detail::eval_span<PreciseKernel>};

}  // namespace specula::cosn

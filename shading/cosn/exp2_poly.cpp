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

Prepared prepare_tier(const Method& m, double n, double q_err, double p_err) {
  Prepared p = detail::prepared_for(m, n);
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
template <const auto& Q, const auto& P>
struct Exp2LogKernel {
  F8 n;
  explicit Exp2LogKernel(const Prepared& p) : n(p.n) {}
  F8 operator()(F8 x) const { return detail::apply_contract(x, detail::pow_exp2_log2(x, n, Q, P)); }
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

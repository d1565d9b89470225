// pow-float: x^n to float precision in the lanes, evaluated in double lanes (D8).
//
// Formula: m, e from the float bits (x = m 2^e, m in [sqrt(1/2), sqrt(2))); s = (m-1)/(m+1),
// ln m = 2 atanh s = 2 (s + s^3/3 + ... + s^13/13) (|s| <= 0.1716, truncation < 2e-12
// relative); t = n (e + ln m / ln 2) in double; 2^t = 2^i * exp(f ln 2), f in [-1/2, 1/2),
// Taylor to degree 10 (< 3e-13 relative); both polynomials by Estrin's scheme (short dependency
// chains); rounded to float once, then scaled by 2^i exactly. The log's relative error e_l
// becomes an absolute error <= 2^t ln2 |t| e_l <= 0.37 e_l of the result.
// Source: the classic atanh series for log (e.g. Abramowitz & Stegun 4.1.28, 1964) and the
// reduction of glibc powf (Szabolcs Nagy, 2017: evaluate in double, round once).
// Cost: ~35 double-lane ops incl. one division.
// Error: one float rounding of a value in [0.7, 1.42] (<= 2^-24 relative) plus < 1e-11 from the
// double evaluation, or the flush below 2^-24. Bound 2^-24 + 1e-11, certified (measured errors:
// docs/data/cosn_accuracy.csv). Valid for every x and n in [0, 10000].
#include <cmath>

#include "shading/cosn/method_support.h"

namespace specula::cosn {
namespace {

struct PowFloatConstants {
  static constexpr Family kFamily = Family::pow_float;
  double n;  // the clamped exponent, kept in double
};

Prepared prepare_pow_float(const Method& self, double n) {
  Prepared p = detail::prepared_for(self, n);
  p.set_constants(PowFloatConstants{detail::clamp_exponent(n)});
  p.bound = detail::kFlushError + 1e-11;
  p.zero_below = detail::zero_region_of_monotone(p);
  return p;
}

// x^n for exponents n in [0, 10000] in double lanes (one per lane or all the same).
inline F8 pow_float_lanes(F8 x, D8 n) {
  const M8 subnormal = x < F8(0x1p-126f);
  const F8 xs = select(subnormal, x * F8(0x1p24f), x);
  const I8 bits = as_int(xs);
  const I8 k = (bits - I8(0x3f3504f3)) >> 23;  // m = xs / 2^k in [sqrt(1/2), sqrt(2))
  const F8 m = as_float(bits - (k << 23));
  const F8 e = to_float(k) - mask_to_zero(subnormal, F8(24.0f));

  const D8 md(m), one(1.0);
  const D8 s = (md - one) / (md + one);
  // ln m / 2 = s (1 + s2/3 + s4/5 + ... + s12/13), Estrin's scheme (short dependency chains).
  const D8 s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
  const D8 a01 = fma(s2, D8(1.0 / 3), one), a23 = fma(s2, D8(1.0 / 7), D8(1.0 / 5));
  const D8 a45 = fma(s2, D8(1.0 / 11), D8(1.0 / 9));
  const D8 series = fma(s8, fma(s4, D8(1.0 / 13), a45), fma(s4, a23, a01));
  const double two_over_ln2 = 2.0 / std::log(2.0);
  const D8 log2x = fma(s * series, D8(two_over_ln2), D8(e));
  D8 t = n * log2x;
  t = min(max(t, D8(-25.0)), D8(0.0));  // NaN -> -25 (max returns its second operand)

  const D8 i = floor(t + D8(0.5));
  const D8 g = (t - i) * D8(std::log(2.0));  // |g| <= ln(2)/2
  // e^g = sum g^j / j!, j <= 10, Estrin's scheme.
  const D8 g2 = g * g, g4 = g2 * g2, g8 = g4 * g4;
  auto c = [](int j) {
    double f = 1.0;  // j!
    for (int factor = 2; factor <= j; ++factor) f *= factor;
    return D8(1.0 / f);
  };
  const D8 b01 = fma(g, c(1), c(0)), b23 = fma(g, c(3), c(2)), b45 = fma(g, c(5), c(4));
  const D8 b67 = fma(g, c(7), c(6)), b89 = fma(g, c(9), c(8));
  const D8 b03 = fma(g2, b23, b01), b47 = fma(g2, b67, b45), b8a = fma(g2, c(10), b89);
  const D8 ex = fma(g8, b8a, fma(g4, b47, b03));
  const F8 y = to_float(ex);
  return detail::apply_contract(x, as_float(as_int(y) + (to_int(i) << 23)));
}

struct PowFloatKernel {
  D8 n;
  explicit PowFloatKernel(const Prepared& p) : n(p.constants<PowFloatConstants>().n) {}
  F8 operator()(F8 x) const { return pow_float_lanes(x, n); }
};

// n per lane: the same kernel with each lane's n, so a lane gives Prepared(n)'s bits for the
// same n. Bound: the per-n bound, which does not depend on n.
struct PowFloatVaryingKernel {
  explicit PowFloatVaryingKernel(const PreparedRange&) {}
  F8 operator()(F8 x, F8 n) const { return pow_float_lanes(x, D8(n)); }
};

PreparedRange prepare_range_pow_float(const Method& self, double n_lo, double n_hi) {
  PreparedRange p = detail::prepared_range_for(self, n_lo, n_hi);
  p.bound = detail::kFlushError + 1e-11;
  p.zero_below = detail::zero_region_of_monotone_range(p);
  return p;
}

}  // namespace

extern const Method kPowFloat{{"pow-float", "exp2(n log2 x) in double lanes, rounded once to float",
                               "atanh series (A&S 1964), glibc powf reduction (Nagy 2017)",
                               BoundKind::certified, 22.0},
                              Family::pow_float, prepare_pow_float,
                              detail::eval_lanes<PowFloatKernel>,
                              detail::eval_span<PowFloatKernel>, prepare_range_pow_float,
                              detail::eval_varying_lanes<PowFloatVaryingKernel>,
                              detail::eval_varying_span<PowFloatVaryingKernel>};

}  // namespace specula::cosn

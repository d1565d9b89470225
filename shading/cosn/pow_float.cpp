// pow-float: x^n to float precision in the lanes, evaluated in double lanes (D8).
//
// Formula: m, e from the float bits (x = m 2^e, m in [sqrt(1/2), sqrt(2))); s = (m-1)/(m+1),
// ln m = 2 atanh s = 2 (s + s^3/3 + ... + s^15/15) (|s| <= 0.1716, truncation < 1e-14 relative);
// t = n (e + ln m / ln 2) in double; 2^t = 2^i * exp(f ln 2), f in [-1/2, 1/2), Taylor to
// degree 12 (< 1e-14 relative); rounded to float once, then scaled by 2^i exactly.
// Source: the classic atanh series for log (e.g. Abramowitz & Stegun 4.1.28, 1964) and the
// reduction of glibc powf (Szabolcs Nagy, 2017: evaluate in double, round once).
// Cost: ~40 double-lane ops incl. one division (~26 ns per eight lanes, README).
// Error: one float rounding of a value in [0.7, 1.42] (<= 2^-24 relative) plus < 1e-11 from the
// double evaluation, or the flush below 2^-24. Certified bound 2^-24 + 1e-11; measured max abs
// error 6.0e-8 for every n (specula cosn accuracy). Valid for every x and n in [0, 10000].
#include <cmath>

#include "shading/cosn/method_support.h"

namespace specula::cosn {
namespace {

Prepared prepare_pow_float(double n) {
  Prepared p = detail::prepared_for(kPowFloat, n);
  detail::put_double(p, 0, detail::clamp_exponent(n));
  p.bound = detail::kFlushError + 1e-11;
  return p;
}

struct PowFloatKernel {
  D8 n;
  explicit PowFloatKernel(const Prepared& p) : n(detail::get_double(p, 0)) {}
  F8 operator()(F8 x) const;
};

inline F8 PowFloatKernel::operator()(F8 x) const {
  const M8 subnormal = x < F8(0x1p-126f);
  const F8 xs = select(subnormal, x * F8(0x1p24f), x);
  const I8 bits = as_int(xs);
  const I8 k = (bits - I8(0x3f3504f3)) >> 23;  // m = xs / 2^k in [sqrt(1/2), sqrt(2))
  const F8 m = as_float(bits - (k << 23));
  const F8 e = to_float(k) - mask_to_zero(subnormal, F8(24.0f));

  const D8 md(m), one(1.0);
  const D8 s = (md - one) / (md + one);
  const D8 s2 = s * s;
  D8 series(1.0 / 15.0);
  for (int j = 13; j >= 1; j -= 2) series = fma(series, s2, D8(1.0 / j));
  const double two_over_ln2 = 2.0 / std::log(2.0);
  const D8 log2x = fma(s * series, D8(two_over_ln2), D8(e));
  D8 t = n * log2x;
  t = min(max(t, D8(-25.0)), D8(0.0));  // NaN -> -25 (max returns its second operand)

  const D8 i = floor(t + D8(0.5));
  const D8 g = (t - i) * D8(std::log(2.0));  // |g| <= ln(2)/2
  D8 ex(1.0 / 479001600.0);                  // 1/12!
  double factorial = 479001600.0;
  for (int j = 11; j >= 0; --j) {
    factorial /= (j + 1);
    ex = fma(ex, g, D8(1.0 / factorial));
  }
  const F8 y = to_float(ex);
  return detail::apply_contract(x, as_float(as_int(y) + (to_int(i) << 23)));
}

}  // namespace

const Method kPowFloat{"pow-float", "exp2(n log2 x) in double lanes, rounded once to float",
                       "atanh series (A&S 1964), glibc powf reduction (Nagy 2017)", 26.0,
                       prepare_pow_float, detail::eval_lanes<PowFloatKernel>,
                       detail::eval_span<PowFloatKernel>};

}  // namespace specula::cosn

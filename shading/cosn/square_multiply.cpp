// square-multiply: x^floor(n) by binary exponentiation, times x^frac(n) for fractional n.
//
// Formula: right-to-left binary powering (Knuth, TAOCP vol. 2, 4.6.3, 1969) carried out on the
// COMPLEMENTS d = 1 - y of the partial powers: squaring is d' = d(2 - d) = fma(-d, d, 2d) and a
// product is 1 - (1-a)(1-b) = fma(-a, b, a + b); the result is 1 - d. Near x = 1, where x^n is
// large and the plain product loses n*u relative accuracy (6e-5 at n = 1000), the complement
// keeps every rounding small (first-order argument below). frac(n) > 0: times
// exp2(frac * log2 x) with the exp2-poly-precise kernel (exp2_log2.h).
// Source: Knuth 1969 (binary powering); complement form: this project.
// Cost: floor(log2 n) squarings + popcount(floor n) - 1 products (1 and 2 fma each), plus the
// exp2-poly-precise kernel for a fractional part.
// Certified bound: a rounding of relative size u in an intermediate complement d_z of
// z = x^m perturbs the result by at most u * max_z p (1 - z) z^(p-1) <= u (p = n/m >= 1), so
// bound = u (1 + S + 3 P) (S squarings, P products; the first u is d = 1 - x) + 2^-25 (1 - d)
// + the precise kernel's bound when frac(n) > 0 + 2^-25 (that product) + the flush, all times
// (1 + 1e-3) for second-order terms (measured errors: docs/data/cosn_accuracy.csv). Valid for
// every x and n in [0, 10000]; no subnormal intermediates (complements are in [2^-48, 1]).
#include <algorithm>
#include <bit>
#include <cmath>

#include "shading/cosn/cosn_coefficients.h"
#include "shading/cosn/exp2_log2.h"

namespace specula::cosn {
namespace {
namespace k = coefficients;

struct SquareMultiplyConstants {
  static constexpr Family kFamily = Family::square_multiply;
  unsigned integer_part;  // floor(n), the exponent of the binary powering
  float frac;             // n - floor(n) in [0, 1), the exponent of the exp2-poly factor
};

// The certified bound for integer part `bits`, with or without a fractional part.
double bound_for(unsigned bits, bool has_frac) {
  const int squarings = bits ? std::bit_width(bits) - 1 : 0;
  const int products = bits ? std::popcount(bits) - 1 : 0;
  const double u = detail::kUnitRoundoff;
  double bound = (bits ? u * (1 + squarings + 3 * products) + 0x1p-25 : 0.0);
  if (has_frac)
    bound += detail::pow_exp2_log2_bound(k::kLog2Q7RelError + detail::kPolySlack,
                                         k::kExp2P5RelError + detail::kPolySlack) +
             0x1p-25;
  return bound * (1.0 + 1e-3) + detail::kFlushError;
}

Prepared prepare_square_multiply(const Method& self, double n) {
  Prepared p = detail::prepared_for(self, n);
  const double nc = detail::clamp_exponent(n);
  const unsigned bits = static_cast<unsigned>(std::floor(nc));
  const double frac = nc - bits;
  p.set_constants(SquareMultiplyConstants{bits, static_cast<float>(frac)});
  p.bound = bound_for(bits, frac > 0.0);
  return p;
}

struct SquareMultiplyKernel {
  unsigned integer_part;
  F8 frac;
  bool has_frac;
  explicit SquareMultiplyKernel(const Prepared& p)
      : SquareMultiplyKernel(p.constants<SquareMultiplyConstants>()) {}
  explicit SquareMultiplyKernel(const SquareMultiplyConstants& c)
      : integer_part(c.integer_part), frac(c.frac), has_frac(c.frac > 0.0f) {}
  F8 operator()(F8 x) const;
};

inline F8 SquareMultiplyKernel::operator()(F8 x) const {
  const F8 d = F8(1.0f) - x;
  F8 base = d, acc = F8::zero();
  bool have_acc = false;
  for (unsigned bits = integer_part; bits != 0;) {
    if (bits & 1u) {
      acc = have_acc ? fma(-acc, base, acc + base) : base;
      have_acc = true;
    }
    bits >>= 1;
    if (bits != 0) base = fma(-base, base, base + base);
  }
  F8 y = F8(1.0f) - acc;  // x^0 = 1 when floor(n) = 0
  if (has_frac) y = y * detail::pow_exp2_log2(x, frac, k::kLog2Q7, k::kExp2P5);
  return detail::apply_contract(x, y);
}

// n per lane: the binary powering over every bit position up to the range's largest integer
// part, each product applied only in the lanes whose floor(n) has that bit (a lane's first
// product, from the complement 0, is exact: fma(-0, b, 0 + b) = b), so each lane rounds exactly
// as Prepared(n) does and gives its bits for the same n; then the fractional factor where
// frac(n) > 0. Bound: certified, the largest per-n bound over the integer parts in the range
// (with the fractional term wherever the range holds a non-integer n).
struct SquareMultiplyRangeConstants {
  static constexpr Family kFamily = Family::square_multiply;
  unsigned max_integer_part;  // floor(n_hi)
};

struct SquareMultiplyVaryingKernel {
  unsigned max_integer_part;
  explicit SquareMultiplyVaryingKernel(const PreparedRange& p)
      : max_integer_part(p.constants<SquareMultiplyRangeConstants>().max_integer_part) {}
  F8 operator()(F8 x, F8 n) const {
    const F8 whole = floor(n);
    const I8 integer_part = to_int(whole);
    const F8 frac = n - whole;  // exact
    const F8 d = F8(1.0f) - x;
    F8 base = d, acc = F8::zero();
    for (unsigned bit = 1; bit != 0 && bit <= max_integer_part; bit <<= 1) {
      const M8 take = (integer_part & I8(static_cast<int32_t>(bit))) != I8(0);
      acc = select(take, fma(-acc, base, acc + base), acc);
      if ((bit << 1) <= max_integer_part) base = fma(-base, base, base + base);
    }
    F8 y = F8(1.0f) - acc;
    const M8 has_frac = frac > F8::zero();
    if (any(has_frac))
      y = select(has_frac, y * detail::pow_exp2_log2(x, frac, k::kLog2Q7, k::kExp2P5), y);
    return detail::apply_contract(x, y);
  }
};

PreparedRange prepare_range_square_multiply(const Method& self, double n_lo, double n_hi) {
  PreparedRange p = detail::prepared_range_for(self, n_lo, n_hi);
  const unsigned lo = static_cast<unsigned>(std::floor(p.n_lo)),
                 hi = static_cast<unsigned>(std::floor(p.n_hi));
  p.set_constants(SquareMultiplyRangeConstants{hi});
  const bool has_frac = p.n_lo != p.n_hi || p.n_lo != std::floor(p.n_lo);
  double bound = 0.0;
  for (unsigned bits = lo; bits <= hi; ++bits) bound = std::max(bound, bound_for(bits, has_frac));
  p.bound = bound;
  return p;
}

}  // namespace

extern const Method kSquareMultiply{{"square-multiply",
                                     "x^floor(n) by squaring (complement form) * x^frac(n)",
                                     "Knuth 1969 (binary powering)", BoundKind::certified, 10.5},
                                    Family::square_multiply, prepare_square_multiply,
                                    detail::eval_lanes<SquareMultiplyKernel>,
                                    detail::eval_span<SquareMultiplyKernel>,
                                    prepare_range_square_multiply,
                                    detail::eval_varying_lanes<SquareMultiplyVaryingKernel>,
                                    detail::eval_varying_span<SquareMultiplyVaryingKernel>};

}  // namespace specula::cosn

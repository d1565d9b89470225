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

Prepared prepare_square_multiply(const Method& self, double n) {
  Prepared p = detail::prepared_for(self, n);
  const double nc = detail::clamp_exponent(n);
  const unsigned bits = static_cast<unsigned>(std::floor(nc));
  const double frac = nc - bits;
  p.set_constants(SquareMultiplyConstants{bits, static_cast<float>(frac)});
  const int squarings = bits ? std::bit_width(bits) - 1 : 0;
  const int products = bits ? std::popcount(bits) - 1 : 0;
  const double u = detail::kUnitRoundoff;
  double bound = (bits ? u * (1 + squarings + 3 * products) + 0x1p-25 : 0.0);
  if (frac > 0.0)
    bound += detail::pow_exp2_log2_bound(k::kLog2Q7RelError + detail::kPolySlack,
                                         k::kExp2P5RelError + detail::kPolySlack) +
             0x1p-25;
  p.bound = bound * (1.0 + 1e-3) + detail::kFlushError;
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

}  // namespace

extern const Method kSquareMultiply{{"square-multiply",
                                     "x^floor(n) by squaring (complement form) * x^frac(n)",
                                     "Knuth 1969 (binary powering)", BoundKind::certified, 10.5},
                                    Family::square_multiply, prepare_square_multiply,
                                    detail::eval_lanes<SquareMultiplyKernel>,
                                    detail::eval_span<SquareMultiplyKernel>};

}  // namespace specula::cosn

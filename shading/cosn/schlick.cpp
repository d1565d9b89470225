// schlick: Schlick's rational replacement for the Phong power.
//
// Formula: x / (n - n*x + x), computed as x / fma(n, 1 - x, x).  Source: Christophe Schlick,
// "A Fast Alternative to Phong's Specular Model", Graphics Gems IV, 1994.  Cost: one fma and one
// division.  It reproduces the highlight's size and shape, not x^n: its error does not fall
// with n (measured: docs/data/cosn_accuracy.csv).  Valid for every x and n in [0, 10000] (n = 0
// gives 1 for x > 0, like x^0).
// Bound: estimated (dense sampling and golden-section refinement of the exact rational
// function, detail::sampled_max_error) plus a proved float rounding term; not a proof.
#include "shading/cosn/method_support.h"

namespace specula::cosn {
namespace {

// No constants beyond the exponent (Prepared::n).
double schlick_model(const Prepared& p, double x) {
  const double n = p.n;
  return x / (n - n * x + x);
}

Prepared prepare_schlick(const Method& self, double n) {
  Prepared p = detail::prepared_for(self, n);
  // Float evaluation: 1 - x exact for x >= 1/2 (else 1 ulp), fma and division one rounding each:
  // relative error <= 4u of a value <= 1.
  p.bound = detail::sampled_max_error(detail::clamp_exponent(n), schlick_model, p) * 1.01 +
            4.0 * detail::kUnitRoundoff;
  return p;
}

struct SchlickKernel {
  F8 n;
  explicit SchlickKernel(const Prepared& p) : n(p.n) {}
  F8 operator()(F8 x) const { return detail::apply_contract(x, x / fma(n, F8(1.0f) - x, x)); }
};

// n per lane: the same formula with each lane's n, so a lane gives Prepared(n)'s bits for the
// same n. Bound: estimated, the largest per-n bound over exponents sampled across the range.
struct SchlickVaryingKernel {
  explicit SchlickVaryingKernel(const PreparedRange&) {}
  F8 operator()(F8 x, F8 n) const { return detail::apply_contract(x, x / fma(n, F8(1.0f) - x, x)); }
};

PreparedRange prepare_range_schlick(const Method& self, double n_lo, double n_hi) {
  PreparedRange p = detail::prepared_range_for(self, n_lo, n_hi);
  p.bound = detail::sampled_range_bound(self, p.n_lo, p.n_hi);
  return p;
}

}  // namespace

extern const Method kSchlick{{"schlick", "x / (n - n*x + x)", "Schlick 1994", BoundKind::estimated,
                              2.2},
                             Family::schlick, prepare_schlick, detail::eval_lanes<SchlickKernel>,
                             detail::eval_span<SchlickKernel>, prepare_range_schlick,
                             detail::eval_varying_lanes<SchlickVaryingKernel>,
                             detail::eval_varying_span<SchlickVaryingKernel>};

}  // namespace specula::cosn

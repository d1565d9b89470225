// exact: x^n by double-precision std::pow, one lane at a time; the reference inside the lanes.
//
// Formula: (float) std::pow((double) x, n), n kept in double.  Source: the C library (glibc pow,
// correctly rounded in practice).  Cost: eight scalar pow calls.
// Error over x in [0, 1], every n: only the final rounding to float (<= 2^-25) and the flush of
// results below 2^-24 (measured: docs/data/cosn_accuracy.csv, README "cos^n methods").
// Bound: 2^-24 (the flush), certified.  Valid for every x and n in [0, 10000].
#include <cmath>

#include "shading/cosn/method_support.h"

namespace specula::cosn {
namespace {

struct ExactConstants {
  static constexpr Family kFamily = Family::exact;
  double n;  // the clamped exponent, kept in double
};

Prepared prepare_exact(const Method& self, double n) {
  Prepared p = detail::prepared_for(self, n);
  p.set_constants(ExactConstants{detail::clamp_exponent(n)});
  // Rounding to float is <= 2^-25; the flush loses < 2^-24; they never apply to the same lane.
  p.bound = detail::kFlushError;
  p.zero_below = detail::zero_region_of_monotone(p);
  return p;
}

struct ExactKernel {
  double n;
  explicit ExactKernel(const Prepared& p) : n(p.constants<ExactConstants>().n) {}
  F8 operator()(F8 x) const {
    alignas(32) float in[8], out[8];
    x.store(in);
    for (int i = 0; i < 8; ++i) out[i] = static_cast<float>(reference(in[i], n));
    return detail::apply_contract(x, F8::load(out));
  }
};

// n per lane: the same double pow with each lane's n (a float, kept in double), so a lane gives
// Prepared(n)'s bits for the same n. Bound: the per-n bound, which does not depend on n.
struct ExactVaryingKernel {
  explicit ExactVaryingKernel(const PreparedRange&) {}
  F8 operator()(F8 x, F8 n) const {
    alignas(32) float in[8], ns[8], out[8];
    x.store(in);
    n.store(ns);
    for (int i = 0; i < 8; ++i) out[i] = static_cast<float>(reference(in[i], ns[i]));
    return detail::apply_contract(x, F8::load(out));
  }
};

PreparedRange prepare_range_exact(const Method& self, double n_lo, double n_hi) {
  PreparedRange p = detail::prepared_range_for(self, n_lo, n_hi);
  p.bound = detail::kFlushError;
  p.zero_below = detail::zero_region_of_monotone_range(p);
  return p;
}

}  // namespace

extern const Method kExact{{"exact", "(float) std::pow((double) x, n)", "C library pow (double)",
                            BoundKind::certified, 99.0},
                           Family::exact, prepare_exact, detail::eval_lanes<ExactKernel>,
                           detail::eval_span<ExactKernel>, prepare_range_exact,
                           detail::eval_varying_lanes<ExactVaryingKernel>,
                           detail::eval_varying_span<ExactVaryingKernel>};

}  // namespace specula::cosn

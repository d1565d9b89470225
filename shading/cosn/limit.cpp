// limit, limit-k4, limit-k8, limit-corrected: x^n from the compound-interest limit
// (1 - n(1-x)/N)^N -> x^n's envelope, N = 2^k, evaluated by k squarings.
//
// Formula: max(0, 1 - (n/N)(1 - x))^N (Lyon, "Phong Shading Reformulation for Hardware
// Renderer Simplification", Apple TR #43, 1993).  `limit` picks N = 2^k from n (the power of
// two nearer to n in 1/N, which minimises the model error ~ 0.27 |1/n - 1/N|); limit-k4 and
// limit-k8 fix N = 16 and N = 256 (cheap, and wrong far from N).  `limit-corrected` (this
// project) adds the second-order term to the base, 1 - r d - (r(1-r)/2) d^2 with r = n/N,
// N = 2^ceil(log2 n), which cancels the d^2 error: the model error is then ~0.17/n^2.
// All four square in COMPLEMENT form (d' = fma(-d, d, 2d), see square_multiply.cpp), so the
// rounding error stays ~ (k + 2) u instead of N u near x = 1.
// Cost: k + 2 fma (k = 10 at n = 1000): ~4-5 ns per eight lanes at n = 8, ~9 ns at n = 1000.
// Measured max abs error (specula cosn accuracy): limit 0.50 (n = 0.5), 1.6e-2 (n = 5), ~1e-7
// at n = 2^k, 1.3e-4 (n = 683), 6.4e-6 (n = 1000); limit-corrected 0.37 (n = 0.5), 4.2e-3
// (n = 5), <= 3e-7 for n >= 8 tested; limit-k8 0.37 (n = 1) .. 7.9e-4 (n = 1000); limit-k4
// 0.36 (n = 1) .. 1.7e-2 (n = 1000). Full table: README "cos^n methods".  Bound: the model error is ESTIMATED (dense sampling + golden-section refinement
// of the exact model, detail::sampled_max_error) plus a rounding term u (k + 3) + 2^-25 and
// the flush: an estimate, not a proof.  Valid for every x and n in [0, 10000].
#include <algorithm>
#include <cmath>

#include "shading/cosn/method_support.h"

namespace specula::cosn {
namespace {

// c[0] = r = n/N, c[1] = second-order coefficient (0 for the classic form); k squarings.
double limit_model(const Prepared& p, double x) {
  const double d = 1.0 - x;
  double db = std::min(d * (p.c[0] + p.c[1] * d), 1.0);
  for (int i = 0; i < p.k; ++i) db = db * (2.0 - db);
  return 1.0 - db;
}

Prepared prepare_with_k(const Method& m, double n, int k, bool corrected) {
  Prepared p = detail::prepared_for(m, n);
  const double nc = detail::clamp_exponent(n);
  p.k = k;
  const double r = nc / std::ldexp(1.0, k);
  p.c[0] = static_cast<float>(r);
  p.c[1] = corrected ? static_cast<float>(0.5 * r * (1.0 - r)) : 0.0f;
  const double rounding = detail::kUnitRoundoff * (k + 3) + 0x1p-25 + detail::kFlushError;
  p.bound = detail::sampled_max_error(nc, limit_model, p) * 1.01 + rounding;
  // Non-decreasing in x: the base's complement d (r + second d), d = 1 - x, grows with d (r >= 0;
  // second = r (1 - r) / 2 >= 0, limit-corrected's r = n / 2^ceil(log2 n) being <= 1), is
  // clamped to 1, then squared with correctly rounded fmas.
  p.zero_below = detail::zero_region_of_monotone(p);
  return p;
}

int ceil_log2(double n) { return n <= 1.0 ? 0 : static_cast<int>(std::ceil(std::log2(n))); }

Prepared prepare_limit(double n) {
  const double nc = detail::clamp_exponent(n);
  const int hi = ceil_log2(nc), lo = std::max(hi - 1, 0);
  // Nearer in 1/N: |1/n - 1/2^lo| vs |1/n - 1/2^hi|.
  const int k = (nc > 0.0 && std::abs(1.0 / nc - std::ldexp(1.0, -lo)) <
                                 std::abs(1.0 / nc - std::ldexp(1.0, -hi)))
                    ? lo
                    : hi;
  return prepare_with_k(kLimit, n, k, false);
}
Prepared prepare_limit_k4(double n) { return prepare_with_k(kLimitK4, n, 4, false); }
Prepared prepare_limit_k8(double n) { return prepare_with_k(kLimitK8, n, 8, false); }
Prepared prepare_limit_corrected(double n) {
  return prepare_with_k(kLimitCorrected, n, ceil_log2(detail::clamp_exponent(n)), true);
}

struct LimitKernel {
  F8 r, second;  // c[0], c[1]
  int squarings;
  explicit LimitKernel(const Prepared& p) : r(p.c[0]), second(p.c[1]), squarings(p.k) {}
  F8 operator()(F8 x) const {
    const F8 d = F8(1.0f) - x;
    // Complement of the base, clamped to 1 (base >= 0); NaN -> 1 (min returns its 2nd operand).
    F8 db = min(d * fma(second, d, r), F8(1.0f));
    for (int i = 0; i < squarings; ++i) db = fma(-db, db, db + db);
    return detail::apply_contract(x, F8(1.0f) - db);
  }
};
constexpr auto eval_limit = detail::eval_lanes<LimitKernel>;
constexpr auto eval_limit_span = detail::eval_span<LimitKernel>;

}  // namespace

const Method kLimit{"limit", "max(0, 1 - n(1-x)/2^k)^(2^k), 2^k nearest n",
                    "Lyon 1993", 9.0, prepare_limit, eval_limit, eval_limit_span};
const Method kLimitK4{"limit-k4", "max(0, 1 - n(1-x)/16)^16", "Lyon 1993", 3.7,
                      prepare_limit_k4, eval_limit, eval_limit_span};
const Method kLimitK8{"limit-k8", "max(0, 1 - n(1-x)/256)^256", "Lyon 1993", 7.0,
                      prepare_limit_k8, eval_limit, eval_limit_span};
const Method kLimitCorrected{"limit-corrected",
                             "max(0, 1 - r d - r(1-r)/2 d^2)^(2^k), d = 1-x, r = n/2^k",
                             "Lyon 1993 + second-order base (this project)", 8.8,
                             prepare_limit_corrected, eval_limit, eval_limit_span};

}  // namespace specula::cosn

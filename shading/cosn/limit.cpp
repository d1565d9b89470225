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
// Cost: k + 2 fma (k = 10 at n = 1000). limit and limit-corrected are exact at n = 2^k and
// accurate for large n, but fail for n < 1 and between small powers of two; limit-k4 and
// limit-k8 are accurate in shape only (measured: docs/data/cosn_accuracy.csv).
// Bound: estimated: the model error by dense sampling + golden-section refinement of the exact
// model (detail::sampled_max_error), plus a proved rounding term u (k + 3) + 2^-25 and the
// flush; not a proof.  Valid for every x and n in [0, 10000].
#include <algorithm>
#include <cmath>

#include "shading/cosn/method_support.h"

namespace specula::cosn {
namespace {

// The base is 1 - d (r + second d), d = 1 - x, raised to N = 2^squarings.
struct LimitConstants {
  static constexpr Family kFamily = Family::limit;
  float r;        // n / N, the first-order coefficient
  float second;   // r (1 - r) / 2 for limit-corrected, 0 for the classic form
  int squarings;  // k, with N = 2^k
};

double limit_model(const Prepared& p, double x) {
  const LimitConstants& c = p.constants<LimitConstants>();
  const double d = 1.0 - x;
  double db = std::min(d * (c.r + c.second * d), 1.0);
  for (int i = 0; i < c.squarings; ++i) db = db * (2.0 - db);
  return 1.0 - db;
}

Prepared prepare_with_k(const Method& m, double n, int k, bool corrected) {
  Prepared p = detail::prepared_for(m, n);
  const double nc = detail::clamp_exponent(n);
  const double r = nc / std::ldexp(1.0, k);
  p.set_constants(LimitConstants{static_cast<float>(r),
                                 corrected ? static_cast<float>(0.5 * r * (1.0 - r)) : 0.0f, k});
  const double rounding = detail::kUnitRoundoff * (k + 3) + 0x1p-25 + detail::kFlushError;
  p.bound = detail::sampled_max_error(nc, limit_model, p) * 1.01 + rounding;
  // Non-decreasing in x: the base's complement d (r + second d), d = 1 - x, grows with d (r >= 0;
  // second = r (1 - r) / 2 >= 0, limit-corrected's r = n / 2^ceil(log2 n) being <= 1), is
  // clamped to 1, then squared with correctly rounded fmas.
  p.zero_below = detail::zero_region_of_monotone(p);
  return p;
}

int ceil_log2(double n) { return n <= 1.0 ? 0 : static_cast<int>(std::ceil(std::log2(n))); }

Prepared prepare_limit(const Method& self, double n) {
  const double nc = detail::clamp_exponent(n);
  const int hi = ceil_log2(nc), lo = std::max(hi - 1, 0);
  // Nearer in 1/N: |1/n - 1/2^lo| vs |1/n - 1/2^hi|.
  const int k = (nc > 0.0 && std::abs(1.0 / nc - std::ldexp(1.0, -lo)) <
                                 std::abs(1.0 / nc - std::ldexp(1.0, -hi)))
                    ? lo
                    : hi;
  return prepare_with_k(self, n, k, false);
}
Prepared prepare_limit_k4(const Method& self, double n) {
  return prepare_with_k(self, n, 4, false);
}
Prepared prepare_limit_k8(const Method& self, double n) {
  return prepare_with_k(self, n, 8, false);
}
Prepared prepare_limit_corrected(const Method& self, double n) {
  return prepare_with_k(self, n, ceil_log2(detail::clamp_exponent(n)), true);
}

struct LimitKernel {
  F8 r, second;
  int squarings;
  explicit LimitKernel(const Prepared& p) : LimitKernel(p.constants<LimitConstants>()) {}
  explicit LimitKernel(const LimitConstants& c)
      : r(c.r), second(c.second), squarings(c.squarings) {}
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

// n per lane. Each lane takes the constants prepare gives its n, computed as prepare does: k
// (limit: the power of two nearer in 1/N, decided in double lanes; limit-corrected: ceil(log2 n)
// from the float's bits; limit-k4/k8: fixed), r = n / 2^k (exact: a power of two), second =
// r (1 - r) / 2 in double lanes rounded once, as prepare's double expression; then k squarings
// in the lanes that still need them, up to the range's largest k. So a lane gives Prepared(n)'s
// bits for the same n. Bound: estimated, the largest per-n bound over exponents sampled across
// the range (sampled_range_bound, which includes the powers of two where k changes).
enum class KRule { nearest, ceil_log2, fixed };

// ceil(log2 n) for n > 1 from the float's bits (the exponent, plus 1 unless n is a power of two);
// 0 for n <= 1 (and NaN, which clamp_to_range has removed).
inline I8 ceil_log2_lanes(F8 n) {
  const I8 b = as_int(n);
  const I8 e = srl(b, 23) - I8(127);
  const I8 up = select((b & I8(0x007fffff)) != I8(0), I8(1), I8(0));
  return select(n > F8(1.0f), e + up, I8(0));
}

template <KRule rule, int fixed_k>
struct LimitVaryingKernel {
  int max_squarings;
  explicit LimitVaryingKernel(const PreparedRange& p)
      : max_squarings(rule == KRule::fixed ? fixed_k : ceil_log2(p.n_hi)) {}
  static int ceil_log2(double n) { return n <= 1.0 ? 0 : static_cast<int>(std::ceil(std::log2(n))); }
  F8 operator()(F8 x, F8 n) const {
    I8 k(fixed_k);
    if constexpr (rule != KRule::fixed) {
      const I8 hi = ceil_log2_lanes(n);
      k = hi;
      if constexpr (rule == KRule::nearest) {
        const I8 lo = max(hi - I8(1), I8(0));
        const D8 inv = D8(1.0) / D8(n);
        const D8 at_lo = inv - D8(as_float((I8(127) - lo) << 23)),
                 at_hi = inv - D8(as_float((I8(127) - hi) << 23));
        const M8 nearer_lo = (max(at_lo, -at_lo) < max(at_hi, -at_hi)) & (n > F8::zero());
        k = select(nearer_lo, lo, hi);
      }
    }
    const F8 r = n * as_float((I8(127) - k) << 23);  // n / 2^k, exact
    F8 second = F8::zero();
    if constexpr (rule == KRule::ceil_log2) {
      const D8 rd(r);
      second = to_float(D8(0.5) * rd * (D8(1.0) - rd));
    }
    const F8 d = F8(1.0f) - x;
    F8 db = min(d * fma(second, d, r), F8(1.0f));
    for (int i = 0; i < max_squarings; ++i)
      db = select(I8(i) < k, fma(-db, db, db + db), db);
    return detail::apply_contract(x, F8(1.0f) - db);
  }
};

PreparedRange prepare_range_sampled(const Method& self, double n_lo, double n_hi) {
  PreparedRange p = detail::prepared_range_for(self, n_lo, n_hi);
  p.bound = detail::sampled_range_bound(self, p.n_lo, p.n_hi);
  return p;
}

template <KRule rule, int fixed_k = 0>
constexpr auto eval_limit_varying = detail::eval_varying_lanes<LimitVaryingKernel<rule, fixed_k>>;
template <KRule rule, int fixed_k = 0>
constexpr auto eval_limit_varying_span = detail::eval_varying_span<LimitVaryingKernel<rule, fixed_k>>;

}  // namespace

extern const Method kLimit{{"limit", "max(0, 1 - n(1-x)/2^k)^(2^k), 2^k nearest n", "Lyon 1993",
                            BoundKind::estimated, 9.0},
                           Family::limit, prepare_limit, eval_limit, eval_limit_span,
                           prepare_range_sampled, eval_limit_varying<KRule::nearest>,
                           eval_limit_varying_span<KRule::nearest>};
extern const Method kLimitK4{{"limit-k4", "max(0, 1 - n(1-x)/16)^16", "Lyon 1993",
                              BoundKind::estimated, 3.7},
                             Family::limit, prepare_limit_k4, eval_limit, eval_limit_span,
                             prepare_range_sampled, eval_limit_varying<KRule::fixed, 4>,
                             eval_limit_varying_span<KRule::fixed, 4>};
extern const Method kLimitK8{{"limit-k8", "max(0, 1 - n(1-x)/256)^256", "Lyon 1993",
                              BoundKind::estimated, 7.0},
                             Family::limit, prepare_limit_k8, eval_limit, eval_limit_span,
                             prepare_range_sampled, eval_limit_varying<KRule::fixed, 8>,
                             eval_limit_varying_span<KRule::fixed, 8>};
extern const Method kLimitCorrected{
    {"limit-corrected", "max(0, 1 - r d - r(1-r)/2 d^2)^(2^k), d = 1-x, r = n/2^k",
     "Lyon 1993 + second-order base (this project)", BoundKind::estimated, 8.8},
    Family::limit, prepare_limit_corrected, eval_limit, eval_limit_span, prepare_range_sampled,
    eval_limit_varying<KRule::ceil_log2>, eval_limit_varying_span<KRule::ceil_log2>};

}  // namespace specula::cosn

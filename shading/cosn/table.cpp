// table: x^n from a per-exponent table with linear interpolation.
//
// Formula: 256 equal intervals on [x0, 1], x0 = 2^(-25/n) for n >= 1 (below it x^n < 2^-25 and
// the flush returns 0) and x0 = 0 for n < 1; entries v_j = x_j^n and slopes v_(j+1) - v_j in
// float; y = v_j + s_j * frac, one gather each.
// Source: the classic lookup table with linear interpolation (e.g. Bishop & Weimer, "Fast
// Phong Shading", SIGGRAPH 1986, tabulate the power; here per material).
// Cost: 2 gathers + 6 ops, 2 KiB per prepared exponent (one heap block, shared by copies).
// The error grows with n (the chord error of a sharper lobe) and is large for n < 1, where
// x^n has an infinite slope at 0 (measured: docs/data/cosn_accuracy.csv).
// Certified bound: on each interval the chord error of the convex/concave x^n is maximal where
// f'(x) = chord slope (computed exactly in prepare), plus float rounding of the entries (2^-25),
// of the index arithmetic (3u relative of t, times the slope: 3u n (1 - x0)), of the fma
// (2^-25), and the flush. Valid for every x and n in [0, 10000].
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "shading/cosn/method_support.h"

namespace specula::cosn {
namespace {

constexpr int kIntervals = 256;

struct TableConstants {
  static constexpr Family kFamily = Family::table;
  const float* values;  // kIntervals + 1 entries v_j, then kIntervals + 1 slopes (Prepared::storage)
  float x0;             // the grid's start
  float inv_h;          // 1 / interval width, in intervals per unit of x
};

Prepared prepare_table(const Method& self, double n) {
  Prepared p = detail::prepared_for(self, n);
  const double nc = detail::clamp_exponent(n);
  // The grid is defined by the float constants eval uses, so that only the index arithmetic
  // rounds: x_j = x0 + j * h with x0 and 1/h as floats.
  const float x0 = nc >= 1.0 ? static_cast<float>(std::exp2(-25.0 / nc)) : 0.0f;
  const float inv_h = static_cast<float>(kIntervals / (1.0 - x0));
  const double h = 1.0 / inv_h;
  auto table = std::make_shared<std::vector<float>>(2 * kIntervals + 2);
  std::vector<double> v(kIntervals + 1);
  for (int j = 0; j <= kIntervals; ++j) v[j] = std::pow(x0 + j * h, nc);  // pow(0, 0) = 1
  double chord = 0.0;
  for (int j = 0; j < kIntervals; ++j) {
    (*table)[j] = static_cast<float>(v[j]);
    (*table)[kIntervals + 1 + j] = static_cast<float>(v[j + 1] - v[j]);
    // Max |x^n - chord| on [a, a + h]: where n x^(n-1) = slope (x^n is convex or concave).
    const double a = x0 + j * h, slope = (v[j + 1] - v[j]) / h;
    if (nc != 0.0 && nc != 1.0 && slope > 0.0) {
      double xs = std::pow(slope / nc, 1.0 / (nc - 1.0));
      xs = std::clamp(xs, a, a + h);
      chord = std::max(chord, std::abs(std::pow(xs, nc) - (v[j] + slope * (xs - a))));
    }
  }
  // For 0 < n < 1 the point above may lie below every float (or slope / n overflow, for n near
  // 0): x^n then jumps from 0 to about 1 between x = 0 and the smallest positive float, 2^-149.
  if (nc > 0.0 && nc < 1.0) {
    const double tiniest = std::ldexp(1.0, -149);
    chord = std::max(chord, std::pow(tiniest, nc) - (v[0] + (v[1] - v[0]) / h * tiniest));
  }
  (*table)[kIntervals] = static_cast<float>(v[kIntervals]);
  (*table)[2 * kIntervals + 1] = 0.0f;
  p.set_constants(TableConstants{table->data(), x0, inv_h});
  p.storage = std::move(table);
  const double u = detail::kUnitRoundoff;
  p.bound = (chord + 2 * 0x1p-25 + 3 * u * nc * (1.0 - x0) + 2 * u) * (1.0 + 1e-6) +
            detail::kFlushError;
  return p;
}

struct TableKernel {
  const float* values;
  F8 x0, inv_h;
  explicit TableKernel(const Prepared& p) : TableKernel(p.constants<TableConstants>()) {}
  explicit TableKernel(const TableConstants& c) : values(c.values), x0(c.x0), inv_h(c.inv_h) {}
  F8 operator()(F8 x) const {
    const float* slopes = values + kIntervals + 1;
    // t in [0, kIntervals] (NaN -> 0 via max's second operand), j = floor(t) in [0, kIntervals].
    const F8 t = min(max((x - x0) * inv_h, F8(0.0f)), F8(static_cast<float>(kIntervals)));
    const F8 j = floor(t);
    const I8 idx = to_int(j);
    const F8 y = fma(gather(slopes, idx), t - j, gather(values, idx));
    return detail::apply_contract(x, y);
  }
};

}  // namespace

extern const Method kTable{{"table", "lerp in a 256-interval table of x^n on [2^(-25/n), 1]",
                            "lookup table with lerp (Bishop & Weimer 1986)", BoundKind::certified,
                            9.6},
                           Family::table, prepare_table, detail::eval_lanes<TableKernel>,
                           detail::eval_span<TableKernel>};

}  // namespace specula::cosn

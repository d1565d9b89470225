// sg: the spherical-Gaussian form exp2(a (x - 1)) with a fitted a(n).
//
// Formula: 2^(a(n) (x - 1)); a(n)/n is tabulated by scripts/fit_cosn.py (the minimax a for each
// n = 2^(-2 + i/4), n from 1/4 to 16384; a/n -> 1/ln 2 for large n, where x^n ~ e^(-n(1-x)))
// and interpolated linearly in log2 n.  2^t by the exp2 polynomial of degree 4 (exp2_log2.h).
// Source: Wang et al., "All-Frequency Rendering of Dynamic, Spatially-Varying Reflectance",
// SIGGRAPH Asia 2009 (SG fit of the Phong lobe); Lagarde, "Spherical Gaussian approximation for
// Blinn-Phong, Phong and Fresnel", 2012.
// Cost: a sub and a mul, clamp, round, 4 fma, exponent add.  The error falls roughly as 1/n
// (the lobe's shape, not the fit, limits it; measured: docs/data/cosn_accuracy.csv).
// Bound: estimated: the model error by dense sampling + refinement (sampled_max_error), plus
// the certified evaluation error of the exp2 kernel; not a proof.
// Valid for every x and n in [0, 10000].
#include <algorithm>
#include <cmath>

#include "shading/cosn/cosn_coefficients.h"
#include "shading/cosn/exp2_log2.h"

namespace specula::cosn {
namespace {
namespace k = coefficients;

struct SgConstants {
  static constexpr Family kFamily = Family::sg;
  float a;  // the lobe sharpness a(n), in 1 / (unit of x): y = 2^(a (x - 1))
};

double sg_model(const Prepared& p, double x) {
  return std::exp2(p.constants<SgConstants>().a * (x - 1.0));
}

double fitted_a(double n) {
  if (n <= 0.0) return 0.0;
  const double pos = (std::log2(n) - k::kSgLog2NFirst) / k::kSgLog2NStep;
  const double clamped = std::clamp(pos, 0.0, static_cast<double>(k::kSgCount - 1));
  const int i = std::min(static_cast<int>(clamped), k::kSgCount - 2);
  const double w = clamped - i;
  return n * ((1.0 - w) * k::kSgRatio[i] + w * k::kSgRatio[i + 1]);
}

Prepared prepare_sg(const Method& self, double n) {
  Prepared p = detail::prepared_for(self, n);
  const double nc = detail::clamp_exponent(n);
  p.set_constants(SgConstants{static_cast<float>(fitted_a(nc))});
  // t = a (x - 1): rounded a, x - 1 and the product: relative 3u, as in pow_exp2_log2_bound
  // with a zero log2 error.
  const double eval = detail::pow_exp2_log2_bound(0.0, k::kExp2P4RelError + detail::kPolySlack);
  p.bound = detail::sampled_max_error(nc, sg_model, p) * 1.01 + eval;
  return p;
}

struct SgKernel {
  F8 a;
  explicit SgKernel(const Prepared& p) : a(p.constants<SgConstants>().a) {}
  F8 operator()(F8 x) const {
    return detail::apply_contract(x, detail::exp2_poly_clamped(a * (x - F8(1.0f)), k::kExp2P4));
  }
};

}  // namespace

extern const Method kSg{{"sg", "exp2(a(n) (x - 1)), a(n) minimax-fitted",
                         "Wang et al. 2009 (SG lobes)", BoundKind::estimated, 2.9},
                        Family::sg, prepare_sg, detail::eval_lanes<SgKernel>,
                        detail::eval_span<SgKernel>};

}  // namespace specula::cosn

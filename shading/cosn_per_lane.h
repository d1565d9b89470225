// cos^n with its exponent n per lane, for materials whose roughness texture gives every pixel
// its own n: x^n = exp2(n·log2 x) with the degree-5 minimax log2 and exp2 polynomials of the
// exp2-poly family (cosn/exp2_log2.h), whose reduction takes n per lane at no extra cost. The
// bound is that family's, independent of n (pow_exp2_log2_bound(kLog2Q5RelError, kExp2P5RelError)),
// so it holds over any range of n. Contract as every method's (docs/design.md).
#pragma once

#include "shading/cosn/cosn_coefficients.h"
#include "shading/cosn/exp2_log2.h"
#include "shading/cosn/method_support.h"

namespace specula {

// x^n per lane, n in [0, 10000] per lane.
inline F8 cosn_per_lane(F8 x, F8 n) {
  namespace k = cosn::coefficients;
  return cosn::detail::apply_contract(x, cosn::detail::pow_exp2_log2(x, n, k::kLog2Q5, k::kExp2P5));
}

}  // namespace specula

// Peers of `specula cosn bench` (see cosn_peers.h). This is the one file outside the lane
// types that touches __m256, and only to hand F8::v to the libraries' vector ABIs.
#include "apps/cosn_peers.h"

#include <cmath>

#if defined(SPECULA_SIMD_AVX2) && defined(SPECULA_HAVE_SLEEF)
#include <sleef.h>
#endif

#if defined(SPECULA_SIMD_AVX2)
// glibc libmvec: the AVX2 ("d" = ymm, 8 lanes, "vv" = two vector arguments) variant of powf.
extern "C" __m256 _ZGVdN8vv_powf(__m256 x, __m256 y);
#endif

namespace specula::cli::cosn_cli {
namespace {

F8 scalar_powf(F8 x, F8 n) {
  alignas(32) float xs[8], ns[8], ys[8];
  x.store(xs);
  n.store(ns);
  for (int i = 0; i < 8; ++i) ys[i] = std::pow(xs[i], ns[i]);
  return F8::load(ys);
}

#if defined(SPECULA_SIMD_AVX2)
F8 libmvec_powf(F8 x, F8 n) { return _ZGVdN8vv_powf(x.v, n.v); }
#endif
#if defined(SPECULA_SIMD_AVX2) && defined(SPECULA_HAVE_SLEEF)
F8 sleef_powf_u10(F8 x, F8 n) { return Sleef_powf8_u10avx2(x.v, n.v); }
F8 sleef_fastpowf_u3500(F8 x, F8 n) { return Sleef_fastpowf8_u3500avx2(x.v, n.v); }
F8 sleef_exp2_log2_u35(F8 x, F8 n) {
  return Sleef_exp2f8_u35avx2((n * F8(Sleef_log2f8_u35avx2(x.v))).v);
}
#endif

}  // namespace

const std::vector<PowPeer>& pow_peers() {
  static const std::vector<PowPeer> peers = {
      {"powf", "scalar std::pow(float, float) loop (glibc powf)", scalar_powf},
#if defined(SPECULA_SIMD_AVX2)
      {"mvec", "glibc libmvec _ZGVdN8vv_powf", libmvec_powf},
#endif
#if defined(SPECULA_SIMD_AVX2) && defined(SPECULA_HAVE_SLEEF)
      {"sleef-u10", "SLEEF 3.5 Sleef_powf8_u10avx2", sleef_powf_u10},
      {"sleef-fast", "SLEEF 3.5 Sleef_fastpowf8_u3500avx2", sleef_fastpowf_u3500},
      {"sleef-e2l2", "SLEEF 3.5 exp2f8_u35(n * log2f8_u35(x))", sleef_exp2_log2_u35},
#endif
  };
  return peers;
}

}  // namespace specula::cli::cosn_cli

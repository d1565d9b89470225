// The eight-wide lane types F8, I8, M8, D8: AVX2+FMA or portable scalar, chosen at configure time
// (SPECULA_SIMD=avx2|scalar). Everything in specula above this header is written against these
// types only; no other file includes intrinsics.
#pragma once

#if defined(SPECULA_SIMD_AVX2)
#include "shading/lanes_avx2.h"
#else
#include "shading/lanes_scalar.h"
#endif

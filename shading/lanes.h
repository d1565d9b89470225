// The eight-wide lane types F8, I8, M8, D8: AVX2+FMA or portable scalar, per lane set (the avx2
// set defines SPECULA_SIMD_AVX2, cmake/lane_sets.cmake; baseline glue sees the portable types).
// Everything in specula above this header is written against these types; no other has intrinsics.
#pragma once

#if defined(SPECULA_SIMD_AVX2)
#include "shading/lanes_avx2.h"
#else
#include "shading/lanes_scalar.h"
#endif

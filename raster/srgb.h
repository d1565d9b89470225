// Linear -> 8-bit sRGB through an exact table: encode_srgb8(x) equals
// floor(255 * srgb(x) + 1/2) with srgb(x) = 12.92 x (x <= 0.0031308), 1.055 x^(1/2.4) - 0.055
// evaluated in double, for every float x (NaN and x <= 0 give 0, x >= 1 gives 255).
// Source: IEC 61966-2-1:1999 (sRGB transfer function).
// How: 256 thresholds (the smallest float of each code, found by bisection over float bit
// patterns against the double formula) and a coarse table indexed by the top 16 bits of the float,
// which lands at most a couple of codes below the answer; a short compare loop finishes.
#pragma once

#include <cstdint>

#include "shading/lanes.h"

namespace specula::raster {

// The double-precision sRGB transfer function (the definition the table reproduces).
double srgb_from_linear(double x);

uint8_t encode_srgb8(float linear);

// The same for eight lanes (codes 0..255 in int32 lanes), bit-identical to encode_srgb8.
I8 encode_srgb8(F8 linear);

}  // namespace specula::raster

// Linear -> 8-bit sRGB through an exact table: encode_srgb8(x) equals
// floor(255 * srgb(x) + 1/2) with srgb(x) = 12.92 x (x <= 0.0031308), 1.055 x^(1/2.4) - 0.055
// evaluated in double, for every float x (NaN and x <= 0 give 0, x >= 1 gives 255).
// Source: IEC 61966-2-1:1999 (sRGB transfer function).
// How: one 32-bit entry per bucket of floats sharing their top 16 bits (sign, exponent, 7
// mantissa bits), from the bucket of the smallest float with code 1 up to 1.0 (about 1600
// entries, 6.5 KB: stays in L1). A bucket spans at most one code boundary (the steepest the curve
// gets is 0.61 codes per bucket, at x = 1; the table build checks it), so an entry holds the
// code at the bucket's start and the low 16 bits of the first float of the next code (split):
//     code = entry.code + (low 16 bits of x > split),
// stored as code << 16 | (0xffff - split), so that code = (entry + low 16 bits of x) >> 16.
// One lookup per lane and three integer operations, no float round trip and no search loop. The
// boundaries themselves are found by bisection over float bit patterns against the double
// formula.
#pragma once

#include <cstdint>

#include "shading/lanes.h"

namespace specula::raster {

// The double-precision sRGB transfer function (the definition the table reproduces).
double srgb_from_linear(double x);

// The table, for encoding inlined into a loop (tile_resolve.cpp): take it once, outside the loop.
class Srgb8Encoder {
 public:
  Srgb8Encoder();  // the shared table, built on first use (thread safe)

  // Codes 0..255 in int32 lanes, bit-identical to encode_srgb8(float) lane by lane.
  I8 operator()(F8 linear) const {
    // Clamped to [the first float of entry 0, 1]: NaN, zero and negatives take entry 0 (code 0;
    // lanes.h: max returns b on NaN), 1 and above the last entry (code 255).
    const I8 bits = as_int(min(max(linear, F8(lowest_)), F8(1.0f)));
    const I8 entry = gather(entry_, srl(bits, 16) - I8(first_bucket_));
    return srl(entry + (bits & I8(0xffff)), 16);
  }
  uint8_t operator()(float linear) const;

 private:
  const int32_t* entry_;  // code << 16 | (0xffff - split); entry 0 holds every float below the
                          // first bucket; the last entry is 1.0's (code 255)
  int32_t first_bucket_;  // top 16 bits of the floats of entry 1, minus 1
  float lowest_;          // the first float of entry 0's bucket (bits first_bucket_ << 16)
};

uint8_t encode_srgb8(float linear);

// The same for eight lanes (codes 0..255 in int32 lanes), bit-identical to encode_srgb8.
I8 encode_srgb8(F8 linear);

}  // namespace specula::raster

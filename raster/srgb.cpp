// Exact linear -> sRGB8 table (see srgb.h).
#include "raster/srgb.h"

#include <bit>
#include <cmath>

namespace specula::raster {

double srgb_from_linear(double x) {
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

namespace {

int exact_code(float x) {
  if (!(x > 0.0f)) return 0;
  if (x >= 1.0f) return 255;
  return static_cast<int>(std::floor(255.0 * srgb_from_linear(x) + 0.5));
}

constexpr uint32_t kOneBits = 0x3f800000u;  // 1.0f
constexpr int kCoarseShift = 16;

struct Tables {
  float threshold[257];  // threshold[k]: smallest positive float whose code is >= k; [256] = inf
  uint8_t coarse[(kOneBits >> kCoarseShift) + 1];  // code of the smallest float in each bucket
  Tables() {
    threshold[0] = 0.0f;
    for (int k = 1; k < 256; ++k) {
      // Codes are monotone in x, and so in the bit pattern of positive floats.
      uint32_t lo = 0, hi = kOneBits;  // code(lo) < k <= code(hi)
      while (hi - lo > 1) {
        const uint32_t mid = lo + (hi - lo) / 2;
        (exact_code(std::bit_cast<float>(mid)) >= k ? hi : lo) = mid;
      }
      threshold[k] = std::bit_cast<float>(hi);
    }
    threshold[256] = INFINITY;
    for (uint32_t b = 0; b <= (kOneBits >> kCoarseShift); ++b)
      coarse[b] = static_cast<uint8_t>(exact_code(std::bit_cast<float>(b << kCoarseShift)));
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

}  // namespace

uint8_t encode_srgb8(float x) {
  if (!(x > 0.0f)) return 0;  // also NaN
  if (x >= 1.0f) return 255;
  const Tables& t = tables();
  int k = t.coarse[std::bit_cast<uint32_t>(x) >> kCoarseShift];
  while (x >= t.threshold[k + 1]) ++k;
  return static_cast<uint8_t>(k);
}

}  // namespace specula::raster

// Exact linear -> sRGB8 table (see srgb.h).
#include "raster/srgb.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>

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

constexpr int kBuckets = (kOneBits >> kCoarseShift) + 1;

struct Tables {
  // threshold[k]: smallest positive float whose code is >= k; from [256] on +inf, so that the
  // lane loop's fix-up steps stay inside the table even for x = +inf.
  float threshold[256 + 8];
  int32_t coarse[kBuckets];  // code of the smallest float in each bucket (int32: gathered)
  int max_steps = 0;         // most codes any bucket spans beyond its first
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
    for (int k = 256; k < 256 + 8; ++k) threshold[k] = INFINITY;
    for (uint32_t b = 0; b < kBuckets; ++b) {
      coarse[b] = exact_code(std::bit_cast<float>(b << kCoarseShift));
      const uint32_t last = std::min(((b + 1) << kCoarseShift) - 1, kOneBits);
      max_steps = std::max(max_steps, exact_code(std::bit_cast<float>(last)) - coarse[b]);
    }
    if (max_steps > 7) std::abort();  // cannot happen with 7 mantissa bits per bucket (<= 1 step)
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

I8 encode_srgb8(F8 x) {
  const Tables& t = tables();
  const M8 positive = x > F8(0.0f), at_least_one = x >= F8(1.0f);  // NaN: neither
  const I8 bucket = min(srl(as_int(x), kCoarseShift), I8(kBuckets - 1));
  I8 k = gather(t.coarse, bucket);
  for (int step = 0; step < t.max_steps; ++step)
    k = k - to_i8(x >= gather(t.threshold, k + I8(1)));  // the mask is -1 where true
  return select(positive, select(at_least_one, I8(255), k), I8(0));
}

}  // namespace specula::raster

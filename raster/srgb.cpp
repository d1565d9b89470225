// Exact linear -> sRGB8 table (see srgb.h).
#include "raster/srgb.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <vector>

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
constexpr int kBucketShift = 16;
constexpr int32_t kNoSplit = 0xffff;  // no low 16 bits are > this: the bucket has one code
// An entry: code << 16 | (0xffff - split), so that adding x's low 16 bits carries into the code
// exactly when they are > split.
int32_t entry_of(int code, int32_t split) { return code << 16 | (kNoSplit - split); }

struct Table {
  std::vector<int32_t> entry;
  int32_t first_bucket = 0;  // bucket of entry 0 (entry 1 is the bucket of the first code-1 float)
  Table() {
    // threshold[k]: bits of the smallest positive float whose code is >= k (codes are monotone
    // in x, and so in the bit pattern of positive floats); threshold[256] past 1.0.
    uint32_t threshold[257];
    threshold[0] = 0;
    for (int k = 1; k < 256; ++k) {
      uint32_t lo = 0, hi = kOneBits;  // code(lo) < k <= code(hi)
      while (hi - lo > 1) {
        const uint32_t mid = lo + (hi - lo) / 2;
        (exact_code(std::bit_cast<float>(mid)) >= k ? hi : lo) = mid;
      }
      threshold[k] = hi;
    }
    threshold[256] = UINT32_MAX;
    const uint32_t first = threshold[1] >> kBucketShift, last = kOneBits >> kBucketShift;
    first_bucket = static_cast<int32_t>(first) - 1;
    entry.push_back(entry_of(0, kNoSplit));  // every float below bucket `first` is below threshold[1]
    int code = 0;
    for (uint32_t b = first; b <= last; ++b) {
      const uint32_t start = b << kBucketShift, end = start + (1u << kBucketShift);  // [start, end)
      while (threshold[code + 1] <= start) ++code;
      int32_t split = kNoSplit;
      if (threshold[code + 1] < end) {
        split = static_cast<int32_t>(threshold[code + 1] - start) - 1;  // >= 0: past `start`
        if (threshold[code + 2] < end) std::abort();  // two boundaries in one bucket: cannot happen
      }
      entry.push_back(entry_of(code, split));
    }
    if (entry.back() >> 16 != 255) std::abort();  // 1.0's bucket: code 255 throughout
  }
};

const Table& table() {
  static const Table t;
  return t;
}

}  // namespace

Srgb8Encoder::Srgb8Encoder()
    : entry_(table().entry.data()),
      first_bucket_(table().first_bucket),
      lowest_(std::bit_cast<float>(static_cast<uint32_t>(table().first_bucket) << 16)) {}

uint8_t Srgb8Encoder::operator()(float x) const {
  const float clamped = std::min(x > lowest_ ? x : lowest_, 1.0f);  // NaN -> lowest_, like the lanes
  const uint32_t bits = std::bit_cast<uint32_t>(clamped);
  const int32_t e = entry_[static_cast<int32_t>(bits >> 16) - first_bucket_];
  return static_cast<uint8_t>((e + static_cast<int32_t>(bits & 0xffff)) >> 16);
}

uint8_t encode_srgb8(float x) { return Srgb8Encoder()(x); }

I8 encode_srgb8(F8 x) { return Srgb8Encoder()(x); }

}  // namespace specula::raster

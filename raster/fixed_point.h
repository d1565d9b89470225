// Integer helpers for the fixed-point rasterizer. C++ `/` truncates toward zero; span and row
// bounds need floor division (docs/design.md), so it is spelled out here once.
#pragma once

#include <cstdint>

namespace specula::raster {

// floor(n / d) for d > 0.
inline int64_t floor_div(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return q - ((n % d) < 0 ? 1 : 0);
}

}  // namespace specula::raster

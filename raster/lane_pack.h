// Left-packing and unpacking eight lanes by a mask, with permute() and a 256-entry index table
// per direction (1 KB each): pack moves the mask's lanes, in order, to lanes 0..count-1 (a list of
// the covered samples, eight samples at a time); unpack is its inverse, lane k of the mask taking
// the packed lane popcount(mask & ((1 << k) - 1)). Each table entry holds the eight lane indices
// as nibbles (index of lane k in bits 4k..4k+3); permute() reads the low three bits of each lane.
#pragma once

#include <cstdint>

#include "shading/lanes.h"

namespace specula::raster {

namespace detail {
struct LanePackTables {
  uint32_t pack[256], unpack[256];
  constexpr LanePackTables() : pack{}, unpack{} {
    for (unsigned bits = 0; bits < 256; ++bits) {
      uint32_t p = 0, u = 0;
      unsigned k = 0;
      for (unsigned lane = 0; lane < 8; ++lane) {
        if (!((bits >> lane) & 1u)) continue;
        p |= lane << (4 * k);
        u |= k << (4 * lane);
        ++k;
      }
      pack[bits] = p, unpack[bits] = u;
    }
  }
};
inline constexpr LanePackTables kLanePackTables;

inline I8 nibble_lanes(uint32_t nibbles) {
  return srl(I8(static_cast<int32_t>(nibbles)), I8::step() * I8(4));
}
}  // namespace detail

// permute(a, pack_index(bits)): the lanes of `bits` (bit k: lane k) in lanes 0..popcount-1.
inline I8 pack_index(unsigned bits /* 0..255 */) {
  return detail::nibble_lanes(detail::kLanePackTables.pack[bits]);
}
// permute(packed, unpack_index(bits)): lane k of `bits` gets packed lane popcount(bits below k);
// lanes outside `bits` get some lane of `packed`.
inline I8 unpack_index(unsigned bits /* 0..255 */) {
  return detail::nibble_lanes(detail::kLanePackTables.unpack[bits]);
}

}  // namespace specula::raster

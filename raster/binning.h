// Binning, the end of stage 1 (Frame::prepare(), draw_setup.cpp): the tiles each set-up triangle
// may cover a sample of. In: the triangles setup keeps, batch by batch in slot order, with their
// sample boxes. Out: per tile, the slots of those triangles in submission order (TileBins), all
// the tile passes know of the frame's triangles. A bin may hold a triangle that covers no sample
// of its tile (the raster pass tests every sample exactly); a tile a triangle covers a sample of
// is never left out.
// Two passes: while setup runs, TileBinner appends (tile << 32 | slot) entries and counts them per
// tile (each setup thread into its own BinEntries); at prepare()'s end, plan_bins() and
// scatter_bins() sort them into the bins (a stable counting sort).
// TileBinner is inline here because it runs inside setup's batch loop.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "raster/default_init_allocator.h"
#include "raster/frame.h"
#include "raster/triangle_setup.h"
#include "shading/lanes.h"

namespace specula::raster {

// Per tile (row-major): the slots of the triangles that touch it, in submission order. Slots, 4
// bytes an entry, rather than copies of the 64-byte triangles: binning appends to hundreds of bins
// in turn, and only small entries keep their append points in the cache. One frame-wide array:
// tile t's bin is slots[start[t], start[t + 1]) (per-tile vectors would cost a capacity check and
// a scattered header update per append).
struct TileBins {
  UninitializedVector<uint32_t> slots;
  std::vector<uint32_t> start;  // tiles + 1 entries
  std::span<const uint32_t> of(int tile) const {
    return {slots.data() + start[tile], start[tile + 1] - start[tile]};
  }
  // What the other passes read of a bin (its layout is the raster pass's business).
  bool empty(int tile) const { return start[tile] == start[tile + 1]; }
  uint32_t first_slot(int tile) const { return slots[start[tile]]; }  // bin not empty
  uint32_t last_slot(int tile) const { return slots[start[tile + 1] - 1]; }
};

// The entries of the first pass, kept between draws and frames for their capacity.
struct BinEntries {
  UninitializedVector<uint64_t> entries;  // (tile << 32 | slot), in submission order
  std::vector<uint32_t> count;  // per tile: entries of `entries`, then finish_bins' write cursor
};

// The first pass, for one draw: appends the entries of the triangles setup keeps.
class TileBinner {
 public:
  TileBinner(BinEntries& scratch, int tiles_x)
      : scratch_(scratch), tiles_x_(tiles_x), entries_(scratch.entries.size()) {}

  // Room for n more entries after the entries_ written; returns where the next one goes.
  uint64_t* room(std::size_t n) {
    UninitializedVector<uint64_t>& entries = scratch_.entries;
    if (entries_ + n > entries.size()) [[unlikely]] grow(n);
    return entries.data() + entries_;
  }

  // Bins the kept triangles out[0, kept) (slots first_slot + r), in slot order; kept_bits and box
  // are setup_triangles()' result (kept triangle r is the r-th lane of kept_bits). A small
  // triangle's sample box mostly lies in one tile or straddles one tile border: those boxes' one
  // or two tiles are found in lanes and appended without a branch per tile (the same tiles add()
  // gives: a box within one row or column of tiles reaches into each); the others go through
  // add().
  void add_batch(const RasterTriangle* out, unsigned kept_bits, const I8 box[2],
                 uint64_t first_slot) {
    static_assert(kTileSize == 64);
    constexpr int kTileShift = 6;
    // box: (x_begin | x_end << 16) and (y_begin | y_end << 16), all in [0, 16384].
    const I8 xs = box[0], ys = box[1];
    const I8 low(0xffff);
    const I8 y_begin = ys & low, y_end = srl(ys, 16);
    const I8 tx0 = (xs & low) >> kTileShift, tx1 = (srl(xs, 16) - I8(1)) >> kTileShift;
    const I8 ty0 = y_begin >> kTileShift, ty1 = (y_end - I8(1)) >> kTileShift;
    // x is never empty; dx, dy >= 0 where y is not.
    const I8 dx = tx1 - tx0, dy = ty1 - ty0, extra = dx + dy;  // tiles past the first: 0 or 1
    const unsigned fast = kept_bits & ((y_begin < y_end) & (extra <= I8(1))).bits();
    const I8 tiles_x(tiles_x_);
    const I8 first = ty0 * tiles_x + tx0;
    alignas(32) int32_t first_tile[8], second_tile[8], second[8];
    first.store(first_tile), (first + dx + dy * tiles_x).store(second_tile), extra.store(second);
    const int kept = __builtin_popcount(kept_bits);
    // Locals, not members: the stores below could alias them (size_t is uint64_t).
    uint32_t* const count = scratch_.count.data();
    uint64_t* entry = room(2 * static_cast<std::size_t>(kept));
    std::size_t n = 0;
    int r = 0;
    for (unsigned bits = kept_bits; bits != 0; bits &= bits - 1, ++r) {
      const int lane = __builtin_ctz(bits);
      if (!((fast >> lane) & 1u)) {
        entries_ += n, n = 0;
        add(out[r]);
        entry = room(2 * static_cast<std::size_t>(kept - r));
        continue;
      }
      const uint64_t slot = first_slot + static_cast<uint64_t>(r);
      const uint32_t t0 = static_cast<uint32_t>(first_tile[lane]), t1 = static_cast<uint32_t>(second_tile[lane]);
      const uint32_t more = static_cast<uint32_t>(second[lane]);
      entry[n] = (uint64_t{t0} << 32) | slot;
      entry[n + 1] = (uint64_t{t1} << 32) | slot;  // overwritten next when there is no second tile
      ++count[t0];
      count[t1] += more;  // t1 == t0 when more is 0
      n += 1 + more;
    }
    entries_ += n;
  }

  // Trims the entries to those written (at the end of the draw).
  void finish_draw() { scratch_.entries.resize(entries_); }

 private:
  // Grows into the capacity when it suffices, else to twice the capacity. Not from size():
  // finish_draw() trims the vector to the entries written, so growing from its size would
  // reallocate and copy every entry once per draw (tests/test_raster_prepare_memory.cpp).
  [[gnu::noinline]] void grow(std::size_t n) {
    UninitializedVector<uint64_t>& entries = scratch_.entries;
    std::size_t capacity = entries.capacity();
    if (entries_ + n > capacity) capacity = std::max(entries_ + n, 2 * capacity);
    entries.resize(capacity);  // within the capacity: no allocation, nothing written
  }

  // The bins of the tiles the triangle may cover a sample of. Out of line: inlined, it spills
  // add_batch()'s loop registers.
  [[gnu::noinline]] void add(const RasterTriangle& t) {
    if (t.y_begin >= t.y_end) return;
    const uint32_t slot = t.slot;
    // The sample box is in [0, 16384] and not empty: unsigned division is a shift.
    auto tile_of = [](int v) { return static_cast<int>(static_cast<unsigned>(v) / kTileSize); };
    const int tx0 = tile_of(t.x_begin), tx1 = tile_of(t.x_end - 1);
    const int ty0 = tile_of(t.y_begin), ty1 = tile_of(t.y_end - 1);
    auto push = [&](int tx, int ty) {
      const uint32_t tile = static_cast<uint32_t>(ty * tiles_x_ + tx);
      *room(1) = (uint64_t{tile} << 32) | slot;
      ++entries_;
      ++scratch_.count[tile];
    };
    // One row or column of tiles: the triangle spans its box, so it crosses every tile border
    // inside it and reaches into each of these tiles.
    if (ty0 == ty1) {
      for (int tx = tx0; tx <= tx1; ++tx) push(tx, ty0);
      return;
    }
    if (tx0 == tx1) {
      for (int ty = ty0; ty <= ty1; ++ty) push(tx0, ty);
      return;
    }
    // Several rows and columns: only the tiles with a sample centre on the inner side of all
    // three edges (the box test is exact, so no tile that the triangle covers a sample of is left
    // out; it drops the corner tiles a thin triangle passes by).
    const EdgeEquations edges = edge_equations(t);
    for (int ty = ty0; ty <= ty1; ++ty) {
      const int y0 = std::max<int>(t.y_begin, ty * kTileSize);
      const int y1 = std::min<int>(t.y_end, (ty + 1) * kTileSize);
      for (int tx = tx0; tx <= tx1; ++tx) {
        const int x0 = std::max<int>(t.x_begin, tx * kTileSize);
        const int x1 = std::min<int>(t.x_end, (tx + 1) * kTileSize);
        bool outside = false;
        for (int k = 0; k < 3; ++k) outside |= edge_range(edges, k, x0, x1, y0, y1).max < 0;
        if (!outside) push(tx, ty);
      }
    }
  }

  BinEntries& scratch_;
  const int tiles_x_;
  std::size_t entries_;  // entries of scratch_.entries written (the vector may be longer)
};

// The second pass, split so that each setup thread sorts its own entries (no serial pass over
// the entries): the threads' entries are of consecutive runs of triangles, in thread order, so a
// tile's bin is thread 0's entries for it, then thread 1's, and so on.
// plan_bins (one thread; tiles x threads steps): sets bins.start for the entries of every
// `threads` since the last call, after the slots bins already holds from an earlier prepare() of
// the same frame (moved into place), and turns each thread's per-tile counts into the position
// of its first entry of that tile.
void plan_bins(std::span<BinEntries> threads, TileBins& bins, int tiles);
// Then, on any thread, once per thread's entries (in parallel): writes them into the bins,
// leaving `entries` empty and its counts zero.
void scatter_bins(BinEntries& entries, TileBins& bins);

// Both passes for one thread's entries.
inline void finish_bins(BinEntries& scratch, TileBins& bins, int tiles) {
  plan_bins({&scratch, 1}, bins, tiles);
  scatter_bins(scratch, bins);
}

}  // namespace specula::raster

// Binning's second pass, finish_bins (binning.h): the entries of setup's first pass sorted into
// the frame's bins.
#include "raster/binning.h"

#include <algorithm>

namespace specula::raster {

void finish_bins(BinEntries& scratch, TileBins& bins, int tiles) {
  UninitializedVector<uint64_t>& entries = scratch.entries;
  if (entries.empty()) return;
  std::vector<uint32_t>& cursor = scratch.count;  // counts in, write positions out
  const bool merge = !bins.slots.empty();
  UninitializedVector<uint32_t> old_slots;
  std::vector<uint32_t> old_start;
  if (merge) old_slots.swap(bins.slots), old_start = bins.start;
  uint32_t total = 0;
  for (int t = 0; t < tiles; ++t) {
    const uint32_t old = merge ? old_start[t + 1] - old_start[t] : 0;
    bins.start[t] = total;
    const uint32_t added = cursor[t];
    cursor[t] = total + old;
    total += old + added;
  }
  bins.start[tiles] = total;
  bins.slots.resize(total);
  if (merge)
    for (int t = 0; t < tiles; ++t)
      std::copy(old_slots.begin() + old_start[t], old_slots.begin() + old_start[t + 1],
                bins.slots.begin() + bins.start[t]);
  uint32_t* slots = bins.slots.data();
  for (const uint64_t e : entries) slots[cursor[e >> 32]++] = static_cast<uint32_t>(e);
  std::fill(cursor.begin(), cursor.end(), 0);
  entries.clear();
}

}  // namespace specula::raster

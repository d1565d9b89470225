// Binning's second pass (binning.h): the entries of setup's first pass sorted into the frame's
// bins.
#include "raster/binning.h"

#include <algorithm>

namespace specula::raster {

void plan_bins(std::span<BinEntries> threads, TileBins& bins, int tiles) {
  bool any = false;
  for (const BinEntries& t : threads) any |= !t.entries.empty();
  if (!any) return;
  const bool merge = !bins.slots.empty();
  UninitializedVector<uint32_t> old_slots;
  std::vector<uint32_t> old_start;
  if (merge) old_slots.swap(bins.slots), old_start = bins.start;
  uint32_t total = 0;
  for (int t = 0; t < tiles; ++t) {
    bins.start[t] = total;
    total += merge ? old_start[t + 1] - old_start[t] : 0;
    for (BinEntries& thread : threads) {
      const uint32_t added = thread.count[t];  // counts in, write positions out
      thread.count[t] = total;
      total += added;
    }
  }
  bins.start[tiles] = total;
  bins.slots.resize(total);
  if (merge)
    for (int t = 0; t < tiles; ++t)
      std::copy(old_slots.begin() + old_start[t], old_slots.begin() + old_start[t + 1],
                bins.slots.begin() + bins.start[t]);
}

void scatter_bins(BinEntries& scratch, TileBins& bins) {
  std::vector<uint32_t>& cursor = scratch.count;
  uint32_t* slots = bins.slots.data();
  for (const uint64_t e : scratch.entries) slots[cursor[e >> 32]++] = static_cast<uint32_t>(e);
  std::fill(cursor.begin(), cursor.end(), 0);
  scratch.entries.clear();
}

}  // namespace specula::raster

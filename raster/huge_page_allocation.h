// Large per-frame arrays on transparent huge pages. A fresh frame of a 1M-triangle scene touches
// tens of MiB of new memory; taken in 4 KiB pages, the page faults would cost more than the setup
// that fills them. Linux only (where the system allows it per region: THP "madvise" or
// "always"); elsewhere, and for arrays smaller than one 2 MiB page, a plain resize.
#pragma once

#include <cstddef>

namespace specula::raster {

// Asks the kernel to back the 2 MiB-aligned part of [data, data + bytes) with huge pages
// (madvise MADV_HUGEPAGE). Only advice: nothing is allocated or touched, nothing fails.
void advise_huge_pages(const void* data, std::size_t bytes);

// Resizes v to n elements, and advises v's whole capacity when that moved it to new memory. Out
// of line: it runs when an array grows, and inlined it would bloat the setup loop's callers.
template <class Vector>
[[gnu::noinline]] void resize_on_huge_pages(Vector& v, std::size_t n) {
  const auto* before = v.data();
  v.resize(n);
  if (v.data() != before)
    advise_huge_pages(v.data(), v.capacity() * sizeof(typename Vector::value_type));
}

}  // namespace specula::raster

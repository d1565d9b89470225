// An allocator of memory aligned to kAlignment bytes (a power of two): the plane records'
// array is 64-byte aligned so that a 64-byte record is one cache line (plane_layout.h). The
// default allocator aligns large arrays to 16 bytes only.
#pragma once

#include <cstddef>
#include <new>

namespace specula::raster {

template <class T, std::size_t kAlignment>
class AlignedAllocator {
 public:
  using value_type = T;
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U, kAlignment>;
  };
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U, kAlignment>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{kAlignment}));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{kAlignment}); }

  template <class U>
  bool operator==(const AlignedAllocator<U, kAlignment>&) const noexcept { return true; }
};

}  // namespace specula::raster

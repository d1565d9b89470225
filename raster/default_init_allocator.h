// An allocator whose value-less construct() default-initialises, so vector::resize() of trivial
// types leaves the new elements uninitialised instead of zeroing them. Frame::prepare sizes its
// per-triangle arrays for every submitted triangle but writes only the ones setup keeps (about
// half of a closed mesh is back-facing): zeroing them would cost a memset of the whole array and
// a first-touch page fault on every page, a sizeable part of a 1M-triangle frame.
#pragma once

#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace specula::raster {

template <class T, class Base = std::allocator<T>>
class DefaultInitAllocator : public Base {
  using Traits = std::allocator_traits<Base>;

 public:
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U, typename Traits::template rebind_alloc<U>>;
  };
  using Base::Base;

  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    Traits::construct(static_cast<Base&>(*this), p, std::forward<Args>(args)...);
  }
};

// A vector whose resize() does not zero trivial elements: read only what you wrote.
template <class T>
using UninitializedVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace specula::raster

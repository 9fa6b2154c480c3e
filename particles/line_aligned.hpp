// Allocator of cache-line-aligned storage (64 bytes), so that blocks laid out as lines, such as the
// 2 x 2 cell tiles of the grid, coincide with the lines the caches hold.
#pragma once
#include <cstddef>
#include <new>

namespace granflux {

template <class T>
struct LineAligned {
  using value_type = T;
  static constexpr std::align_val_t kLine{64};
  LineAligned() = default;
  template <class U>
  LineAligned(const LineAligned<U>&) {}
  T* allocate(size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kLine)); }
  void deallocate(T* p, size_t) { ::operator delete(p, kLine); }
  template <class U>
  bool operator==(const LineAligned<U>&) const {
    return true;
  }
};

}  // namespace granflux

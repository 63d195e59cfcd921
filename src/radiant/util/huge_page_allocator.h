#pragma once
// An allocator for large buffers that asks Linux for transparent huge pages (2 MiB).
//
// Why: a render writes a few hundred MB of fresh memory (visibility buffer, triangle setups,
// film), and on virtual machines the first touch of each 4 KiB page is expensive: measured
// here, page faults were over 80% of a 1M-triangle raster frame (docs/BENCHMARKS.md). With
// THP in "madvise" mode (Debian's default), only memory marked MADV_HUGEPAGE gets huge pages.
// Small requests go to the ordinary allocator.

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace radiant {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t(2) << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) {
      if (void* p = std::malloc(bytes ? bytes : 1)) return static_cast<T*>(p);
      throw std::bad_alloc();
    }
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
    ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure just means small pages
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
};

}  // namespace radiant

// An allocator for the large arrays that the event-driven engine touches at random:
// blocks of 2 MiB and more are aligned to 2 MiB and marked for transparent huge pages
// (madvise), so that random access does not spend its time in page-table walks (10 %
// faster at N = 32000, measured with bench/bench_edmd.cpp). Small blocks, and systems
// without madvise, get ordinary memory.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace enskog {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t huge_page = std::size_t{2} << 20U;

  HugePageAllocator() = default;
  template <class U>
  explicit HugePageAllocator(const HugePageAllocator<U>& /*other*/) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge_page)
      return static_cast<T*>(::operator new (bytes, std::align_val_t{alignof(T) > 64 ? alignof(T) : 64}));
    const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
    void* p = std::aligned_alloc(huge_page, rounded);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    ::madvise(p, rounded, MADV_HUGEPAGE);  // a hint; failure only costs speed
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < huge_page) {
      ::operator delete (p, std::align_val_t{alignof(T) > 64 ? alignof(T) : 64});
    } else {
      std::free(p);
    }
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>& /*other*/) const {
    return true;
  }
};

}  // namespace enskog

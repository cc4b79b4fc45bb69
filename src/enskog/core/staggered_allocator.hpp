// An allocator for the particle arrays, which the drift and the pair loop stream through
// side by side: each block starts at its own offset within a 4 KiB page, the next
// multiple of 128 bytes for each allocation, instead of wherever the heap puts it (the
// same offset for every array of one size, or 4016 bytes apart at N = 500). The same
// index of different arrays then falls on different cache sets and page offsets, which
// the core's check of loads against pending stores compares (the drift loop's and the
// step's figures: docs/performance-history.md). reorder_particles writes back in place,
// so the arrays keep their offsets.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

namespace enskog {

namespace detail {
inline constexpr std::size_t page_bytes = 4096;
inline constexpr std::size_t offset_step = 128;  // two cache lines
inline constexpr std::size_t offset_slots = page_bytes / offset_step;
inline std::atomic<std::size_t> next_offset_slot{0};
}  // namespace detail

template <class T>
struct StaggeredAllocator {
  using value_type = T;
  using is_always_equal = std::true_type;

  StaggeredAllocator() = default;
  template <class U>
  explicit StaggeredAllocator(const StaggeredAllocator<U>& /*other*/) {}

  T* allocate(std::size_t n) {
    const std::size_t slot = detail::next_offset_slot.fetch_add(1, std::memory_order_relaxed) % detail::offset_slots;
    const std::size_t offset = slot * detail::offset_step;
    auto* base = static_cast<char*>(::operator new (n * sizeof(T) + offset, std::align_val_t{detail::page_bytes}));
    return reinterpret_cast<T*>(base + offset);
  }
  void deallocate(T* p, std::size_t /*n*/) {
    char* block = reinterpret_cast<char*>(p);
    const std::size_t offset = reinterpret_cast<std::uintptr_t>(block) % detail::page_bytes;
    ::operator delete (block - offset, std::align_val_t{detail::page_bytes});
  }
  template <class U>
  bool operator==(const StaggeredAllocator<U>& /*other*/) const {
    return true;
  }
};

}  // namespace enskog

// Static, deterministic work sharing: [0, n) split into one contiguous chunk per
// thread; per-chunk results are combined by the caller in chunk order, so sums do not
// depend on scheduling. One thread runs inline, without an OpenMP region.
#pragma once

#include <omp.h>

#include <atomic>
#include <cstddef>
#include <thread>

namespace enskog {

// Chunk k of `chunks` over [0, n).
inline std::size_t chunk_edge(std::size_t n, int chunks, int k) {
  return n * static_cast<std::size_t>(k) / static_cast<std::size_t>(chunks);
}

template <class Body>
void for_each_chunk(std::size_t n, int threads, Body&& body) {
  if (threads <= 1) {
    body(std::size_t{0}, n, 0);
    return;
  }
#pragma omp parallel for schedule(static, 1) num_threads(threads)
  for (int k = 0; k < threads; ++k) body(chunk_edge(n, threads, k), chunk_edge(n, threads, k + 1), k);
}

// for_each_chunk(first), then for_each_chunk(second) over the same chunks, in one
// parallel region with a barrier between (second may read what any chunk's first wrote):
// the threads meet at a barrier instead of ending one region and starting another. A
// team smaller than asked still runs every chunk.
template <class First, class Second>
void for_each_chunk_then(std::size_t n, int threads, First&& first, Second&& second) {
  if (threads <= 1) {
    first(std::size_t{0}, n, 0);
    second(std::size_t{0}, n, 0);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const int team = omp_get_num_threads();
    const int me = omp_get_thread_num();
    for (int k = me; k < threads; k += team) first(chunk_edge(n, threads, k), chunk_edge(n, threads, k + 1), k);
#pragma omp barrier
    for (int k = me; k < threads; k += team) second(chunk_edge(n, threads, k), chunk_edge(n, threads, k + 1), k);
  }
}

// A barrier for a team that meets thousands of times a second (the soft engine's step):
// the threads spin on a shared word instead of sleeping in the kernel. libgomp's
// barrier ends in a futex wake, a system call (1 us on a VM with the Meltdown mitigation);
// this one costs a cache line's trip between cores (0.4 us against libgomp's 1.3 us on
// two vCPUs of an AMD EPYC). A thread that has spun for long yields its core, so a team
// larger than the machine still moves on.
class SpinBarrier {
 public:
  explicit SpinBarrier(int count) : count_(count) {}
  void wait() {
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == count_) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.store(generation + 1, std::memory_order_release);
      return;
    }
    for (int spins = 0; generation_.load(std::memory_order_acquire) == generation; ++spins) {
      if (spins < 4096) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
      } else {
        std::this_thread::yield();
      }
    }
  }

 private:
  int count_;
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
};

}  // namespace enskog

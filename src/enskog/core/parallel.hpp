// Static, deterministic work sharing: [0, n) split into one contiguous chunk per
// thread; per-chunk results are combined by the caller in chunk order, so sums do not
// depend on scheduling. One thread runs inline, without an OpenMP region.
#pragma once

#include <cstddef>

namespace enskog {

template <class Body>
void for_each_chunk(std::size_t n, int threads, Body&& body) {
  if (threads <= 1) {
    body(std::size_t{0}, n, 0);
    return;
  }
#pragma omp parallel for schedule(static, 1) num_threads(threads)
  for (int k = 0; k < threads; ++k) {
    const std::size_t begin = n * static_cast<std::size_t>(k) / static_cast<std::size_t>(threads);
    const std::size_t end = n * static_cast<std::size_t>(k + 1) / static_cast<std::size_t>(threads);
    body(begin, end, k);
  }
}

}  // namespace enskog

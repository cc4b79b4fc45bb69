// How many threads a soft-sphere run uses: the engine and the measurements that share its
// work (the g(r) pair search) take the same number.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace enskog {

// Below about 8000 particles per thread the threads' start-up and barriers cost more
// than they save (measured at N = 500: 2 threads run at a quarter of 1 thread's speed).
inline int soft_threads_to_use(std::int64_t requested, std::size_t particles) {
  const auto useful = static_cast<std::int64_t>(std::max<std::size_t>(1, particles / 8000));
  return static_cast<int>(std::max<std::int64_t>(1, std::min(requested, useful)));
}

}  // namespace enskog

// The random generator of enskog: PCG32 (pcg-cpp), seeded from the run's seed and a
// stream number so that independent consumers (initial state, driver) never share
// a sequence.
#pragma once

#include <cstdint>
#include <pcg_random.hpp>

namespace enskog {

using Rng = pcg32;

enum class RngStream : std::uint64_t { positions = 1, velocities = 2, driver = 3 };

inline Rng make_rng(std::uint64_t seed, RngStream stream) { return Rng(seed, static_cast<std::uint64_t>(stream)); }

// Uniform double in [0, 1) from the top 53 bits of two draws.
inline double uniform01(Rng& rng) {
  const std::uint64_t hi = rng();
  const std::uint64_t lo = rng();
  return static_cast<double>(((hi << 32U) | lo) >> 11U) * 0x1.0p-53;
}

}  // namespace enskog

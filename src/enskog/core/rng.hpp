// The random generator of enskog: PCG32 (pcg-cpp), seeded from the run's seed and a
// stream number so that independent consumers (initial state, driver) never share
// a sequence.
#pragma once

#include <cstdint>
#include <pcg_random.hpp>
#include <sstream>
#include <string>

namespace enskog {

using Rng = pcg32;

enum class RngStream : std::uint64_t { positions = 1, velocities = 2, driver = 3 };

inline Rng make_rng(std::uint64_t seed, RngStream stream) { return Rng(seed, static_cast<std::uint64_t>(stream)); }

// The generator's full state as text (pcg's own stream format), for checkpoints.
inline std::string rng_state(const Rng& rng) {
  std::ostringstream s;
  s << rng;
  return s.str();
}
// Returns false if text is not a state rng_state wrote.
inline bool set_rng_state(Rng& rng, const std::string& text) {
  std::istringstream s(text);
  Rng restored;
  s >> restored;
  if (s.fail()) return false;
  rng = restored;
  return true;
}

// Uniform double in [0, 1) from the top 53 bits of two draws.
inline double uniform01(Rng& rng) {
  const std::uint64_t hi = rng();
  const std::uint64_t lo = rng();
  return static_cast<double>(((hi << 32U) | lo) >> 11U) * 0x1.0p-53;
}

}  // namespace enskog

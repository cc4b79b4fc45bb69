// Random dense packings by Lubachevsky-Stillinger compression (Lubachevsky & Stillinger,
// J. Stat. Phys. 60, 561 (1990)): random points become hard spheres whose diameter grows
// at a constant rate while they move by event-driven dynamics, velocities rescaled to
// T = 1 at fixed intervals, until the diameter reaches the target. Unlike soft
// compression, the result never overlaps and is an equilibrated-looking fluid state
// (for slow growth) instead of a relaxed energy minimum. Reaches phi = 0.60 well below
// the jamming density of this growth rate (about 0.64).
#pragma once

#include <cstdint>

#include "enskog/core/system.hpp"

namespace enskog {

struct CompressionSettings {
  double growth_over_thermal_speed = 0.02;       // dd/dt in units of sqrt(k_B T / m)
  double rescale_interval = 1.0;                 // time between velocity rescalings to T = 1
  double final_margin = 1e-9;                    // grow to d (1 + margin), so contacts at d keep a gap
  std::uint64_t collisions_per_particle = 2000;  // more means jammed: give up
};

// Replaces the positions of `system` (box and diameter as given) by an LS packing; the
// velocities are left at T = 1 (callers assign their own). Throws enskog::Error if the
// packing jams before the target.
// Returns the number of collisions it took.
std::uint64_t compress_lubachevsky_stillinger(System& system, std::uint64_t seed,
                                              const CompressionSettings& settings = {});

}  // namespace enskog

// Random dense packings by soft compression: random points, then the diameter is grown
// in stages towards the target while overlaps are removed by moving each overlapping
// pair apart (steepest descent on a harmonic overlap energy). The last stage is relaxed
// at a diameter 0.1% above the target until overlaps there are below 1e-4 of it, so
// the final state has every gap >= 8e-4 d. Works up to phi = 0.60 (random close packing is near 0.64).
#pragma once

#include "enskog/core/rng.hpp"
#include "enskog/core/system.hpp"

namespace enskog {

inline constexpr double max_random_packing_fraction = 0.60;

// Replaces the positions of `system` (box and diameter as given) by a random packing.
void compress_random_packing(System& system, Rng& rng);

}  // namespace enskog

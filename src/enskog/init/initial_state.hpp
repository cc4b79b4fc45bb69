// Initial states: positions on an FCC lattice or random and non-overlapping (by
// Lubachevsky-Stillinger or by soft compression), and Maxwellian velocities. Selected
// by name through a registry.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "enskog/core/system.hpp"

namespace enskog {

// A system of n spheres of the given diameter at packing fraction phi, positions from
// the named initialiser (init_names()), velocities zero.
System make_positions(const std::string& init, std::size_t n, double phi, double diameter, std::uint64_t seed);
std::vector<std::string> init_names();

// FCC: N = 4 c^3 sites; the lattice fills the box exactly.
void place_fcc(System& system);
// Random non-overlapping positions by soft compression (every gap >= 8e-4 d), up to
// phi = 0.60 ("soft_compression").
void place_random(System& system, std::uint64_t seed);
// Gaussian velocities, zero total momentum, scaled to exactly the temperature T.
void assign_maxwell_velocities(System& system, double temperature, std::uint64_t seed);

// The largest c with 4 c^3 <= n, and whether n is exactly 4 c^3.
bool is_fcc_count(std::size_t n);

}  // namespace enskog

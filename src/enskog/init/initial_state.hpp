// Initial states: positions on an FCC lattice or random and non-overlapping (by
// Lubachevsky-Stillinger or by soft compression), or the last frame of an extended XYZ
// file ("file", e.g. an enskog snapshot), and Maxwellian velocities. Selected by name
// through a registry.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "enskog/core/system.hpp"

namespace enskog {

// What a placer may need besides the system to fill.
struct InitOptions {
  std::uint64_t seed = 0;
  std::filesystem::path file;  // "file": the extended XYZ file (system.init_file)
  bool hard_spheres = false;   // "file": refuse overlapping spheres (the hard model)
};

struct InitialState {
  System system;
  bool has_velocities = false;  // the placer set velocities ("file" with a velo column)
};

// A system of n spheres of the given diameter at packing fraction phi, positions from
// the named initialiser (init_names()); velocities zero unless has_velocities.
InitialState make_initial_state(const std::string& init, std::size_t n, double phi, double diameter,
                                const InitOptions& options);
// The same, positions only (velocities zero), for placers that need only the seed.
System make_positions(const std::string& init, std::size_t n, double phi, double diameter, std::uint64_t seed);
std::vector<std::string> init_names();

// FCC: N = 4 c^3 sites; the lattice fills the box exactly.
void place_fcc(System& system);
// Random non-overlapping positions by soft compression (every gap >= 8e-4 d), up to
// phi = 0.60 ("soft_compression").
void place_random(System& system, std::uint64_t seed);
// The last frame of an extended XYZ file ("file"): N must be the system's, the box
// length that of phi (relative difference 1e-6), a radius column d/2; velocities are
// taken when the file has a velo column (returns true). With hard_spheres, a pair
// closer than d (1 - 1e-6) is refused. Errors name system.init_file and the line.
bool place_from_file(System& system, const std::filesystem::path& file, bool hard_spheres);
// Gaussian velocities, zero total momentum, scaled to exactly the temperature T.
void assign_maxwell_velocities(System& system, double temperature, std::uint64_t seed);

// The largest c with 4 c^3 <= n, and whether n is exactly 4 c^3.
bool is_fcc_count(std::size_t n);

}  // namespace enskog

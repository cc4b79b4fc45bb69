// The structure that tells a homogeneous cohesive gas from one that agglomerates:
// - bonded clusters: particles joined through pairs closer than a bond distance (the vdW
//   range, d + Z_max), by union-find; their sizes, the largest, and the mean size a
//   particle belongs to;
// - S(k_min): the static structure factor |sum_j exp(i k . r_j)|^2 / N at the smallest
//   wave vectors of the box, k = 2 pi / L along x, y and z (averaged); in a homogeneous
//   fluid it sits near the long-wavelength limit set by the compressibility, clusters
//   and voids raise it by orders of magnitude;
// - the local over the global granular temperature: in cells of the box, T of the
//   velocities about the cell's mean (with n_c - 1 degrees of freedom per component),
//   averaged with the particle weights, over the global T; a cluster moving as a whole
//   carries kinetic energy that is not local heat, so the ratio falls below 1.
// Unsheared boxes (the cohesion study); each takes the System and owns nothing.
#pragma once

#include <cstddef>
#include <vector>

#include "enskog/core/system.hpp"

namespace enskog::analysis {

struct ClusterCensus {
  std::vector<std::size_t> sizes;  // every cluster's size (isolated particles are clusters of 1)
  std::size_t largest = 0;
  double mean_size_of_a_particle = 0.0;  // sum s^2 / N: the size of the cluster a random particle is in
};

ClusterCensus bonded_clusters(const System& system, double bond_distance);

double structure_factor_at_smallest_k(const System& system);

// cells_per_side^3 cells; cells with fewer than 2 particles do not count.
double local_over_global_temperature(const System& system, int cells_per_side);

}  // namespace enskog::analysis

// The structure measures of the cohesion study (analysis/cohesive_structure.hpp) on
// configurations whose answers are known by construction, and the Percus-Yevick S(k)
// (theory/structure_factor.hpp) against the closed form of its direct correlation
// function (Ashcroft & Lekner 1966) and its k -> 0 limit, the PY compressibility.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "enskog/analysis/cohesive_structure.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/rng.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/theory/structure_factor.hpp"

namespace enskog {
namespace {

// n c(q) in closed form, q = k d (Ashcroft & Lekner 1966, eq 4).
double ashcroft_lekner_nc(double phi, double q) {
  const double u4 = std::pow(1.0 - phi, 4);
  const double alpha = (1.0 + 2.0 * phi) * (1.0 + 2.0 * phi) / u4;
  const double beta = -6.0 * phi * (1.0 + 0.5 * phi) * (1.0 + 0.5 * phi) / u4;
  const double gamma = 0.5 * phi * alpha;
  const double s = std::sin(q);
  const double c = std::cos(q);
  const double q2 = q * q;
  return -24.0 * phi / std::pow(q, 6) *
         (alpha * q2 * q * (s - q * c) + beta * q2 * (2.0 * q * s - (q2 - 2.0) * c - 2.0) +
          gamma * ((4.0 * q2 * q - 24.0 * q) * s - (q2 * q2 - 12.0 * q2 + 24.0) * c + 24.0));
}

TEST(PercusYevick, StructureFactorAgreesWithTheClosedFormAndItsLimit) {
  for (const double phi : {0.05, 0.3, 0.5}) {
    EXPECT_NEAR(theory::percus_yevick_structure_factor(phi, 1e-6),
                std::pow(1.0 - phi, 4) / std::pow(1.0 + 2.0 * phi, 2), 1e-9);
    for (const double q : {0.5, 1.0, 3.0, 7.0, 15.0}) {
      EXPECT_NEAR(theory::percus_yevick_structure_factor(phi, q), 1.0 / (1.0 - ashcroft_lekner_nc(phi, q)), 1e-9)
          << "phi = " << phi << " kd = " << q;
    }
  }
}

System two_clusters_and_a_loner() {
  System s = make_positions("fcc", 32, 0.005, 2.0, 1);  // a big box (L = 29.7)
  const double l = s.box.length();
  // A chain of three (bonded at 2.1 < d + 0.2), a pair through the periodic boundary,
  // and one alone.
  s.particles.resize(6);
  s.particles.set_position(0, {1.0, 1.0, 1.0});
  s.particles.set_position(1, {3.1, 1.0, 1.0});
  s.particles.set_position(2, {5.2, 1.0, 1.0});
  s.particles.set_position(3, {0.5, 10.0, 10.0});
  s.particles.set_position(4, {l - 1.5, 10.0, 10.0});
  s.particles.set_position(5, {10.0, 15.0, 5.0});
  return s;
}

TEST(CohesiveStructure, ClustersAreFoundThroughBondsAndThePeriodicBoundary) {
  const System s = two_clusters_and_a_loner();
  ASSERT_GT(s.box.length(), 20.0);
  const auto census = analysis::bonded_clusters(s, 2.2);
  std::vector<std::size_t> sizes = census.sizes;
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(census.largest, 3U);
  EXPECT_DOUBLE_EQ(census.mean_size_of_a_particle, (1.0 + 4.0 + 9.0) / 6.0);
  // A shorter bond breaks the chain (2.1 apart) and the pair (2.0 apart) stays.
  const auto short_bonds = analysis::bonded_clusters(s, 2.05);
  EXPECT_EQ(short_bonds.largest, 2U);
  EXPECT_EQ(short_bonds.sizes.size(), 5U);
  EXPECT_THROW((void)analysis::bonded_clusters(s, 0.0), Error);
}

TEST(CohesiveStructure, StructureFactorOfALatticeVanishesAndOfOneClumpIsN) {
  // A simple cubic lattice with an integer number of sites per side: sum exp(i k x) = 0
  // at k = 2 pi / L. All particles at one point: |sum|^2 / N = N.
  System s = make_positions("fcc", 500, 0.3, 2.0, 1);
  EXPECT_LT(analysis::structure_factor_at_smallest_k(s), 1e-20);
  for (std::size_t i = 0; i < s.size(); ++i) s.particles.set_position(i, {1.0, 2.0, 3.0});
  EXPECT_NEAR(analysis::structure_factor_at_smallest_k(s), 500.0, 1e-9);
}

TEST(CohesiveStructure, LocalTemperatureIsTheGlobalOneForRandomVelocitiesAndZeroForCellDrift) {
  System s = make_positions("fcc", 4000, 0.3, 2.0, 1);
  auto rng = make_rng(3, RngStream::velocities);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.particles.vx[i] = (2.0 * uniform01(rng) - 1.0);
    s.particles.vy[i] = (2.0 * uniform01(rng) - 1.0);
    s.particles.vz[i] = (2.0 * uniform01(rng) - 1.0);
  }
  EXPECT_NEAR(analysis::local_over_global_temperature(s, 4), 1.0, 0.03);
  // Every particle moving with its cell's velocity: no local heat.
  const double l = s.box.length();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int cx = std::min(static_cast<int>(s.particles.x[i] / l * 4.0), 3);
    s.particles.vx[i] = cx - 1.5;
    s.particles.vy[i] = 0.0;
    s.particles.vz[i] = 0.0;
  }
  EXPECT_LT(analysis::local_over_global_temperature(s, 4), 1e-12);
}

}  // namespace
}  // namespace enskog

// Elastic spheres without a driver: total energy (kinetic + spring) drifts by less
// than 1e-4 of itself over 1e5 steps, and total momentum is conserved to round-off.
// With cohesion the vdW potential is not shifted at its cut Z_max, so a pair entering the
// range lowers the summed potential by a / Z_max at once (a = A d / 12) and one leaving
// raises it: the energy with the potential shifted, E + N_range a / Z_max (N_range the
// pairs within d + Z_max), is the one the dynamics conserves, and the unshifted energy
// moves by the change of N_range times a / Z_max. Measured (AMD EPYC): at A = 3e-10 the
// worst deviation over 10 time units is 8.9e-6 of E; at A = 3e-8 it is 3.4e-4 with
// dt = 1e-4 and 6.7e-5 with dt = 2.5e-5, while the cut's share is 1.6e-8.
#include <gtest/gtest.h>

#include <cmath>

#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/no_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/neighbor/cell_list.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

TEST(Conservation, ElasticEnergyDriftAndMomentum) {
  System s = make_positions("fcc", 500, 0.3, 2.0, 1);
  assign_maxwell_velocities(s, 1.0, 1);
  const NormalContactLaw law = make_contact_law(ContactSettings{}, s.mass, s.diameter);
  NoDriver none;
  SoftSphereEngine engine(s, law, SoftEngineSettings{}, none);
  const auto energy = [&] { return kinetic_energy(s) + engine.pair_sums().potential; };
  const double e0 = energy();
  double worst = 0.0;
  std::size_t contacts_seen = 0;
  for (int k = 1; k <= 100000; ++k) {
    engine.step();
    contacts_seen += engine.pair_sums().contacts;
    if (k % 100 == 0) worst = std::max(worst, std::abs(energy() - e0) / e0);
  }
  EXPECT_GT(contacts_seen, 100000U);  // the gas did collide
  EXPECT_LT(std::abs(energy() - e0) / e0, 1e-4);
  EXPECT_LT(worst, 1e-4);
  const Vec3 p = total_momentum(s);
  const double scale = s.mass * std::sqrt(1.0 / s.mass) * static_cast<double>(s.size());
  EXPECT_LT(norm(p) / scale, 1e-12);
  RecordProperty("energy_drift", ::testing::PrintToString(std::abs(energy() - e0) / e0));
  RecordProperty("worst_energy_deviation", ::testing::PrintToString(worst));
}

struct CohesiveDrift {
  double shifted = 0.0;    // worst |E + N_range a / Z_max - (same at t = 0)| / E0
  double unshifted = 0.0;  // worst |E - E0| / E0
  double cut_bound = 0.0;  // worst |N_range - N_range(0)| a / Z_max / E0
};

// 10 time units of an elastic cohesive gas without a driver, checked every 0.01.
CohesiveDrift cohesive_drift(double hamaker, double dt) {
  System s = make_positions("fcc", 500, 0.3, 2.0, 1);
  assign_maxwell_velocities(s, 1.0, 1);
  ContactSettings contact;
  contact.hamaker = hamaker;
  const NormalContactLaw law = make_contact_law(contact, s.mass, s.diameter);
  const double jump = law.cohesion.ad12() / law.cohesion.outer_range;  // -U(Z_max)
  NoDriver none;
  SoftEngineSettings settings;
  settings.dt = dt;
  SoftSphereEngine engine(s, law, settings, none);
  const auto pairs_in_range = [&] {
    System wrapped = s;
    wrap_positions(wrapped);
    std::size_t n = 0;
    find_pairs(wrapped, s.diameter + law.cohesion.outer_range,
               [&](std::uint32_t, std::uint32_t, std::uint32_t) { ++n; });
    return static_cast<double>(n);
  };
  const auto energy = [&] { return kinetic_energy(s) + engine.pair_sums().potential; };
  const double e0 = energy();
  const double n0 = pairs_in_range();
  CohesiveDrift d;
  const auto steps = static_cast<int>(std::lround(10.0 / dt));
  const int every = static_cast<int>(std::lround(0.01 / dt));
  for (int k = 1; k <= steps; ++k) {
    engine.step();
    if (k % every != 0) continue;
    const double n = pairs_in_range();
    d.shifted = std::max(d.shifted, std::abs(energy() + n * jump - (e0 + n0 * jump)) / e0);
    d.unshifted = std::max(d.unshifted, std::abs(energy() - e0) / e0);
    d.cut_bound = std::max(d.cut_bound, std::abs(n - n0) * jump / e0);
  }
  return d;
}

TEST(Conservation, ElasticCohesiveEnergyWithTheCutStated) {
  // The paper's larger Hamaker constant at its time step: conserved as without cohesion.
  const auto paper = cohesive_drift(3e-10, 1e-4);
  EXPECT_LT(paper.shifted, 1e-4);
  // 100 times stronger (s = 0.21): the force's 1/Z^2 tail, steep over Z0 = 8e-6, is
  // crossed within one step (about 5e-5 at T = 1), so the energy error grows with cohesion
  // and falls with the step; the unshifted cut moves the energy by far less.
  const auto strong = cohesive_drift(3e-8, 1e-4);
  const auto finer = cohesive_drift(3e-8, 2.5e-5);
  EXPECT_LT(finer.shifted, strong.shifted / 3.0);
  EXPECT_LT(strong.shifted, 1e-3);
  for (const auto& d : {paper, strong, finer}) {
    EXPECT_LT(d.cut_bound, 1e-7);
    EXPECT_LT(std::abs(d.unshifted - d.shifted), d.cut_bound + 1e-12);
  }
  RecordProperty("paper_shifted_energy_deviation", ::testing::PrintToString(paper.shifted));
  RecordProperty("strong_shifted_energy_deviation", ::testing::PrintToString(strong.shifted));
  RecordProperty("strong_finer_step_energy_deviation", ::testing::PrintToString(finer.shifted));
}

}  // namespace
}  // namespace enskog

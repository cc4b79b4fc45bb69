// Elastic spheres without a driver: total energy (kinetic + spring) drifts by less
// than 1e-4 of itself over 1e5 steps, and total momentum is conserved to round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/no_driver.hpp"
#include "enskog/init/initial_state.hpp"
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

}  // namespace
}  // namespace enskog

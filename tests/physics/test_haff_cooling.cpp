// Homogeneous cooling (no driver) at e = 0.9, phi = 0.1 follows Haff's law
// T(t) = T0 / (1 + t/t0)^2 with t0 from reference/haff.csv (converted to our units), within 5 % until
// T/T0 = 0.25. The gas is first equilibrated elastically so that its structure (and
// so its collision rate) is that of an equilibrium fluid when cooling starts.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/no_driver.hpp"
#include "enskog/drive/rescale_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

TEST(HaffCooling, FollowsHaffsLawUntilAQuarterOfT0) {
  // The table's time unit is sigma sqrt(m / k_B T0) with sigma = m = T0 = 1; ours has
  // d = 2 and m = 4.18879, so one table unit is d sqrt(m / T0) here.
  const double table_t0 = testing::ReferenceTable("haff.csv").lookup("phi", 0.1, "e", 0.9, "t0");
  const double t0 = table_t0 * units::diameter * std::sqrt(units::mass / 1.0);
  double worst = 0.0;
  for (const std::uint64_t seed : {1, 2}) {
    System s = make_positions("random", 500, 0.1, 2.0, seed);
    assign_maxwell_velocities(s, 1.0, seed);
    {
      RescaleDriver rescale(1.0);
      SoftSphereEngine warm(s, make_contact_law(ContactSettings{}, s.mass, s.diameter), SoftEngineSettings{}, rescale);
      for (int k = 0; k < 20000; ++k) warm.step();
    }
    ContactSettings inelastic;
    inelastic.restitution = 0.9;
    NoDriver none;
    SoftSphereEngine engine(s, make_contact_law(inelastic, s.mass, s.diameter), SoftEngineSettings{}, none);
    const double temp0 = temperature(s);
    const double start = s.time;
    int checks = 0;
    while (true) {
      for (int k = 0; k < 500; ++k) engine.step();
      const double t = s.time - start;
      const double ratio = temperature(s) / temp0;
      const double haff = 1.0 / ((1.0 + t / t0) * (1.0 + t / t0));
      worst = std::max(worst, std::abs(ratio / haff - 1.0));
      ++checks;
      if (haff <= 0.25) break;
    }
    EXPECT_GT(checks, 100);
  }
  EXPECT_LT(worst, 0.05);
  RecordProperty("worst_relative_deviation", std::to_string(worst));
}

}  // namespace
}  // namespace enskog

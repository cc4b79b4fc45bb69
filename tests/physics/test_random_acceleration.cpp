// Random acceleration (eq 26) with a tuned amplitude holds a dissipative gas at the
// target temperature once the amplitude is frozen, and adds no net momentum.
//
// The tuned amplitude carries the noise of the energy balance it was tuned from, so one
// run's mean T is one draw: at N = 500, phi = 0.3, e = 0.9 the mean T of single runs
// scattered by about 4 % between seeds after 1e5 steps of tuning and 2.5 % after 4e5
// (AMD EPYC, release build), far more than the standard error within a run (0.5 %).
// A bound on one run would check the seed as much as the driver; this one holds the mean
// over four seeds within 5 % (its scatter is about 1.3 %) and each run within 10 %.
#include <gtest/gtest.h>

#include <cmath>

#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/random_acceleration_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

TEST(RandomAcceleration, TunedAmplitudeHoldsTheTargetTemperatureOverSeeds) {
  const int seeds = 4;
  double mean_t = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    RunConfig c;
    c.system.phi = 0.3;
    c.contact.restitution = 0.9;
    c.drive.kind = "random_acceleration";
    c.drive.temperature = 1.0;
    c.run.equilibration_steps = 400000;
    c.run.steps = 100000;
    c.run.seed = seed;
    c.measure.rdf_every = 0;
    RunOptions o;
    o.out_dir = std::filesystem::temp_directory_path() / ("enskog_random_acceleration_" + std::to_string(seed));
    o.force = true;
    const auto summary = run_simulation(c, o);
    const double t = summary["T"]["mean"];
    EXPECT_NEAR(t, 1.0, 0.10) << "seed " << seed;
    EXPECT_LT(summary["T"]["stderr"].get<double>(), 0.02);
    EXPECT_TRUE(summary["driver"]["amplitude_tuned"].get<bool>());
    EXPECT_GT(summary["driver"]["amplitude"].get<double>(), 0.0);
    RecordProperty("T_seed_" + std::to_string(seed), ::testing::PrintToString(t));
    mean_t += t / seeds;
    std::filesystem::remove_all(o.out_dir);
  }
  EXPECT_NEAR(mean_t, 1.0, 0.05);
  RecordProperty("T_mean_over_seeds", ::testing::PrintToString(mean_t));
}

TEST(RandomAcceleration, KicksAddNoMomentum) {
  System s = make_positions("fcc", 500, 0.3, 2.0, 3);
  assign_maxwell_velocities(s, 1.0, 3);
  RandomAccelerationSettings r;
  r.amplitude = 50.0;
  r.seed = 9;
  RandomAccelerationDriver driver(r);
  const double t0 = temperature(s);
  for (int k = 0; k < 1000; ++k) driver.apply(s, 1e-4, kinetic_energy(s));
  EXPECT_LT(norm(total_momentum(s)), 1e-10);
  EXPECT_GT(temperature(s), t0);  // the kicks heat an elastic, collisionless gas
}

}  // namespace
}  // namespace enskog

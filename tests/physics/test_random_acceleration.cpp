// Random acceleration (eq 26) with a tuned amplitude holds a dissipative gas at the
// target temperature once the amplitude is frozen, and adds no net momentum.
#include <gtest/gtest.h>

#include <cmath>

#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/random_acceleration_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

TEST(RandomAcceleration, TunedAmplitudeHoldsTheTargetTemperature) {
  RunConfig c;
  c.system.phi = 0.3;
  c.contact.restitution = 0.9;
  c.drive.kind = "random_acceleration";
  c.drive.temperature = 1.0;
  c.run.equilibration_steps = 100000;
  c.run.steps = 100000;
  c.measure.rdf_every = 0;
  RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / "enskog_random_acceleration";
  o.force = true;
  const auto summary = run_simulation(c, o);
  const double t = summary["T"]["mean"];
  const double se = summary["T"]["stderr"];
  EXPECT_NEAR(t, 1.0, 0.05) << "stderr " << se;
  EXPECT_LT(se, 0.02);
  EXPECT_TRUE(summary["driver"]["amplitude_tuned"].get<bool>());
  EXPECT_GT(summary["driver"]["amplitude"].get<double>(), 0.0);
  RecordProperty("T", ::testing::PrintToString(t));
  std::filesystem::remove_all(o.out_dir);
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

// Random acceleration (eq 26) with a tuned amplitude holds a dissipative gas at the
// target temperature, and adds no net momentum.
//
// One run's mean T carries the gas's own slow fluctuations of T, which no driver that
// keeps eq 26's law can remove: at N = 500, e = 0.9 and 1e5 + 3e5 steps, single runs at a
// fixed amplitude scatter by about 2 % at phi = 0.3 and the tuned ones by 2.4 %, by
// 1.0 % at phi = 0.45 (192 tuned runs of examples/paper_dense_inelastic.toml at ccaab95:
// mean 0.9978 +- 0.0007; 0.9995 +- 0.0007 before the kicks were fixed point) and
// about as much at 0.54 (AMD EPYC, release build). The mean over sixteen seeds (its
// scatter a quarter of a run's) is held within 1 % of the target where the paper drives
// by random acceleration (phi >= 0.45), four of its standard errors, and within 2.5 %
// at phi = 0.3; each run within four of a run's scatter or more (10 % at phi = 0.3, 5 %
// at 0.45 and 0.54; a 5 % bound at 0.3 is 2.1 scatters, which for a Gaussian spread
// fails one of sixteen seeds with odds near one half whenever the last bits change).
// Four seeds were too few: a change in the last bits of the kicks moved their mean at
// 0.45 from 1.005 to 0.988. A run's amplitude moves while measuring by 1.7 % (sd over
// sixteen seeds) at phi = 0.3, by 1.0 % and 1.2 % at 0.45 (192 runs with these settings
// of 1026131 and of the build with the AVX-512 kernels, whose last bits differ; their
// mean T 0.9978 and 0.9991 +- 0.0007) and 0.5 % at 0.54 (48 runs of each): the bounds
// are four of those and more.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/random_acceleration_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

struct TargetCase {
  double phi;
  double tolerance;    // on the mean T over the seeds
  double run_bound;    // on each run's mean T
  double most_change;  // of a run's amplitude while measuring
};

class TunedRandomAcceleration : public ::testing::TestWithParam<TargetCase> {};

TEST_P(TunedRandomAcceleration, MeanTemperatureOverSeedsOnTheTarget) {
  const double phi = GetParam().phi;
  const int seeds = 16;
  double mean_t = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    RunConfig c;
    c.system.n_particles = 500;
    c.system.phi = phi;
    c.contact.restitution = 0.9;
    c.drive.kind = "random_acceleration";
    c.drive.temperature = 1.0;
    c.run.equilibration_steps = 100000;
    c.run.steps = 300000;
    c.run.seed = seed;
    c.measure.rdf_every = 0;
    RunOptions o;
    o.out_dir = enskog::testing::scratch_root() /
                ("enskog_random_acceleration_" + std::to_string(phi) + "_" + std::to_string(seed));
    o.force = true;
    const auto summary = run_simulation(c, o);
    const double t = summary["T"]["mean"];
    EXPECT_NEAR(t, 1.0, GetParam().run_bound) << "seed " << seed;
    EXPECT_TRUE(summary["driver"]["amplitude_tuned"].get<bool>());
    EXPECT_GT(summary["driver"]["amplitude"].get<double>(), 0.0);
    // Settled: the amplitude moves by little while measuring.
    EXPECT_LT(std::abs(summary["driver"]["amplitude_change_while_measuring"].get<double>()), GetParam().most_change);
    RecordProperty("T_seed_" + std::to_string(seed), ::testing::PrintToString(t));

    mean_t += t / seeds;
    std::filesystem::remove_all(o.out_dir);
  }
  EXPECT_NEAR(mean_t, 1.0, GetParam().tolerance);
  RecordProperty("T_mean_over_seeds", ::testing::PrintToString(mean_t));
}

INSTANTIATE_TEST_SUITE_P(Phi, TunedRandomAcceleration,
                         ::testing::Values(TargetCase{0.3, 0.025, 0.10, 0.07}, TargetCase{0.45, 0.01, 0.05, 0.05},
                                           TargetCase{0.54, 0.01, 0.05, 0.03}),
                         [](const ::testing::TestParamInfo<TargetCase>& info) {
                           return "phi_0_" + std::to_string(static_cast<int>(std::lround(100 * info.param.phi)));
                         });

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

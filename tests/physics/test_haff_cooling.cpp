// Homogeneous cooling (no driver) at e = 0.9, phi = 0.1 follows Haff's law
// T(t) = T0 / (1 + t/t0)^2 with t0 from reference/haff.csv (converted to our units)
// until T/T0 = 0.25: the mean of T/T0 over independent runs within 3 %, as the
// hard-sphere test of test_hard_spheres.cpp checks it. Each gas is first equilibrated
// elastically so that its structure (and so its collision rate) is that of an
// equilibrium fluid when cooling starts.
//
// One run of 500 spheres is one trajectory: its deviation from Haff's law moves with the
// last bits of the build (the worst of two seeds was 3.7 % in a release build and 5.8 %
// under AddressSanitizer on the same CPU), so a bound on a single run checks the seed as
// much as the physics. Over 16 runs (release build, AMD EPYC) the mean's worst
// deviation was 1.7 %, with a standard error of 0.4 % from the spread between runs,
// while single runs reached 5.5 %; the mean itself cools slightly slower than Haff's law
// with Enskog's collision rate (velocity correlations the theory leaves out; see the
// hard-sphere test).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/no_driver.hpp"
#include "enskog/drive/rescale_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

TEST(HaffCooling, MeanOverRunsFollowsHaffsLawWithin3PercentUntilAQuarterOfT0) {
  // The table's time unit is sigma sqrt(m / k_B T0) with sigma = m = T0 = 1; ours has
  // d = 2 and m = 4.18879, so one table unit is d sqrt(m / T0) here.
  const double table_t0 = testing::ReferenceTable("haff.csv").lookup("phi", 0.1, "e", 0.9, "t0");
  const double t0 = table_t0 * units::diameter * std::sqrt(units::mass / 1.0);
  const int runs = 16;
  const int steps_per_check = 500;
  std::vector<double> mean_ratio;   // mean of T/T0 over the runs at each check
  std::vector<double> mean_square;  // mean of (T/T0)^2, for the spread between runs
  std::vector<double> times;
  double worst_single = 0.0;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(runs); ++seed) {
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
    for (std::size_t k = 0;; ++k) {
      for (int step = 0; step < steps_per_check; ++step) engine.step();
      const double t = s.time - start;
      const double ratio = temperature(s) / temp0;
      const double haff = 1.0 / ((1.0 + t / t0) * (1.0 + t / t0));
      if (k == mean_ratio.size()) {
        mean_ratio.push_back(0.0);
        mean_square.push_back(0.0);
        times.push_back(t);
      }
      mean_ratio[k] += ratio / runs;
      mean_square[k] += ratio * ratio / runs;
      worst_single = std::max(worst_single, std::abs(ratio / haff - 1.0));
      if (haff <= 0.25) break;
    }
  }
  EXPECT_GT(mean_ratio.size(), 100U);
  double worst = 0.0;
  double stderr_at_worst = 0.0;
  for (std::size_t k = 0; k < mean_ratio.size(); ++k) {
    const double haff = 1.0 / ((1.0 + times[k] / t0) * (1.0 + times[k] / t0));
    const double deviation = std::abs(mean_ratio[k] / haff - 1.0);
    if (deviation > worst) {
      worst = deviation;
      const double variance = (mean_square[k] - mean_ratio[k] * mean_ratio[k]) * runs / (runs - 1.0);
      stderr_at_worst = std::sqrt(std::max(0.0, variance) / runs) / haff;
    }
  }
  EXPECT_LT(mean_ratio.back(), 0.27);  // it did cool to about a quarter
  EXPECT_LT(worst, 0.03);
  RecordProperty("worst_relative_deviation_of_mean", ::testing::PrintToString(worst));
  RecordProperty("stderr_of_mean_at_worst", ::testing::PrintToString(stderr_at_worst));
  RecordProperty("checks", ::testing::PrintToString(mean_ratio.size()));
  RecordProperty("worst_relative_deviation_single_run", ::testing::PrintToString(worst_single));
}

}  // namespace
}  // namespace enskog

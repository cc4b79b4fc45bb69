// The event-driven hard-sphere model against the hard-sphere literature in reference/:
// the mean free time of the elastic fluid against Enskog's (Hansen-Goos g0), the virial
// y of the fluid against the Hansen-Goos equation of state, the FCC solid (it stays
// crystalline, and y follows Speedy's equation of state), and Haff's law of
// homogeneous cooling.
//
// The tables use sigma = m = k_B T = 1; ours has d = 2 and m = 4.18879, so one table
// time unit is d sqrt(m / T) here (as in test_haff_cooling.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/hard/hard_sphere_engine.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/measure/block_average.hpp"

namespace enskog {
namespace {

double table_time_unit(double temperature) { return units::diameter * std::sqrt(units::mass / temperature); }

// One `enskog run` of the hard model from a TOML text, in a scratch directory.
nlohmann::json run_hard(const std::string& name, const std::string& toml_text) {
  const RunConfig config = parse_run_config(toml::parse(toml_text));
  EXPECT_TRUE(config.hard());
  RunOptions options;
  options.out_dir = enskog::testing::scratch_root() / ("enskog_hard_" + name);
  options.force = true;
  nlohmann::json summary = run_simulation(config, options);
  std::filesystem::remove_all(options.out_dir);
  return summary;
}

std::string elastic_config(double phi, const char* init, double equilibration_time, double time) {
  return "[system]\nmodel = \"hard\"\nn_particles = 500\nphi = " + std::to_string(phi) + "\ninit = \"" + init +
         "\"\n[contact]\nrestitution = 1.0\n[drive]\nkind = \"none\"\n[run]\nequilibration_time = " +
         std::to_string(equilibration_time) + "\ntime = " + std::to_string(time) +
         "\nsample_interval = 0.1\nseed = 7\n[measure]\nrdf_every = 0\n";
}

std::string percent(double phi) { return std::to_string(static_cast<int>(std::lround(phi * 100))); }

// a. Mean free time of the elastic fluid (FCC start, melted during equilibration)
// within 2 % of Enskog's 1 / (4 n sigma^2 g0 sqrt(pi k T / m)) with the Hansen-Goos g0.
struct RunLength {
  double phi;
  double equilibration_time;
  double time;
};

class HardSpheresMeanFreeTime : public ::testing::TestWithParam<RunLength> {};

TEST_P(HardSpheresMeanFreeTime, WithinTwoPercentOfEnskog) {
  const auto [phi, equilibration, time] = GetParam();
  const auto summary = run_hard("mft_" + percent(phi), elastic_config(phi, "fcc", equilibration, time));
  const double temperature = summary["T"]["mean"];
  const double reference =
      testing::ReferenceTable("enskog_collision_rate.csv").lookup("phi", phi, "MFT") * table_time_unit(temperature);
  const double measured = summary["collision_statistics"]["mean_free_time"];
  const double collisions = summary["collision_statistics"]["collisions"];
  EXPECT_GT(collisions, 5e4);
  EXPECT_NEAR(measured, reference, 0.02 * reference);
  RecordProperty("mean_free_time", ::testing::PrintToString(measured));
  RecordProperty("mean_free_time_enskog_hg", ::testing::PrintToString(reference));
  RecordProperty("relative_error", ::testing::PrintToString(measured / reference - 1.0));
  RecordProperty("collisions", ::testing::PrintToString(collisions));
}

INSTANTIATE_TEST_SUITE_P(Fluid, HardSpheresMeanFreeTime,
                         ::testing::Values(RunLength{0.05, 100.0, 2000.0}, RunLength{0.2, 20.0, 1000.0}),
                         [](const auto& info) { return "phi" + percent(info.param.phi); });

// b. The collisional virial y of the elastic fluid (random start) within 1 % of the
// Hansen-Goos equation of state, with a standard error below 0.5 % of y.
class HardSpheresFluidEos : public ::testing::TestWithParam<RunLength> {};

TEST_P(HardSpheresFluidEos, YWithinOnePercentOfHansenGoos) {
  const auto [phi, equilibration, time] = GetParam();
  const double y_hg = testing::ReferenceTable("eos_fluid.csv").lookup("phi", phi, "y_HG");
  const auto summary = run_hard("eos_" + percent(phi), elastic_config(phi, "random", equilibration, time));
  const double y = summary["y"]["mean"];
  const double se = summary["y"]["stderr"];
  EXPECT_LT(se, 0.005 * y);
  EXPECT_NEAR(y, y_hg, 0.01 * y_hg) << "stderr " << se;
  RecordProperty("y", ::testing::PrintToString(y));
  RecordProperty("stderr", ::testing::PrintToString(se));
  RecordProperty("y_HG", ::testing::PrintToString(y_hg));
  RecordProperty("relative_error", ::testing::PrintToString(y / y_hg - 1.0));
}

INSTANTIATE_TEST_SUITE_P(Fluid, HardSpheresFluidEos,
                         ::testing::Values(RunLength{0.1, 50.0, 4000.0}, RunLength{0.3, 20.0, 800.0},
                                           RunLength{0.45, 20.0, 300.0}),
                         [](const auto& info) { return "phi" + percent(info.param.phi); });

// c. An FCC start above melting (phi = 0.545) stays a crystal: every sphere stays within
// half a nearest-neighbour distance of its lattice site, the root-mean-square
// displacement from the sites stays below 0.15 of the nearest-neighbour distance (a
// Lindemann-like bound; a melted sample diffuses away from its sites) and does not grow
// from the first half of the run to the second. Its y lies within 2 % of Speedy's
// equation of state for the FCC solid.
class HardSpheresSolid : public ::testing::TestWithParam<double> {};

TEST_P(HardSpheresSolid, FccStaysCrystallineAndYOnSpeedy) {
  const double phi = GetParam();
  const double y_speedy = testing::ReferenceTable("eos_solid_speedy.csv").lookup("phi", phi, "y");
  const std::size_t n = 500;
  System s = make_positions("fcc", n, phi, units::diameter, 7);
  assign_maxwell_velocities(s, 1.0, 7);
  const std::vector<Vec3> sites = [&] {
    std::vector<Vec3> r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = s.particles.position(i);
    return r;
  }();
  // FCC with 4 c^3 sites: cubic cell a = L / c, nearest neighbours a / sqrt 2 apart.
  const double nearest = s.box.length() / std::cbrt(static_cast<double>(n) / 4.0) / std::sqrt(2.0);
  HardSphereEngine engine(s, HardEngineSettings{});
  const auto displacements = [&] {
    double sum = 0.0;
    double largest = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      // The engine sorts the store for locality; the id names the lattice site.
      const Vec3 u = s.box.minimum_image(s.particles.position(i) - sites[s.particles.id[i]]);
      const double u2 = dot(u, u);
      sum += u2;
      largest = std::max(largest, u2);
    }
    return std::make_pair(sum / static_cast<double>(n), std::sqrt(largest));
  };
  const double equilibration = 20.0;
  const double time = 200.0;
  const double every = 0.1;
  engine.advance_to(equilibration);
  engine.reset_sums();
  std::vector<double> y;
  std::vector<double> msd;
  double largest = 0.0;
  const auto samples = static_cast<int>(std::lround(time / every));
  for (int k = 1; k <= samples; ++k) {
    engine.advance_to(equilibration + k * every);
    const CollisionSums& sums = engine.sums();
    y.push_back(sums.virial / (2.0 * sums.kinetic_time_integral));
    engine.reset_sums();
    const auto [mean_square, largest_now] = displacements();
    msd.push_back(mean_square);
    largest = std::max(largest, largest_now);
  }
  const auto half = msd.size() / 2;
  const BlockEstimate first = block_average(std::span<const double>(msd).first(half));
  const BlockEstimate second = block_average(std::span<const double>(msd).subspan(half));
  const double lindemann = std::sqrt(second.mean) / nearest;
  EXPECT_LT(largest, 0.5 * nearest);
  EXPECT_LT(lindemann, 0.15);
  EXPECT_LT(second.mean, 1.1 * first.mean);
  const BlockEstimate yy = block_average(y);
  EXPECT_LT(yy.stderr_, 0.005 * yy.mean);
  EXPECT_NEAR(yy.mean, y_speedy, 0.02 * y_speedy) << "stderr " << yy.stderr_;
  RecordProperty("y", ::testing::PrintToString(yy.mean));
  RecordProperty("stderr", ::testing::PrintToString(yy.stderr_));
  RecordProperty("y_speedy", ::testing::PrintToString(y_speedy));
  RecordProperty("relative_error", ::testing::PrintToString(yy.mean / y_speedy - 1.0));
  RecordProperty("rms_displacement_over_nn_first_half", ::testing::PrintToString(std::sqrt(first.mean) / nearest));
  RecordProperty("rms_displacement_over_nn_second_half", ::testing::PrintToString(lindemann));
  RecordProperty("largest_displacement_over_nn", ::testing::PrintToString(largest / nearest));
  RecordProperty("collisions", ::testing::PrintToString(engine.collisions()));
}

INSTANTIATE_TEST_SUITE_P(Solid, HardSpheresSolid, ::testing::Values(0.56, 0.60),
                         [](const auto& info) { return "phi" + percent(info.param); });

// d. Homogeneous cooling (no driver) at e = 0.9, phi = 0.1 follows Haff's law
// T(t) = T0 / (1 + t/t0)^2 with t0 from reference/haff.csv within 3 % until T/T0 = 0.25,
// with the set-up of the soft-sphere test_haff_cooling.cpp (N = 500, random start,
// elastic equilibration so that the structure is that of an equilibrium fluid when
// cooling starts, checks every 0.05). At N = 500 the box is about half the size at
// which the shear mode goes unstable (reference/shear_instability_estimate.csv,
// L/L_c = 0.48), so the gas stays homogeneous.
//
// Unlike the soft test this compares the mean of T/T0 over 32 independent runs: one run
// of 500 hard spheres wanders about 1.7 % (one standard deviation) from the mean by
// t = t0, and the mean itself cools about 1.5 % slower than Haff's law with Enskog's
// collision rate (velocity correlations that the Enskog theory leaves out; the deviation
// grows with 1 - e, is the same at N = 256 and 2048, and the engine reproduces a
// brute-force event-driven simulation collision by collision), so a single run
// checked against 3 % would fail about half the seeds. 32 runs bring the noise of the
// mean to about 0.3 %.
TEST(HardSpheresHaff, MeanOverRunsFollowsHaffsLawWithin3PercentUntilAQuarterOfT0) {
  const double table_t0 = testing::ReferenceTable("haff.csv").lookup("phi", 0.1, "e", 0.9, "t0");
  const double l_over_lc =
      testing::ReferenceTable("shear_instability_estimate.csv").lookup("phi", 0.1, "e", 0.9, "L_over_Lc");
  ASSERT_LT(l_over_lc, 0.7);  // homogeneous cooling is stable in this box (the estimate is +-30 %)
  const double every = 0.05;
  const int runs = 32;
  std::vector<double> mean_ratio;  // sum of T/T0 over the runs at each check
  double t0 = 0.0;
  double worst_single = 0.0;
  std::uint64_t collisions = 0;
  for (std::uint64_t seed = 1; seed <= runs; ++seed) {
    System s = make_positions("random", 500, 0.1, units::diameter, seed);
    assign_maxwell_velocities(s, 1.0, seed);
    {
      HardSphereEngine warm(s, HardEngineSettings{});
      warm.advance_to(50.0);  // about 20 collisions per particle
    }
    HardEngineSettings inelastic;
    inelastic.restitution = 0.9;
    HardSphereEngine engine(s, inelastic);
    const double temp0 = temperature(s);
    t0 = table_t0 * table_time_unit(temp0);
    const double start = s.time;
    for (std::size_t k = 0;; ++k) {
      engine.advance_to(start + static_cast<double>(k + 1) * every);
      const double t = s.time - start;
      const double haff = 1.0 / ((1.0 + t / t0) * (1.0 + t / t0));
      const double ratio = temperature(s) / temp0;
      if (k == mean_ratio.size()) mean_ratio.push_back(0.0);
      mean_ratio[k] += ratio / runs;
      worst_single = std::max(worst_single, std::abs(ratio / haff - 1.0));
      if (haff <= 0.25) break;
    }
    EXPECT_GT(engine.smallest_gap(), -1e-9 * s.diameter);
    collisions += engine.collisions();
  }
  EXPECT_GT(mean_ratio.size(), 100U);
  double worst = 0.0;
  double at_t0 = 0.0;
  for (std::size_t k = 0; k < mean_ratio.size(); ++k) {
    const double t = static_cast<double>(k + 1) * every;
    const double haff = 1.0 / ((1.0 + t / t0) * (1.0 + t / t0));
    at_t0 = mean_ratio[k] / haff - 1.0;
    worst = std::max(worst, std::abs(at_t0));
  }
  EXPECT_LT(mean_ratio.back(), 0.26);  // it did cool to a quarter
  EXPECT_LT(worst, 0.03);
  RecordProperty("worst_relative_deviation_of_mean", ::testing::PrintToString(worst));
  RecordProperty("relative_deviation_of_mean_at_t0", ::testing::PrintToString(at_t0));
  RecordProperty("worst_relative_deviation_single_run", ::testing::PrintToString(worst_single));
  RecordProperty("collisions", ::testing::PrintToString(collisions));
}

}  // namespace
}  // namespace enskog

// The soft-sphere engine on several threads runs its steps in one team that meets at spin
// barriers and leaves the team when the list must be rebuilt or a step is unstable
// (SoftSphereEngine::team_steps). It must follow the one-thread trajectory through the
// list builds (the forces differ only in the order of the additions across the chunks'
// edges) and stop where one thread stops.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/random_acceleration_driver.hpp"
#include "enskog/drive/rescale_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

System dense_gas() {
  System s = make_positions("random", 1200, 0.5, 2.0, 5);
  assign_maxwell_velocities(s, 1.0, 5);
  return s;
}

NormalContactLaw law_of(const System& s) {
  ContactSettings contact;
  contact.restitution = 0.9;
  return make_contact_law(contact, s.mass, s.diameter);
}

struct RunEnd {
  System system;
  std::size_t builds = 0;
  std::uint64_t steps = 0;
  SoftInstability instability;
};

// `calls` advance() calls of `steps` steps each.
RunEnd run(int threads, int calls, std::uint64_t steps, double max_overlap = 1.0) {
  RunEnd r{dense_gas()};
  RescaleDriver rescale(1.0);
  SoftEngineSettings settings;
  settings.threads = threads;
  settings.max_overlap = max_overlap;
  SoftSphereEngine engine(r.system, law_of(r.system), settings, rescale);
  for (int c = 0; c < calls && !engine.instability().found; ++c) engine.advance(steps);
  r.builds = engine.neighbors().builds();
  r.steps = engine.steps();
  r.instability = engine.instability();
  return r;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(SoftEngineThreads, TeamsFollowTheOneThreadTrajectory) {
  const RunEnd one = run(1, 1, 1500);
  ASSERT_GE(one.builds, 4U) << "the run must leave the team for list builds";
  for (const int threads : {2, 3}) {
    const RunEnd many = run(threads, 1, 1500);
    EXPECT_EQ(many.steps, one.steps);
    EXPECT_EQ(many.builds, one.builds) << threads << " threads";
    EXPECT_EQ(many.system.particles.id, one.system.particles.id) << "the same reorders";
    // Over 0.15 time units the rounding differences of the force order stay far below
    // the positions' scale.
    EXPECT_LT(largest_difference(many.system.particles.x, one.system.particles.x), 1e-9) << threads;
    EXPECT_LT(largest_difference(many.system.particles.vz, one.system.particles.vz), 1e-9) << threads;
    EXPECT_NEAR(many.system.time, one.system.time, 1e-12);
  }
}

TEST(SoftEngineThreads, AnUnstableStepStopsTheTeamWhereOneThreadStops) {
  // A bound on the overlap below what the gas reaches: the first step beyond it ends the run.
  const RunEnd one = run(1, 1, 2000, 0.005);
  ASSERT_TRUE(one.instability.found);
  ASSERT_LT(one.steps, 2000U);
  const RunEnd two = run(2, 1, 2000, 0.005);
  EXPECT_TRUE(two.instability.found);
  EXPECT_EQ(two.steps, one.steps);
  EXPECT_NEAR(two.instability.time, one.instability.time, 1e-12);
}

}  // namespace
}  // namespace enskog

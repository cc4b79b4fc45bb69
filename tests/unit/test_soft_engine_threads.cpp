// The soft-sphere engine on several threads runs its steps in one team that meets at spin
// barriers and leaves the team when the list must be rebuilt or a step is unstable
// (SoftSphereEngine::team_steps). It must give the bits of the ordinary path (a region
// per loop, SoftEngineSettings::team = false), follow the one-thread trajectory through
// the list builds (the forces differ only in the order of the additions across the
// chunks' edges) and stop where one thread stops.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/random_acceleration_driver.hpp"
#include "enskog/drive/rescale_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

// Placed once per size (random placement at phi = 0.5 takes 1.7 s at 5000, AMD EPYC).
System dense_gas(std::size_t n = 1200) {
  static std::map<std::size_t, System> made;
  auto it = made.find(n);
  if (it == made.end()) {
    System s = make_positions("random", n, 0.5, 2.0, 5);
    assign_maxwell_velocities(s, 1.0, 5);
    it = made.emplace(n, std::move(s)).first;
  }
  return it->second;
}

NormalContactLaw law_of(const System& s) {
  ContactSettings contact;
  contact.restitution = 0.9;
  return make_contact_law(contact, s.mass, s.diameter);
}

// A random acceleration that counts the parts of its kicks the engine draws ahead.
class CountedKicks final : public Driver {
 public:
  explicit CountedKicks(const RandomAccelerationSettings& settings) : inner_(settings) {}
  void apply(System& system, double dt, double kinetic_energy) override { inner_.apply(system, dt, kinetic_energy); }
  const VelocityKicks* velocity_kicks(const System& system, double dt, double kinetic_energy) override {
    return inner_.velocity_kicks(system, dt, kinetic_energy);
  }
  std::size_t plan_kick_parts(std::size_t n, int chunks) override { return inner_.plan_kick_parts(n, chunks); }
  void draw_kick_part(std::size_t part) override {
    ++drawn_ahead_;
    inner_.draw_kick_part(part);
  }
  void kicks_applied(const System& system, double velocity_dot_kick) override {
    inner_.kicks_applied(system, velocity_dot_kick);
  }
  [[nodiscard]] nlohmann::json describe() const override { return inner_.describe(); }
  [[nodiscard]] std::size_t drawn_ahead() const { return drawn_ahead_; }

 private:
  RandomAccelerationDriver inner_;
  std::atomic<std::size_t> drawn_ahead_{0};  // the team's threads draw at once
};

struct RunEnd {
  System system;
  std::size_t builds = 0;
  std::uint64_t steps = 0;
  SoftInstability instability;
  PairSums sums;  // of the last step
  std::size_t kick_parts_drawn_ahead = 0;
};

struct Options {
  int threads = 1;
  int calls = 1;  // advance() calls of `steps` steps each
  std::uint64_t steps = 1500;
  double max_overlap = 1.0;
  bool team = true;
  bool team_needs_a_core_each = true;
  bool kicks = false;  // a tuned random acceleration in place of rescaling
  std::size_t particles = 1200;
  std::size_t drift_zeroes_forces_up_to = SoftEngineSettings{}.drift_zeroes_forces_up_to;
};

RunEnd run(const Options& o) {
  RunEnd r{dense_gas(o.particles)};
  RescaleDriver rescale(1.0);
  RandomAccelerationSettings kick_settings;
  kick_settings.seed = 11;
  kick_settings.tune_window = 50;
  kick_settings.initial_amplitude = 5.0;
  CountedKicks kicks(kick_settings);
  SoftEngineSettings settings;
  settings.threads = o.threads;
  settings.max_overlap = o.max_overlap;
  settings.team = o.team;
  settings.team_needs_a_core_each = o.team_needs_a_core_each;
  settings.drift_zeroes_forces_up_to = o.drift_zeroes_forces_up_to;
  SoftSphereEngine engine(r.system, law_of(r.system), settings, o.kicks ? static_cast<Driver&>(kicks) : rescale);
  for (int c = 0; c < o.calls && !engine.instability().found; ++c) engine.advance(o.steps);
  r.builds = engine.neighbors().builds();
  r.steps = engine.steps();
  r.instability = engine.instability();
  r.sums = engine.pair_sums();
  r.kick_parts_drawn_ahead = kicks.drawn_ahead();
  return r;
}

RunEnd run(int threads, int calls, std::uint64_t steps, double max_overlap = 1.0) {
  return run(Options{threads, calls, steps, max_overlap});
}

// The team runs only with a core for each thread, as OpenMP counts them (the CPUs this
// process may use): on one core both runs of a comparison would take the ordinary path.
bool team_can_run() { return omp_get_num_procs() >= 2; }

double largest_difference(const ParticleArray& a, const ParticleArray& b) {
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

// Whether the drift zeroes the forces or the pair loop clears them first, the forces
// the pair loop adds up start from zero: the same bits, on one thread and in a team,
// rescaled or kicked, through list builds.
TEST(SoftEngineThreads, ForcesClearedByTheDriftOrByThePairLoopGiveTheSameBits) {
  for (const int threads : {1, 2}) {
    for (const bool kicks : {false, true}) {
      Options drift_clears{threads};
      drift_clears.kicks = kicks;
      drift_clears.drift_zeroes_forces_up_to = std::numeric_limits<std::size_t>::max();
      Options loop_clears = drift_clears;
      loop_clears.drift_zeroes_forces_up_to = 0;
      const RunEnd a = run(drift_clears), b = run(loop_clears);
      ASSERT_GE(a.builds, 4U);
      EXPECT_EQ(a.system.particles.x, b.system.particles.x) << threads << " threads, kicks " << kicks;
      EXPECT_EQ(a.system.particles.vz, b.system.particles.vz) << threads << " threads, kicks " << kicks;
      EXPECT_EQ(a.system.particles.fy, b.system.particles.fy) << threads << " threads, kicks " << kicks;
      EXPECT_EQ(a.sums.virial_contact, b.sums.virial_contact);
    }
  }
}

// The team's chunks are those of the ordinary path's loops: the same bits, also for the
// last step's stress sums, for steps split into calls (each ending synchronised), and for
// kicks whose tuning follows the drift's energy account.
TEST(SoftEngineThreads, TheTeamGivesTheBitsOfTheOrdinaryPath) {
  if (!team_can_run()) GTEST_SKIP() << "one core: no team to compare";
  for (const bool kicks : {false, true}) {
    for (const auto [calls, steps] : {std::pair{1, 1500}, std::pair{3, 400}, std::pair{200, 3}}) {
      Options o{2, calls, static_cast<std::uint64_t>(steps)};
      o.kicks = kicks;
      const RunEnd team = run(o);
      o.team = false;
      const RunEnd ordinary = run(o);
      ASSERT_GE(team.builds, 2U);
      EXPECT_EQ(team.system.particles.x, ordinary.system.particles.x) << kicks << " " << calls;
      EXPECT_EQ(team.system.particles.vy, ordinary.system.particles.vy) << kicks << " " << calls;
      EXPECT_EQ(team.sums.virial_contact, ordinary.sums.virial_contact) << kicks << " " << calls;
      EXPECT_EQ(team.sums.dissipation, ordinary.sums.dissipation) << kicks << " " << calls;
      EXPECT_EQ(team.sums.potential, ordinary.sums.potential) << kicks << " " << calls;
      EXPECT_GT(team.sums.dissipation, 0.0) << "the last step's stress sums were made";
    }
  }
}

// Teams larger than this machine may have cores, run anyway: after the pair loop a thread
// then waits for two or three threads before it, not one, and a block's deferred forces
// come from several earlier blocks. The kicks' parts, drawn only by a team, show that it ran.
TEST(SoftEngineThreads, TeamsOfThreeAndFourThreadsGiveTheBitsOfTheOrdinaryPath) {
  for (const int threads : {3, 4}) {
    for (const bool kicks : {false, true}) {
      Options o{threads, 3, 150};
      o.kicks = kicks;
      o.team_needs_a_core_each = false;
      const RunEnd team = run(o);
      o.team = false;
      const RunEnd ordinary = run(o);
      ASSERT_GE(team.builds, 2U) << threads;
      if (kicks) {  // a rescaled run draws no kicks on either path
        EXPECT_GE(team.kick_parts_drawn_ahead, 400U) << threads << ": the team ran most steps";
        EXPECT_EQ(ordinary.kick_parts_drawn_ahead, 0U) << threads;
      }
      EXPECT_EQ(team.system.particles.x, ordinary.system.particles.x) << threads << " " << kicks;
      EXPECT_EQ(team.system.particles.vy, ordinary.system.particles.vy) << threads << " " << kicks;
      EXPECT_EQ(team.sums.virial_contact, ordinary.sums.virial_contact) << threads << " " << kicks;
      EXPECT_EQ(team.sums.dissipation, ordinary.sums.dissipation) << threads << " " << kicks;
    }
  }
}

// With two groups of 128 rows of sixteen particles or more, the team's threads draw the
// kicks in parts (each the part nearest its drift's chunk): the bits of the ordinary
// path, which draws them on one thread.
TEST(SoftEngineThreads, KicksDrawnInPartsByTheTeamGiveTheBitsOfTheOrdinaryPath) {
  if (!team_can_run()) GTEST_SKIP() << "one core: no team to compare";
  RandomAccelerationDriver probe(RandomAccelerationSettings{});
  Options o{2, 3, 150};
  o.kicks = true;
  o.particles = 5000;
  ASSERT_EQ(probe.plan_kick_parts(o.particles, 2), 2U);
  const RunEnd team = run(o);
  o.team = false;
  const RunEnd ordinary = run(o);
  ASSERT_GE(team.builds, 2U);
  EXPECT_GE(team.kick_parts_drawn_ahead, 2U * 400) << "the team drew both parts of most steps";
  EXPECT_EQ(ordinary.kick_parts_drawn_ahead, 0U);
  EXPECT_EQ(team.system.particles.x, ordinary.system.particles.x);
  EXPECT_EQ(team.system.particles.vy, ordinary.system.particles.vy);
  EXPECT_EQ(team.sums.dissipation, ordinary.sums.dissipation);
}

// An unstable step after the team has left and re-entered for list builds: the bound on
// the overlap is just above the largest overlap before the second build, so the first
// step beyond it comes later.
TEST(SoftEngineThreads, AnUnstableStepAfterListBuildsStopsTheTeamAsTheOrdinaryPath) {
  if (!team_can_run()) GTEST_SKIP() << "one core: no team to compare";
  double before_second_build = 0.0;
  {
    System s = dense_gas();
    RescaleDriver rescale(1.0);
    SoftSphereEngine engine(s, law_of(s), SoftEngineSettings{}, rescale);
    while (engine.neighbors().builds() < 2) {
      engine.advance(1);
      before_second_build = std::max(before_second_build, engine.pair_sums().max_overlap);
    }
  }
  Options o{2, 1, 3000, 1.0001 * before_second_build};
  const RunEnd team = run(o);
  o.team = false;
  const RunEnd ordinary = run(o);
  ASSERT_TRUE(team.instability.found);
  EXPECT_GE(team.builds, 2U);
  EXPECT_EQ(team.steps, ordinary.steps);
  EXPECT_EQ(team.instability.time, ordinary.instability.time);
  EXPECT_EQ(team.system.particles.x, ordinary.system.particles.x);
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

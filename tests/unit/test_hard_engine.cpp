// The event-driven hard-sphere engine on small systems: no two spheres ever overlap
// (checked by brute force after every event), momentum and (for e = 1) energy are
// conserved, inelastic collisions only remove energy, overlapping input is refused, a
// head-on pair meets at the analytic times, neither a velocity rescale, the
// neighbour-shell skin nor the width of the list entries changes the trajectory, and
// the engine reproduces a brute-force event-driven run (tests/brute_force_event_driven.hpp)
// collision by collision; a system large enough for the engine's prefetching keeps the
// same invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "../brute_force_event_driven.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/system.hpp"
#include "enskog/hard/hard_sphere_engine.hpp"
#include "enskog/init/initial_state.hpp"

namespace enskog {
namespace {

// What the event hook saw.
struct Watch {
  std::uint64_t events = 0;
  double smallest_gap = std::numeric_limits<double>::infinity();
  double kinetic_start = 0.0;
  double last_kinetic = 0.0;
  double largest_kinetic_rise = 0.0;  // of the running kinetic energy between two events
};

void on_event(void* context, const HardSphereEngine& engine) {
  auto& w = *static_cast<Watch*>(context);
  ++w.events;
  w.smallest_gap = std::min(w.smallest_gap, engine.smallest_gap());
  w.largest_kinetic_rise = std::max(w.largest_kinetic_rise, engine.kinetic_energy() - w.last_kinetic);
  w.last_kinetic = engine.kinetic_energy();
}

// Total momentum in units of that of one thermal particle times N.
double relative_momentum(const System& s) {
  return norm(total_momentum(s)) / (std::sqrt(s.mass * temperature(s)) * static_cast<double>(s.size()));
}

struct SmallSystem {
  std::size_t n;
  const char* init;
  double phi;
};

std::string name_of(const SmallSystem& c) {
  return std::string(c.init) + "_N" + std::to_string(c.n) + "_phi" + std::to_string(static_cast<int>(c.phi * 100));
}

System small_system(const SmallSystem& c, std::uint64_t seed) {
  System s = make_positions(c.init, c.n, c.phi, units::diameter, seed);
  assign_maxwell_velocities(s, 1.0, seed);
  return s;
}

// Runs until `collisions` collisions have happened, checking momentum and energy at every
// stop; returns the worst relative energy change seen.
double run_collisions(HardSphereEngine& engine, System& s, std::uint64_t collisions, double chunk) {
  const double kinetic0 = kinetic_energy(s);
  double worst_energy = 0.0;
  double t = s.time;
  while (engine.collisions() < collisions) {
    t += chunk;
    engine.advance_to(t);
    EXPECT_LT(relative_momentum(s), 1e-13) << "t = " << t;
    EXPECT_NEAR(engine.kinetic_energy(), kinetic_energy(s), 1e-14 * kinetic0);
    worst_energy = std::max(worst_energy, std::abs(kinetic_energy(s) - kinetic0) / kinetic0);
  }
  return worst_energy;
}

class HardEngineSmall : public ::testing::TestWithParam<SmallSystem> {};

TEST_P(HardEngineSmall, NoOverlapAfterAnyEventAndElasticConservation) {
  const SmallSystem c = GetParam();
  System s = small_system(c, 3);
  HardEngineSettings settings;  // e = 1
  ASSERT_GE(s.box.length(), 2.0 * (s.diameter + settings.skin)) << "the box does not allow this system";
  HardSphereEngine engine(s, settings);
  Watch w;
  w.last_kinetic = w.kinetic_start = engine.kinetic_energy();
  engine.set_event_hook(on_event, &w);
  EXPECT_GT(engine.smallest_gap(), -1e-9 * s.diameter);
  const double worst_energy = run_collisions(engine, s, 3000, 0.05);
  EXPECT_GT(w.events, engine.collisions());  // the hook saw every collision (and the list rebuilds)
  EXPECT_GT(w.smallest_gap, -1e-9 * s.diameter);
  EXPECT_LT(worst_energy, 1e-12);
  EXPECT_LT(w.largest_kinetic_rise, 1e-12 * w.kinetic_start);
  // Positions are handed back folded into the box.
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (const double u : {s.particles.x[i], s.particles.y[i], s.particles.z[i]}) {
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, s.box.length());
    }
  }
  RecordProperty("collisions", ::testing::PrintToString(engine.collisions()));
  RecordProperty("smallest_gap_over_d", ::testing::PrintToString(w.smallest_gap / s.diameter));
  RecordProperty("worst_energy_change", ::testing::PrintToString(worst_energy));
}

TEST_P(HardEngineSmall, InelasticCollisionsOnlyRemoveEnergy) {
  const SmallSystem c = GetParam();
  System s = small_system(c, 4);
  HardEngineSettings settings;
  settings.restitution = 0.9;
  HardSphereEngine engine(s, settings);
  Watch w;
  w.last_kinetic = w.kinetic_start = engine.kinetic_energy();
  engine.set_event_hook(on_event, &w);
  const double kinetic0 = kinetic_energy(s);
  const double momentum_scale = std::sqrt(s.mass * temperature(s)) * static_cast<double>(s.size());  // at T0
  // Ten collisions per particle take T down to about a quarter.
  const std::uint64_t collisions = 10 * s.size();
  double t = 0.0;
  double previous = kinetic0;
  while (engine.collisions() < collisions) {
    t += 0.05;
    engine.advance_to(t);
    EXPECT_LT(norm(total_momentum(s)), 1e-13 * momentum_scale) << "t = " << t;
    // The running sum of the collisions' losses is the kinetic energy of the velocities.
    EXPECT_NEAR(w.last_kinetic, kinetic_energy(s), 1e-12 * kinetic0);
    EXPECT_LE(kinetic_energy(s), previous * (1.0 + 1e-14));
    previous = kinetic_energy(s);
  }
  EXPECT_GT(w.events, engine.collisions());
  EXPECT_LT(kinetic_energy(s), 0.5 * kinetic0);
  EXPECT_LT(w.largest_kinetic_rise, 1e-12 * kinetic0);
  EXPECT_GT(w.smallest_gap, -1e-9 * s.diameter);
  RecordProperty("kinetic_energy_left", ::testing::PrintToString(kinetic_energy(s) / kinetic0));
}

INSTANTIATE_TEST_SUITE_P(States, HardEngineSmall,
                         ::testing::Values(SmallSystem{32, "fcc", 0.2}, SmallSystem{32, "fcc", 0.45},
                                           SmallSystem{32, "fcc", 0.6}, SmallSystem{32, "random", 0.2},
                                           SmallSystem{32, "random", 0.45}, SmallSystem{32, "random", 0.6},
                                           SmallSystem{108, "fcc", 0.2}, SmallSystem{108, "fcc", 0.45},
                                           SmallSystem{108, "fcc", 0.6}, SmallSystem{108, "random", 0.2},
                                           SmallSystem{108, "random", 0.45}, SmallSystem{108, "random", 0.6}),
                         [](const auto& info) { return name_of(info.param); });

System two_spheres(double length, const Vec3& a, const Vec3& b) {
  System s;
  s.particles.resize(2);
  s.box = Box(length);
  s.particles.set_position(0, a);
  s.particles.set_position(1, b);
  s.particles.set_velocity(0, {1.0, 0.0, 0.0});
  s.particles.set_velocity(1, {-1.0, 0.0, 0.0});
  return s;
}

void construct(System& s, const HardEngineSettings& settings) { const HardSphereEngine engine(s, settings); }

TEST(HardEngine, OverlappingSpheresAreRefused) {
  // 20: a grid of cells; 5.5: one cell (the box is below 2 reach + 1 cells).
  for (const double length : {20.0, 5.5}) {
    System inside = two_spheres(length, {2.0, 2.0, 2.0}, {3.9, 2.0, 2.0});
    EXPECT_THROW(construct(inside, HardEngineSettings{}), Error) << length;
    // Overlapping through the periodic boundary (distance 1.5 by minimum image).
    System across = two_spheres(length, {0.5, 2.0, 2.0}, {length - 1.0, 2.0, 2.0});
    EXPECT_THROW(construct(across, HardEngineSettings{}), Error) << length;
    System touching = two_spheres(length, {2.0, 2.0, 2.0}, {2.0, 4.0, 2.0});
    EXPECT_NO_THROW(construct(touching, HardEngineSettings{})) << length;
  }
  System fine = two_spheres(20.0, {2.0, 2.0, 2.0}, {8.0, 2.0, 2.0});
  HardEngineSettings no_skin;
  no_skin.skin = 0.0;
  EXPECT_THROW(construct(fine, no_skin), Error);
}

TEST(HardEngine, HeadOnPairCollidesOnceAtTheAnalyticTime) {
  // Centres 6 apart closing at speed 2: contact after (6 - 2) / 2 = 2, then they recede;
  // in a box of 20 they next meet through the boundary when 20 - (2 + 2 (t - 2)) = 2, at t = 10.
  System s = two_spheres(20.0, {7.0, 10.0, 10.0}, {13.0, 10.0, 10.0});
  HardSphereEngine engine(s, HardEngineSettings{});
  engine.advance_to(2.0 - 1e-9);
  EXPECT_EQ(engine.collisions(), 0U);
  engine.advance_to(2.0 + 1e-9);
  EXPECT_EQ(engine.collisions(), 1U);
  EXPECT_NEAR(s.particles.vx[0], -1.0, 1e-15);
  EXPECT_NEAR(s.particles.vx[1], 1.0, 1e-15);
  engine.advance_to(10.0 - 1e-9);
  EXPECT_EQ(engine.collisions(), 1U);
  engine.advance_to(10.0 + 1e-9);
  EXPECT_EQ(engine.collisions(), 2U);
  // The collisional virial of the two: 2 m |dv| d per collision, and the kinetic integral.
  EXPECT_NEAR(engine.sums().virial, 2 * (s.mass * 2.0 * s.diameter), 1e-12);
  EXPECT_NEAR(engine.sums().kinetic_time_integral, kinetic_energy(s) * s.time, 1e-9);
  EXPECT_NEAR(engine.sums().duration, s.time, 1e-12);
}

// Largest minimum-image distance between the same particle in two systems.
// Where each particle id sits in b (the engine reorders its System's store; ids stay).
std::vector<std::size_t> index_by_id(const System& b) {
  std::vector<std::size_t> where(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) where[b.particles.id[k]] = k;
  return where;
}

double largest_difference(const System& a, const System& b) {
  double worst = 0.0;
  const auto where = index_by_id(b);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t k = where[a.particles.id[i]];
    const Vec3 dr = a.box.minimum_image(a.particles.position(i) - b.particles.position(k));
    worst = std::max(worst, norm(dr));
  }
  return worst;
}

double largest_velocity_difference(const System& a, const System& b) {
  double worst = 0.0;
  const auto where = index_by_id(b);
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, norm(a.particles.velocity(i) - b.particles.velocity(where[a.particles.id[i]])));
  }
  return worst;
}

TEST(HardEngine, ScaleVelocitiesGivesTheTrajectoryOfScaledVelocities) {
  const double s_factor = 1.7;
  System a = small_system({108, "random", 0.3}, 5);
  HardSphereEngine engine_a(a, HardEngineSettings{});
  engine_a.advance_to(2.0);
  const std::uint64_t collisions_before = engine_a.collisions();
  // b: the state of a at t = 2 with its velocities scaled, in a fresh engine.
  System b = a;
  for (std::size_t i = 0; i < b.size(); ++i) b.particles.set_velocity(i, b.particles.velocity(i) * s_factor);
  HardSphereEngine engine_b(b, HardEngineSettings{});
  engine_a.scale_velocities(s_factor);
  EXPECT_NEAR(engine_a.kinetic_energy(), kinetic_energy(b), 1e-13 * kinetic_energy(b));
  EXPECT_EQ(largest_velocity_difference(a, b), 0.0);  // the System sees the scaled velocities at once
  engine_a.advance_to(4.0);
  engine_b.advance_to(4.0);
  const std::uint64_t collisions = engine_a.collisions() - collisions_before;
  EXPECT_GT(collisions, 400U);
  EXPECT_EQ(collisions, engine_b.collisions());
  EXPECT_LT(largest_difference(a, b), 1e-9 * a.diameter);
  EXPECT_LT(largest_velocity_difference(a, b), 1e-9);
  RecordProperty("collisions", ::testing::PrintToString(collisions));
  RecordProperty("largest_position_difference", ::testing::PrintToString(largest_difference(a, b)));
}

TEST(HardEngine, TrajectoryDoesNotDependOnTheSkin) {
  const System start = small_system({108, "random", 0.45}, 6);
  System a = start;
  System b = start;
  HardEngineSettings thin;
  thin.skin = 0.3;
  HardEngineSettings thick;
  thick.skin = 1.4;
  HardSphereEngine engine_a(a, thin);
  HardSphereEngine engine_b(b, thick);
  engine_a.advance_to(4.0);
  engine_b.advance_to(4.0);
  EXPECT_GT(engine_a.collisions(), 1000U);
  EXPECT_EQ(engine_a.collisions(), engine_b.collisions());
  EXPECT_NE(engine_a.list_rebuilds(), engine_b.list_rebuilds());  // the two did differ inside
  EXPECT_LT(largest_difference(a, b), 1e-9 * a.diameter);
  RecordProperty("collisions", ::testing::PrintToString(engine_a.collisions()));
  RecordProperty("largest_position_difference", ::testing::PrintToString(largest_difference(a, b)));
}

TEST(HardEngine, TrajectoryDoesNotDependOnTheCellReach) {
  // Finer cells change which stencil a rebuild scans and in what order its centres come,
  // not which pairs it finds: every reach gives the same events.
  const System start = small_system({500, "random", 0.3}, 8);
  std::vector<System> runs;
  std::vector<std::uint64_t> collisions, rebuilds;
  for (const int reach : {1, 2, 3}) {
    System s = start;
    HardEngineSettings settings;
    settings.cell_reach = reach;
    HardSphereEngine engine(s, settings);
    engine.advance_to(4.0);
    runs.push_back(s);
    collisions.push_back(engine.collisions());
    rebuilds.push_back(engine.list_rebuilds());
  }
  EXPECT_GT(collisions[0], 2000U);
  EXPECT_GT(rebuilds[0], 500U);
  for (std::size_t k = 1; k < runs.size(); ++k) {
    EXPECT_EQ(collisions[k], collisions[0]) << "reach " << k + 1;
    EXPECT_EQ(rebuilds[k], rebuilds[0]) << "reach " << k + 1;
    EXPECT_LT(largest_difference(runs[k], runs[0]), 1e-9 * start.diameter) << "reach " << k + 1;
  }
}

TEST(HardEngine, RefusesACellReachOutsideOneToThree) {
  for (const int reach : {0, 4}) {
    System s = small_system({108, "random", 0.3}, 9);
    HardEngineSettings settings;
    settings.cell_reach = reach;
    EXPECT_THROW(construct(s, settings), Error) << reach;
  }
}

TEST(HardEngine, TrajectoryDoesNotDependOnTheListEntryWidth) {
  const System start = small_system({256, "random", 0.45}, 7);
  System a = start;
  System b = start;
  HardEngineSettings narrow;
  HardEngineSettings wide;
  wide.wide_lists = true;
  HardSphereEngine engine_a(a, narrow);
  HardSphereEngine engine_b(b, wide);
  engine_a.advance_to(3.0);
  engine_b.advance_to(3.0);
  EXPECT_GT(engine_a.collisions(), 2000U);
  EXPECT_GT(engine_a.list_rebuilds(), 200U);
  EXPECT_EQ(engine_a.collisions(), engine_b.collisions());
  EXPECT_EQ(engine_a.list_rebuilds(), engine_b.list_rebuilds());
  EXPECT_EQ(largest_difference(a, b), 0.0);
  EXPECT_EQ(largest_velocity_difference(a, b), 0.0);
}

// From prefetch_from particles on the engine prefetches the probable next events' lines
// and a rebuild's rows (the large-system path, which no small system takes): five
// collisions a particle there keep momentum and energy, and no two spheres overlap at the end.
TEST(HardEngine, ALargeSystemKeepsMomentumEnergyAndNoOverlap) {
  System s = small_system({8788, "fcc", 0.45}, 11);
  ASSERT_GE(s.size(), HardSphereEngine::prefetch_from);
  HardSphereEngine engine(s, HardEngineSettings{});
  const double worst_energy = run_collisions(engine, s, 5 * s.size(), 0.05);
  EXPECT_LT(worst_energy, 1e-12);
  EXPECT_GT(engine.list_rebuilds(), s.size() / 2);
  EXPECT_GT(engine.smallest_gap(), -1e-9 * s.diameter);
}

TEST(HardEngine, ReproducesABruteForceEventDrivenRunCollisionByCollision) {
  struct Case {
    SmallSystem system;
    double restitution;
    double time;
  };
  for (const Case& c : {Case{{108, "fcc", 0.2}, 1.0, 7.0}, Case{{108, "random", 0.45}, 0.8, 2.0}}) {
    System a = small_system(c.system, 8);
    System b = a;
    HardEngineSettings settings;
    settings.restitution = c.restitution;
    HardSphereEngine engine(a, settings);
    testing::BruteForceEventDriven reference{b, c.restitution};
    for (int k = 1; k <= 10; ++k) {
      const double t = c.time * k / 10;
      engine.advance_to(t);
      reference.advance_to(t);
      ASSERT_EQ(engine.collisions(), reference.collisions) << name_of(c.system) << " t = " << t;
      ASSERT_LT(largest_difference(a, b), 1e-9 * a.diameter) << name_of(c.system) << " t = " << t;
    }
    EXPECT_GT(reference.collisions, 300U) << name_of(c.system);
    RecordProperty("collisions_" + name_of(c.system), ::testing::PrintToString(reference.collisions));
    RecordProperty("largest_position_difference_" + name_of(c.system),
                   ::testing::PrintToString(largest_difference(a, b)));
  }
}

}  // namespace
}  // namespace enskog

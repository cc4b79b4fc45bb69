// Lubachevsky-Stillinger compression: the packing reaches the target packing fraction
// with no two spheres overlapping (all pairs checked), the same seed gives the same
// packing, growing spheres never overlap while they grow (checked after every event),
// and a target beyond jamming is refused with a message instead of running forever.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "enskog/core/error.hpp"
#include "enskog/core/system.hpp"
#include "enskog/hard/hard_sphere_engine.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/init/lubachevsky_stillinger.hpp"

namespace enskog {
namespace {

double smallest_gap(const System& s) {
  double smallest = std::numeric_limits<double>::infinity();
  const auto& p = s.particles;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      smallest = std::min(smallest, norm(s.box.minimum_image(p.position(i) - p.position(j))) - s.diameter);
    }
  }
  return smallest;
}

TEST(LubachevskyStillinger, ReachesPhi060WithoutOverlap) {
  const System s = make_positions("lubachevsky_stillinger", 500, 0.60, 2.0, 3);
  EXPECT_NEAR(s.packing_fraction(), 0.60, 1e-12);
  EXPECT_DOUBLE_EQ(s.diameter, 2.0);
  const double gap = smallest_gap(s);
  EXPECT_GE(gap, 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 r = s.particles.position(i);
    for (const double u : {r.x, r.y, r.z}) {
      EXPECT_GE(u, 0.0);
      EXPECT_LT(u, s.box.length());
    }
  }
  RecordProperty("smallest_gap_over_d", ::testing::PrintToString(gap / s.diameter));
  // A hard-sphere engine accepts it as it is.
  System copy = s;
  EXPECT_NO_THROW(HardSphereEngine(copy, HardEngineSettings{}));
}

TEST(LubachevskyStillinger, SameSeedSamePacking) {
  const System a = make_positions("lubachevsky_stillinger", 108, 0.5, 2.0, 7);
  const System b = make_positions("lubachevsky_stillinger", 108, 0.5, 2.0, 7);
  const System c = make_positions("lubachevsky_stillinger", 108, 0.5, 2.0, 8);
  EXPECT_EQ(a.particles.x, b.particles.x);
  EXPECT_EQ(a.particles.z, b.particles.z);
  EXPECT_NE(a.particles.x, c.particles.x);
}

struct GrowthWatch {
  double smallest = std::numeric_limits<double>::infinity();
  std::uint64_t events = 0;
};

TEST(LubachevskyStillinger, GrowingSpheresNeverOverlap) {
  // Points growing at a fast rate in a small box, checked by brute force after every event.
  System s = make_positions("fcc", 108, 0.55, 2.0, 1);
  assign_maxwell_velocities(s, 1.0, 1);
  s.diameter = 0.0;
  HardEngineSettings settings;
  settings.growth_rate = 0.1;
  settings.list_diameter = 2.0;
  settings.skin = 0.5;
  GrowthWatch watch;
  HardSphereEngine engine(s, settings);
  engine.set_event_hook(
      [](void* context, const HardSphereEngine& e) {
        auto& w = *static_cast<GrowthWatch*>(context);
        w.smallest = std::min(w.smallest, e.smallest_gap());
        ++w.events;
      },
      &watch);
  engine.advance_to(2.0 / 0.1);
  EXPECT_GT(engine.collisions(), 1000U);
  EXPECT_NEAR(engine.diameter(), 2.0, 1e-12);
  EXPECT_GT(watch.smallest, -1e-9 * 2.0);
  RecordProperty("collisions", ::testing::PrintToString(engine.collisions()));
  RecordProperty("smallest_gap", ::testing::PrintToString(watch.smallest));
}

TEST(LubachevskyStillinger, BeyondJammingIsRefused) {
  try {
    (void)make_positions("lubachevsky_stillinger", 256, 0.67, 2.0, 1);
    FAIL() << "phi = 0.67 is above random close packing and must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("jammed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace enskog

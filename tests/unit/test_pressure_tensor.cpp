// The pressure tensor's sums and the dissipated power: the pair loop's tensors on a
// hand-built configuration, the dashpot's power integrated over a binary collision
// against the energy the collision lost, and the kinetic theory's collisional
// dissipation rate against Haff's cooling time in reference/haff.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../head_on_pair.hpp"
#include "../paper_contact_law.hpp"
#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/drive/no_driver.hpp"
#include "enskog/neighbor/verlet_list.hpp"
#include "enskog/soft/pair_forces.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"
#include "enskog/theory/collision_rate.hpp"

namespace enskog {
namespace {

// Two spheres overlapping by 0.01 along (1, 1, 0) / sqrt 2 and, far from them, two that
// attract across a gap of 0.05 along (0, 1, 1) / sqrt 2, all at rest.
TEST(PressureTensorSums, PairsGiveTheOuterProductOfTheirSeparationAndForce) {
  const NormalContactLaw law = testing::paper_contact_law(3e-10);
  System s;
  s.particles.resize(4);
  s.box = Box(20.0);
  const double a = 1.99 / std::numbers::sqrt2;
  const double b = 2.05 / std::numbers::sqrt2;
  s.particles.set_position(0, {3.0, 3.0, 3.0});
  s.particles.set_position(1, {3.0 + a, 3.0 + a, 3.0});
  s.particles.set_position(2, {12.0, 12.0, 12.0});
  s.particles.set_position(3, {12.0, 12.0 + b, 12.0 + b});
  VerletList list(law.range(), 0.2);
  list.build(s);
  const PairSums sums = PairForces().compute(s, list, law);

  const double f_contact = 7e4 * 0.01;
  const double f_vdw_overlap = law.cohesion.force(-0.01);
  const double f_vdw_gap = law.cohesion.force(0.05);
  // r_a F_b = f r n_a n_b with n_a n_b = 1/2 for the two directions' components.
  EXPECT_NEAR(sums.stress_contact.xx, 0.5 * f_contact * 1.99, 1e-9);
  EXPECT_NEAR(sums.stress_contact.yy, 0.5 * f_contact * 1.99, 1e-9);
  EXPECT_NEAR(sums.stress_contact.xy, 0.5 * f_contact * 1.99, 1e-9);
  EXPECT_NEAR(sums.stress_contact.zz, 0.0, 1e-12);
  EXPECT_NEAR(sums.stress_contact.xz, 0.0, 1e-12);
  EXPECT_NEAR(sums.stress_contact.yz, 0.0, 1e-12);
  EXPECT_NEAR(sums.stress_cohesive.xy, 0.5 * f_vdw_overlap * 1.99, 1e-15);
  EXPECT_NEAR(sums.stress_cohesive.yz, 0.5 * f_vdw_gap * 2.05, 1e-15);
  EXPECT_NEAR(sums.stress_cohesive.xx, 0.5 * f_vdw_overlap * 1.99, 1e-15);
  EXPECT_NEAR(sums.stress_cohesive.zz, 0.5 * f_vdw_gap * 2.05, 1e-15);
  EXPECT_NEAR(sums.stress_contact.trace(), sums.virial_contact, 1e-9);
  EXPECT_NEAR(sums.stress_cohesive.trace(), sums.virial_cohesive, 1e-15);
  EXPECT_DOUBLE_EQ(sums.dissipation, 0.0);  // at rest the dashpot does no work
}

// Head-on (testing::head_on_pair): the dashpot's power summed over the contact's steps is
// the kinetic energy the pair lost (the spring's energy is back by the end).
TEST(PressureTensorSums, DashpotPowerIntegratesToTheEnergyACollisionLoses) {
  for (const double e : {0.5, 0.9}) {
    System s = testing::head_on_pair();
    ContactSettings c;
    c.restitution = e;
    const NormalContactLaw law = make_contact_law(c, s.mass, s.diameter);
    NoDriver none;
    const double dt = 5e-5;
    SoftSphereEngine engine(s, law, SoftEngineSettings{dt, 0.2, 1, true}, none);
    double dissipated = 0.0;
    bool touched = false;
    for (int k = 0; k < 100000; ++k) {
      engine.step();
      if (engine.pair_sums().contacts > 0) {
        touched = true;
        dissipated += engine.pair_sums().dissipation * dt;
      } else if (touched) {
        break;
      }
    }
    ASSERT_TRUE(touched);
    double kinetic = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      const Vec3 v = s.particles.velocity(i);
      kinetic += 0.5 * s.mass * dot(v, v);
    }
    const double lost = s.mass - kinetic;  // it started with 2 x m / 2
    EXPECT_NEAR(dissipated, lost, 0.01 * lost) << "e = " << e;
  }
}

// Divided by the kinetic energy density 3 n T / 2, the dissipation rate is Haff's initial
// cooling rate -dT/dt / T = 2 / t0, with t0 and the Hansen-Goos g0 of the table (its
// units: sigma = m = T = 1).
TEST(DissipationTheory, IsHaffsCoolingRate) {
  const testing::ReferenceTable haff("haff.csv");
  const auto& phis = haff.column("phi");
  ASSERT_FALSE(phis.empty());
  for (std::size_t k = 0; k < phis.size(); ++k) {
    const double n = 6.0 * phis[k] / std::numbers::pi;
    const double e = haff.column("e")[k];
    const double rate = theory::collisional_dissipation_rate(n, 1.0, 1.0, 1.0, haff.column("g0_HG")[k], e);
    EXPECT_NEAR(rate / (1.5 * n), 2.0 / haff.column("t0")[k], 1e-5 * 2.0 / haff.column("t0")[k])
        << "phi = " << phis[k] << ", e = " << e;
  }
}

}  // namespace
}  // namespace enskog

// The pair loop's forces and virial on hand-built static configurations equal the
// analytic sums.
#include <gtest/gtest.h>

#include <cmath>

#include "../paper_contact_law.hpp"
#include "enskog/contact/normal_contact_law.hpp"
#include "enskog/measure/thermo_observer.hpp"
#include "enskog/neighbor/verlet_list.hpp"
#include "enskog/soft/pair_forces.hpp"

namespace enskog {
namespace {

using testing::paper_contact_law;

// Three spheres on a line across the periodic boundary, at rest: 0-1 overlap by 0.01,
// 1-2 have a gap of 0.05; and a fourth, far away.
System line_of_three(double length) {
  System s;
  s.particles.resize(4);
  s.box = Box(length);
  s.particles.set_position(0, {length - 0.995, 5.0, 5.0});
  s.particles.set_position(1, {0.995, 5.0, 5.0});  // distance 1.99 through the boundary
  s.particles.set_position(2, {0.995 + 2.05, 5.0, 5.0});
  s.particles.set_position(3, {6.0, 12.0, 12.0});
  return s;
}

TEST(Virial, StaticLineMatchesAnalyticSum) {
  for (const double a : {0.0, 3e-10}) {
    const NormalContactLaw law = paper_contact_law(a);
    System s = line_of_three(16.0);
    VerletList list(law.range(), 0.2);
    list.build(s);
    PairForces forces;
    const PairSums sums = forces.compute(s, list, law);
    const double fc01 = 7e4 * 0.01;  // at rest: no dashpot force
    const double fv01 = law.cohesion.force(-0.01);
    const double fv12 = law.cohesion.force(0.05);
    EXPECT_NEAR(sums.virial_contact, fc01 * 1.99, 1e-9);
    EXPECT_NEAR(sums.virial_cohesive, fv01 * 1.99 + fv12 * 2.05, 1e-12);
    EXPECT_EQ(sums.contacts, 1U);
    EXPECT_NEAR(sums.max_overlap, 0.01, 1e-12);
    EXPECT_NEAR(sums.potential, 0.5 * 7e4 * 1e-4 + law.cohesion.potential(-0.01) + law.cohesion.potential(0.05), 1e-9);
    // Newton's third law, and the force on each particle.
    double fsum = 0.0;
    for (std::size_t i = 0; i < 4; ++i) fsum += s.particles.fx[i];
    EXPECT_NEAR(fsum, 0.0, 1e-12);
    for (std::size_t k = 0; k < 4; ++k) {
      const auto id = s.particles.id[k];
      const double expect = id == 0 ? -(fc01 + fv01) : id == 1 ? (fc01 + fv01) - fv12 : id == 2 ? fv12 : 0.0;
      EXPECT_NEAR(s.particles.fx[k], expect, 1e-9) << "particle " << id;
    }
  }
}

TEST(Virial, DashpotEntersTheVirialOfApproachingPairs) {
  const NormalContactLaw law = paper_contact_law(0.0);
  System s = line_of_three(16.0);
  // Particle 0 moves towards 1 (through the boundary, +x) at 0.5.
  s.particles.vx[0] = 0.5;
  VerletList list(law.range(), 0.2);
  list.build(s);
  const PairSums sums = PairForces().compute(s, list, law);
  EXPECT_NEAR(sums.virial_contact, (7e4 * 0.01 + law.spring.damping * 0.5) * 1.99, 1e-9);
}

TEST(Virial, ThreadedPairLoopAgreesWithSerial) {
  System s;
  s.particles.resize(0);
  // An FCC lattice compressed so that nearest neighbours overlap by 0.001.
  const double a = (2.0 - 0.001) * std::sqrt(2.0);
  const int c = 6;
  s.box = Box(a * c);
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = 0; i < c; ++i)
    for (int j = 0; j < c; ++j)
      for (int k = 0; k < c; ++k)
        for (const auto& b : basis) {
          s.particles.x.push_back((i + b[0]) * a);
          s.particles.y.push_back((j + b[1]) * a);
          s.particles.z.push_back((k + b[2]) * a);
        }
  const std::size_t n = s.particles.x.size();
  for (auto* v : {&s.particles.vx, &s.particles.vy, &s.particles.vz, &s.particles.fx, &s.particles.fy, &s.particles.fz})
    v->assign(n, 0.0);
  s.particles.id.resize(n);
  const NormalContactLaw law = paper_contact_law(3e-12);
  VerletList list(law.range(), 0.2);
  list.build(s);
  System t = s;
  const PairSums serial = PairForces(1).compute(s, list, law);
  PairForces two(2);
  const PairSums threaded = two.compute(t, list, law);
  // The half list files every pair across a block edge, those through the periodic
  // boundary too, under the first block: its share of the rows is less than half.
  EXPECT_LT(two.block_begin(1), n / 2);
  EXPECT_GT(two.block_begin(1), n / 4);
  // 12 nearest neighbours each: 6 N contacts, virial 6 N K delta r.
  EXPECT_EQ(serial.contacts, 6 * n);
  EXPECT_NEAR(serial.virial_contact, 6.0 * n * 7e4 * 0.001 * 1.999, 1e-6);
  EXPECT_NEAR(threaded.virial_contact, serial.virial_contact, 1e-9 * serial.virial_contact);
  EXPECT_NEAR(threaded.virial_cohesive, serial.virial_cohesive, 1e-9 * std::abs(serial.virial_cohesive));
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(t.particles.fx[i], s.particles.fx[i], 1e-9);
}

}  // namespace
}  // namespace enskog

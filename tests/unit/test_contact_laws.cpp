// The contact laws against their closed forms (docs/theory.md, eqs 15-19).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "enskog/contact/hamaker.hpp"
#include "enskog/contact/normal_contact_law.hpp"
#include "enskog/contact/spring_dashpot.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/units.hpp"

namespace enskog {
namespace {

TEST(SpringDashpot, ElasticHasNoDampingAndHalfPeriodCollisionTime) {
  const double meff = units::mass / 2;
  const auto s = SpringDashpot::from_restitution(7e4, 1.0, meff);
  EXPECT_DOUBLE_EQ(s.damping, 0.0);
  EXPECT_NEAR(s.collision_time(meff), std::numbers::pi / std::sqrt(7e4 / meff), 1e-15);
}

TEST(SpringDashpot, DampingFollowsRestitution) {
  const double meff = units::mass / 2;
  for (const double e : {0.5, 0.8, 0.9}) {
    const auto s = SpringDashpot::from_restitution(7e4, e, meff);
    // For an underdamped oscillator e = exp(-eta t_c / (2 m_eff)).
    EXPECT_NEAR(std::exp(-s.damping * s.collision_time(meff) / (2 * meff)), e, 1e-12) << e;
  }
}

TEST(SpringDashpot, PaperCollisionTime) {
  // docs/theory.md, eq 15: K = 7e4 gives t_c ~= 0.0172 (about 170 steps of 1e-4).
  const double meff = units::mass / 2;
  EXPECT_NEAR(SpringDashpot::from_restitution(7e4, 0.9, meff).collision_time(meff), 0.0172, 5e-5);  // the quoted digits
}

TEST(SpringDashpot, ClampRemovesTensileForce) {
  const auto free = SpringDashpot{100.0, 10.0, false};
  const auto clamped = SpringDashpot{100.0, 10.0, true};
  EXPECT_LT(free.force(0.01, 1.0), 0.0);  // separating fast: dashpot pulls
  EXPECT_EQ(clamped.force(0.01, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(clamped.force(0.01, -1.0), free.force(0.01, -1.0));
}

TEST(Hamaker, ForceAndPotentialMatchEquations16To18) {
  const HamakerCohesion h{3e-10, 2.0, 8e-6, 0.2};
  for (const double z : {1e-5, 1e-4, 1e-3, 0.05}) {
    EXPECT_NEAR(h.force(z), -3e-10 * 2.0 / (12 * z * z), 1e-12 * std::abs(h.force(z))) << z;
    EXPECT_NEAR(h.potential(z), -3e-10 * 2.0 / (12 * z), 1e-12 * std::abs(h.potential(z))) << z;
  }
  // Saturated below Z0, overlapping pairs included (eq 17).
  const double f0 = -3e-10 * 2.0 / (12 * 8e-6 * 8e-6);
  for (const double z : {8e-6, 1e-6, 0.0, -0.003}) EXPECT_DOUBLE_EQ(h.force(z), f0) << z;
  // Potential continuous at Z0 and equal to U_min there (eqs 19-20).
  EXPECT_NEAR(h.potential(8e-6), -3e-10 * 2.0 / (12 * 8e-6), 1e-18);
  EXPECT_EQ(h.force(0.2), 0.0);
  EXPECT_EQ(h.potential(0.25), 0.0);
}

TEST(Hamaker, ForceIsMinusGradientOfPotentialOnBothSidesOfZ0) {
  const HamakerCohesion h{3e-10, 2.0, 8e-6, 0.2};
  for (const double z : {-1e-3, -1e-5, 2e-6, 6e-6, 1.2e-5, 4e-5, 1e-3, 0.01, 0.1}) {
    const double dz = 1e-4 * std::max(std::abs(z), 1e-6);
    const double numeric = -(h.potential(z + dz) - h.potential(z - dz)) / (2 * dz);
    EXPECT_NEAR(numeric, h.force(z), 1e-6 * std::abs(h.force(z))) << z;
  }
}

TEST(Hamaker, DerjaguinConventionIsHalfThePapersForceAndPotential) {
  // Eq 16 as printed, A d / (12 Z^2), against Derjaguin's A R / (12 Z^2) for equal spheres.
  const HamakerCohesion paper{3e-10, 2.0, 8e-6, 0.2, hamaker_length_factor("paper")};
  const HamakerCohesion derjaguin{3e-10, 2.0, 8e-6, 0.2, hamaker_length_factor("derjaguin")};
  for (const double z : {-1e-3, 0.0, 4e-6, 8e-6, 1e-4, 0.1}) {
    EXPECT_DOUBLE_EQ(derjaguin.force(z), 0.5 * paper.force(z)) << z;
    EXPECT_DOUBLE_EQ(derjaguin.potential(z), 0.5 * paper.potential(z)) << z;
  }
  // R = d / 2 in the numerator: A R / (12 Z^2) at Z = 1e-4.
  EXPECT_DOUBLE_EQ(derjaguin.force(1e-4), -3e-10 * 1.0 / (12.0 * 1e-8));
  EXPECT_THROW((void)hamaker_length_factor("hamaker1937"), Error);
  try {
    (void)hamaker_length_factor("hamaker1937");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("contact.hamaker_convention"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("derjaguin"), std::string::npos) << e.what();
  }
}

TEST(NormalContactLaw, RangeAndSplit) {
  NormalContactLaw law;
  law.spring = SpringDashpot{7e4, 0.0, false};
  law.cohesion = HamakerCohesion{0.0, 2.0, 8e-6, 0.2};
  EXPECT_DOUBLE_EQ(law.range(), 2.0);
  law.cohesion.hamaker = 3e-12;
  EXPECT_DOUBLE_EQ(law.range(), 2.2);
  const PairForce f = law.evaluate(1.99, [] { return 0.0; });
  EXPECT_NEAR(f.contact, 7e4 * 0.01, 1e-9);
  EXPECT_DOUBLE_EQ(f.cohesive, law.cohesion.force(-0.01));
  const PairForce apart = law.evaluate(2.1, [] { return 0.0; });
  EXPECT_EQ(apart.contact, 0.0);
  EXPECT_LT(apart.cohesive, 0.0);
}

}  // namespace
}  // namespace enskog

// The paper's contact law for tests: K = 7e4, e = 0.9, and Hamaker cohesion of constant
// A (0: none) with Z0 = 8e-6 and the outer range 0.2 (eqs 13-18).
#pragma once

#include "enskog/contact/normal_contact_law.hpp"
#include "enskog/core/units.hpp"

namespace enskog::testing {

inline NormalContactLaw paper_contact_law(double hamaker) {
  NormalContactLaw law;
  law.spring = SpringDashpot::from_restitution(7e4, 0.9, units::mass / 2);
  law.cohesion = HamakerCohesion{hamaker, 2.0, 8e-6, 0.2};
  return law;
}

}  // namespace enskog::testing

// The cohesive part of the virial, y3 (eq 28), of soft spheres with van der Waals
// cohesion (eqs 16-17) in a homogeneous gas, from the structure of eq 28 rather than a
// fit in phi (docs/theory.md, "The cohesive virial from contacts"):
//
//   y3 = (2 pi n / (3 T)) int r^3 F(r) g(r) dr,   F = -a / max(Z, Z0)^2 for Z = r - d < Z_max,
//
// with a = A L / 12 (L the convention's length, d for the paper's eq 16). Two parts:
// - pairs in contact (r < d) feel the saturated force F_s = a / Z0^2; without cohesion
//   there are omega t_c / 2 of them per particle (the collision frequency times the
//   contact duration, which for a linear spring equals the equilibrium count
//   2 pi n d^2 g0 sqrt(pi T / (2 K))), so they give -(omega t_c / 2) d F_s / (3 T);
// - the tail 0 < Z < Z_max, where g(r) is its contact value g0 over the short range that
//   matters (Z of order Z0): -(4 phi g0 a / T) (2 / Z0 - 1 / Z_max).
// With Enskog's omega = (24 phi g0 / d) sqrt(T / (pi m)) both carry 4 phi g0 a / T:
//
//   y3 = -(4 phi g0 a / (T Z0^2)) (l_c B + 2 Z0 - Z0^2 / Z_max),   l_c = t_c sqrt(T / (pi m)),
//
// l_c being the distance two particles approach at the mean normal speed during one
// contact. B is the Boltzmann factor by which cohesion raises the number of contacts: in
// an overlap delta a pair's energy is K delta^2 / 2 - F_s delta - 2 w T (w = a / (Z0 T),
// the paper's |U(Z0)| / kT), so the equilibrium count grows by
//
//   B = exp(2 w + s^2) erfc(-s),   s = F_s / sqrt(2 K T),
//
// s being the saturated force against the contact force at a thermal overlap. B = 1 + O(s)
// for weak cohesion; it neglects the change of g(r) beyond contact and holds only while
// the gas stays homogeneous (s well below 1: pairs do not bind). No coefficient is fitted;
// t_c and g0 are arguments, so any contact law's duration and any g0 closure can be used.
#pragma once

namespace enskog::theory {

struct CohesiveVirialInputs {
  double phi = 0.0;
  double g0 = 1.0;                      // contact value of the pair distribution
  double hamaker_length_over_12 = 0.0;  // a = A L / 12 (HamakerCohesion::ad12)
  double diameter = 2.0;
  double mass = 0.0;
  double temperature = 1.0;    // granular temperature T (energy, k_B = 1)
  double stiffness = 0.0;      // K of the contact spring
  double contact_time = 0.0;   // t_c of a binary contact
  double inner_cutoff = 8e-6;  // Z0
  double outer_range = 0.2;    // Z_max
};

// l_c = t_c sqrt(T / (pi m)).
double contact_approach_length(double contact_time, double temperature, double mass);

// s = (a / Z0^2) / sqrt(2 K T): the saturated vdW force against the thermal contact force.
double contact_cohesion_number(double hamaker_length_over_12, double inner_cutoff, double stiffness,
                               double temperature);

// B = exp(2 w + s^2) erfc(-s), w = a / (Z0 T).
double contact_binding_factor(double hamaker_length_over_12, double inner_cutoff, double stiffness, double temperature);

// y3 from contacts and the tail, as above (negative for a > 0).
double cohesive_virial_from_contacts(const CohesiveVirialInputs& in);

}  // namespace enskog::theory

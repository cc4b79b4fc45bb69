// The cohesive part of the virial, y3 (eq 28), of soft spheres with van der Waals
// cohesion (eqs 16-17) in a homogeneous gas, from the structure of eq 28 rather than a
// fit in phi (docs/cohesion.md):
//
//   y3 = (2 pi n / (3 T)) int r^3 F(r) g(r) dr,   F = -a / max(Z, Z0)^2 for Z = r - d < Z_max,
//
// with a = A L / 12 (L the convention's length, d for the paper's eq 16). Two parts:
// - pairs in contact (r < d) feel the saturated force F_s = a / Z0^2. Without cohesion
//   there are omega t_c / 2 of them per particle (the collision frequency times the
//   contact duration; for a linear spring this equals the equilibrium count
//   2 pi n d^2 g0 sqrt(pi T / (2 K))), giving -(omega t_c / 2) d F_s / (3 T);
// - the tail 0 < Z < Z_max, where g(r) is its contact value g0 over the short range that
//   matters (Z of order Z0): -(4 phi g0 a / T) (2 / Z0 - 1 / Z_max).
// With Enskog's omega = (24 phi g0 / d) sqrt(T / (pi m)) both carry 4 phi g0 a / T:
//
//   y3 = -(4 phi g0 a / (T Z0^2)) (l_c e^(2w) B + 2 Z0 - Z0^2 / Z_max),   l_c = t_c sqrt(T / (pi m)),
//
// l_c being the distance two particles approach at the mean normal speed during one
// contact, w = a / (Z0 T) (the paper's |U(Z0)| / kT) and e^(2w) the Boltzmann factor of
// the well's edge at contact. B counts how cohesion lengthens the contacts, by the
// contact cohesion number s = F_s / sqrt(2 K T) (the saturated force against the contact
// force at a thermal overlap):
// - binary collisions: under the constant pull F_s a collision at normal speed v lasts
//   (pi + 2 arctan(F_s / (sqrt(K m_eff) v))) / omega_c; averaged over the collision flux
//   that is B_binary = 2 - e^(s^2) erfc(s), from 1 (s = 0) to 2 (s >> 1);
// - bound pairs: in equilibrium the overlap's energy K delta^2 / 2 - F_s delta also holds
//   pairs of negative energy, which only a third particle can make or break; they add
//   B_bound = 2 (e^(s^2) - 1), so that B_binary + B_bound = e^(s^2) erfc(-s), the
//   Boltzmann count.
// A gas holds a fraction beta of the bound pairs that equilibrium would (0: none, 1: all):
// B = B_binary + beta B_bound.
//
// y3 is not what cohesion does to the pressure: inside the overlap the spring pushes
// back against the pull, and for an elastic binary contact their joint impulse is still
// 2 m_eff v (for a bound pair the mean net force is zero; in equilibrium
// int (K delta - F_s) e^(-(K delta^2/2 - F_s delta)/T) d delta = T whatever F_s). The
// contact part of y3 is cancelled by a larger spring virial; what remains is the hard-
// sphere collisional pressure with the contact value raised by e^(2w), and the tail:
//   y = 2 (1 + e) phi g0 e^(2w) + y3_tail,   y3_tail = -(4 phi g0 a / (T Z0^2)) (2 Z0 - Z0^2 / Z_max),
// less what bound pairs take from the pressure (a pair that moves as one), which this
// does not count. All this holds while the cohesion does not change g(r)
// beyond contact and the gas stays a homogeneous fluid; t_c and g0 are arguments, so any
// contact law's duration and any g0 closure can be used.
#pragma once

namespace enskog::theory {

struct CohesiveVirialInputs {
  double phi = 0.0;
  double g0 = 1.0;                      // contact value of the pair distribution
  double hamaker_length_over_12 = 0.0;  // a = A L / 12 (HamakerCohesion::ad12)
  double mass = 0.0;
  double temperature = 1.0;    // granular temperature T (energy, k_B = 1)
  double stiffness = 0.0;      // K of the contact spring
  double contact_time = 0.0;   // t_c of a binary contact
  double inner_cutoff = 8e-6;  // Z0
  double outer_range = 0.2;    // Z_max
};

// l_c = t_c sqrt(T / (pi m)).
double contact_approach_length(double contact_time, double temperature, double mass);

// s = (a / Z0^2) / sqrt(2 K T).
double contact_cohesion_number(double hamaker_length_over_12, double inner_cutoff, double stiffness,
                               double temperature);

// B_binary = 2 - e^(s^2) erfc(s) and B_bound = 2 (e^(s^2) - 1).
double binary_contact_factor(double s);
double bound_pair_factor(double s);

// The parts of y3: the binary collisions with the tail, the bound pairs at beta = 1
// (both negative for a > 0), and the tail alone (in binary too); edge = e^(2w).
struct CohesiveVirialParts {
  double binary = 0.0;
  double bound = 0.0;
  double tail = 0.0;
  double edge = 1.0;
};
CohesiveVirialParts cohesive_virial_parts(const CohesiveVirialInputs& in);

// y3 = binary + beta bound; beta = 1 is the equilibrium (Boltzmann) count.
double cohesive_virial_from_contacts(const CohesiveVirialInputs& in, double bound_fraction);

}  // namespace enskog::theory

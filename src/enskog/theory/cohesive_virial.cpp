#include "enskog/theory/cohesive_virial.hpp"

#include <cmath>
#include <numbers>

namespace enskog::theory {

double contact_approach_length(double contact_time, double temperature, double mass) {
  return contact_time * std::sqrt(temperature / (std::numbers::pi * mass));
}

double contact_cohesion_number(double hamaker_length_over_12, double inner_cutoff, double stiffness,
                               double temperature) {
  const double saturated_force = hamaker_length_over_12 / (inner_cutoff * inner_cutoff);
  return saturated_force / std::sqrt(2.0 * stiffness * temperature);
}

double binary_contact_factor(double s) {
  // e^(s^2) erfc(s) overflows beyond s ~ 26.6; its asymptotic series, to the fourth term,
  // is within 1e-12 of it there.
  if (s > 26.0) {
    const double inv2 = 1.0 / (2.0 * s * s);
    return 2.0 - (1.0 - inv2 * (1.0 - 3.0 * inv2 * (1.0 - 5.0 * inv2))) / (s * std::sqrt(std::numbers::pi));
  }
  return 2.0 - std::exp(s * s) * std::erfc(s);
}

double bound_pair_factor(double s) { return 2.0 * std::expm1(s * s); }

CohesiveVirialParts cohesive_virial_parts(const CohesiveVirialInputs& in) {
  const double z0 = in.inner_cutoff;
  const double a = in.hamaker_length_over_12;
  const double lc = contact_approach_length(in.contact_time, in.temperature, in.mass);
  const double s = contact_cohesion_number(a, z0, in.stiffness, in.temperature);
  const double edge = std::exp(2.0 * a / (z0 * in.temperature));  // e^(2w)
  const double prefactor = -(4.0 * in.phi * in.g0 * a / (in.temperature * z0 * z0));
  const double tail = 2.0 * z0 - z0 * z0 / in.outer_range;
  return {prefactor * (lc * edge * binary_contact_factor(s) + tail), prefactor * lc * edge * bound_pair_factor(s),
          prefactor * tail, edge};
}

double cohesive_virial_from_contacts(const CohesiveVirialInputs& in, double bound_fraction) {
  const CohesiveVirialParts parts = cohesive_virial_parts(in);
  return parts.binary + bound_fraction * parts.bound;
}

}  // namespace enskog::theory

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

double contact_binding_factor(double hamaker_length_over_12, double inner_cutoff, double stiffness,
                              double temperature) {
  const double s = contact_cohesion_number(hamaker_length_over_12, inner_cutoff, stiffness, temperature);
  const double w = hamaker_length_over_12 / (inner_cutoff * temperature);
  return std::exp(2.0 * w + s * s) * std::erfc(-s);
}

double cohesive_virial_from_contacts(const CohesiveVirialInputs& in) {
  const double z0 = in.inner_cutoff;
  const double lc = contact_approach_length(in.contact_time, in.temperature, in.mass);
  const double binding = contact_binding_factor(in.hamaker_length_over_12, z0, in.stiffness, in.temperature);
  const double tail = 2.0 * z0 - z0 * z0 / in.outer_range;
  return -(4.0 * in.phi * in.g0 * in.hamaker_length_over_12 / (in.temperature * z0 * z0)) * (lc * binding + tail);
}

}  // namespace enskog::theory

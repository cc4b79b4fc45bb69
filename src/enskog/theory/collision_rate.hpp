// Enskog's collision frequency of one sphere in a hard-sphere gas at granular temperature
// T (k_B = 1): omega = 4 n d^2 g0 sqrt(pi T / m) (Chapman & Cowling, ch. 16; the dilute
// rate times g0), and its inverse, the mean free time. g0 is an argument, so any closure
// of radial_distribution.hpp can be used.
#pragma once

#include <cmath>
#include <numbers>

namespace enskog::theory {

inline double enskog_collision_frequency(double number_density, double diameter, double mass, double temperature,
                                         double g0) {
  return 4.0 * number_density * diameter * diameter * g0 * std::sqrt(std::numbers::pi * temperature / mass);
}

inline double enskog_mean_free_time(double number_density, double diameter, double mass, double temperature,
                                    double g0) {
  return 1.0 / enskog_collision_frequency(number_density, diameter, mass, temperature, g0);
}

}  // namespace enskog::theory

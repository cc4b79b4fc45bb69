// The paper's reduced units (Ye et al. 2005, Table 1): particle radius 1, particle
// density 1, k_B = 1. Everything else in enskog is expressed in these units.
#pragma once

#include <numbers>

namespace enskog::units {

inline constexpr double radius = 1.0;
inline constexpr double diameter = 2.0 * radius;
inline constexpr double density = 1.0;
// m = 4/3 pi r^3 rho = 4.18879
inline constexpr double mass = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
inline constexpr double particle_volume = mass / density;
// FCC close packing pi / (3 sqrt 2)
inline constexpr double phi_close_packed = std::numbers::pi / (3.0 * std::numbers::sqrt2);

}  // namespace enskog::units

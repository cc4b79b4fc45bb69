// The hard-sphere FCC solid branch: Speedy's fit, J. Phys.: Condens. Matter 10, 4387
// (1998), Z = 3 / (1 - z) - a (z - b) / (z - c), z = phi / phi_cp, with a = 0.5921,
// b = 0.7072, c = 0.601 (reference/eos_solid_speedy.csv); valid from melting (0.545) to
// close packing.
#pragma once

#include <cmath>
#include <numbers>

namespace enskog::theory {

inline constexpr double fcc_close_packing = std::numbers::pi / (3.0 * std::numbers::sqrt2);  // 0.74048

inline double speedy_fcc_z(double phi) {
  const double z = phi / fcc_close_packing;
  return 3.0 / (1.0 - z) - 0.5921 * (z - 0.7072) / (z - 0.601);
}

}  // namespace enskog::theory

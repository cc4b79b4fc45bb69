// Van der Waals (Hamaker) cohesion between two equal spheres as a function of the
// surface distance Z = r - d (eqs 16-18). The force saturates below the inner cut-off
// Z0, also for overlapping pairs (eq 17), and is cut at an outer range Z_max that the
// paper does not give. The potential is the integral of the force, continuous at Z0
// (docs/theory.md, eq 19); the printed eq 19 is not consistent with eq 17. Eq 16 as the
// paper prints it, A d / (12 Z^2), is twice the Derjaguin force A R / (12 Z^2) of two
// equal spheres; the code follows the paper, whose quoted w and force ratio need it.
#pragma once

#include <algorithm>

namespace enskog {

struct HamakerCohesion {
  double hamaker = 0.0;        // A
  double diameter = 2.0;       // d
  double inner_cutoff = 8e-6;  // Z0
  double outer_range = 0.2;    // Z_max: no cohesion beyond r = d + Z_max

  [[nodiscard]] bool active() const { return hamaker > 0.0; }

  // Signed force along the line of centres, negative (attractive) for Z < Z_max.
  [[nodiscard]] double force(double surface_distance) const {
    if (surface_distance >= outer_range) return 0.0;
    const double z = std::max(surface_distance, inner_cutoff);
    return -hamaker * diameter / (12.0 * z * z);
  }

  // U(Z) = -A d / (12 Z) for Z > Z0, linear continuation below Z0 so that F = -dU/dr.
  // Not shifted at Z_max, where the jump A d / (12 Z_max) is negligible against U(Z0).
  [[nodiscard]] double potential(double surface_distance) const {
    if (surface_distance >= outer_range) return 0.0;
    const double z0 = inner_cutoff;
    const double ad12 = hamaker * diameter / 12.0;
    if (surface_distance > z0) return -ad12 / surface_distance;
    return -ad12 / z0 + ad12 / (z0 * z0) * (surface_distance - z0);
  }
};

}  // namespace enskog

// Van der Waals (Hamaker) cohesion between two equal spheres as a function of the
// surface distance Z = r - d (eqs 16-18). The force saturates below the inner cut-off
// Z0, also for overlapping pairs (eq 17), and is cut at an outer range Z_max that the
// paper does not give. The potential is the integral of the force, continuous at Z0
// (docs/theory.md, eq 19); the printed eq 19 is not consistent with eq 17. Eq 16 as the
// paper prints it, A d / (12 Z^2), is twice the Derjaguin force A R / (12 Z^2) of two
// equal spheres. The length in the numerator is the convention's (length_factor times d):
// "paper" (1, the default, whose quoted w and force ratio need it) or "derjaguin" (1/2).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace enskog {

struct HamakerCohesion {
  double hamaker = 0.0;        // A
  double diameter = 2.0;       // d
  double inner_cutoff = 8e-6;  // Z0
  double outer_range = 0.2;    // Z_max: no cohesion beyond r = d + Z_max
  double length_factor = 1.0;  // the convention: F = A (length_factor d) / (12 Z^2)

  [[nodiscard]] bool active() const { return hamaker > 0.0; }
  // A L / 12 with L = length_factor d: F = -ad12 / Z^2 above Z0, U(Z0) = -ad12 / Z0.
  // (A product, not a quotient: the pair loop evaluates it for every cohesive pair, and a
  // division there costs as much as the force itself.)
  [[nodiscard]] double ad12() const { return hamaker * length_factor * diameter * (1.0 / 12.0); }

  // Signed force along the line of centres, negative (attractive) for Z < Z_max.
  [[nodiscard]] double force(double surface_distance) const {
    if (surface_distance >= outer_range) return 0.0;
    const double z = std::max(surface_distance, inner_cutoff);
    return -ad12() / (z * z);
  }

  // U(Z) = -A d / (12 Z) for Z > Z0, linear continuation below Z0 so that F = -dU/dr.
  // Not shifted at Z_max, where the jump A d / (12 Z_max) is negligible against U(Z0).
  [[nodiscard]] double potential(double surface_distance) const {
    if (surface_distance >= outer_range) return 0.0;
    const double z0 = inner_cutoff;
    const double a = ad12();
    if (surface_distance > z0) return -a / surface_distance;
    return -a / z0 + a / (z0 * z0) * (surface_distance - z0);
  }
};

// The Hamaker conventions by name, and the length factor of one; throws enskog::Error
// naming contact.hamaker_convention and the allowed names.
const std::vector<std::string>& hamaker_convention_names();
double hamaker_length_factor(const std::string& convention);

}  // namespace enskog

#include "enskog/theory/structure_factor.hpp"

#include <cmath>
#include <numbers>

namespace enskog::theory {

double percus_yevick_structure_factor(double phi, double k_times_diameter) {
  const double u4 = std::pow(1.0 - phi, 4);
  const double l1 = (1.0 + 2.0 * phi) * (1.0 + 2.0 * phi) / u4;
  const double l2 = -(1.0 + 0.5 * phi) * (1.0 + 0.5 * phi) / u4;
  // n c(k) with d = 1: n = 6 phi / pi; c(k) = 4 pi int_0^1 c(x) x^2 j0(k x) dx, by
  // Simpson's rule (the integrand is smooth on [0, 1]).
  const double k = k_times_diameter;
  const auto integrand = [&](double x) {
    const double c = -l1 - 6.0 * phi * l2 * x - 0.5 * phi * l1 * x * x * x;
    const double j0 = k * x < 1e-8 ? 1.0 - (k * x) * (k * x) / 6.0 : std::sin(k * x) / (k * x);
    return c * x * x * j0;
  };
  constexpr int intervals = 2000;  // even
  double sum = integrand(0.0) + integrand(1.0);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * integrand(static_cast<double>(i) / intervals);
  const double ck = 4.0 * std::numbers::pi * sum / (3.0 * intervals);
  const double n = 6.0 * phi / std::numbers::pi;
  return 1.0 / (1.0 - n * ck);
}

}  // namespace enskog::theory

// The static structure factor of the hard-sphere fluid in the Percus-Yevick approximation
// (Wertheim 1963, Thiele 1963): S(k) = 1 / (1 - n c(k)), with the direct correlation
// function inside the core, r < d,
//   c(r) = -l1 - 6 phi l2 (r/d) - (phi l1 / 2) (r/d)^3,
//   l1 = (1 + 2 phi)^2 / (1 - phi)^4,  l2 = -(1 + phi/2)^2 / (1 - phi)^4,
// and c = 0 outside; c(k) = 4 pi int_0^d c(r) r^2 sin(k r) / (k r) dr. At k -> 0 it is
// the PY compressibility (1 - phi)^4 / (1 + 2 phi)^2. It is the reference for the long
// wavelength density fluctuations of a homogeneous gas (the cohesion study's test of
// homogeneity at the box's smallest wave vector).
#pragma once

namespace enskog::theory {

// S at wave number k d (dimensionless) and packing fraction phi.
double percus_yevick_structure_factor(double phi, double k_times_diameter);

}  // namespace enskog::theory

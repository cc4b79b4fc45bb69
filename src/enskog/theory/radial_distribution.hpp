// Radial distribution at contact g0(phi) for the closures of two-fluid models, each with
// its analytic derivative dg0/dphi, selected by name; and the hard-sphere equation of
// state of Hansen-Goos (J. Chem. Phys. 144, 164506 (2016)) as the accurate reference.
// Formulas: ../../../reference/provenance/compute.py and the paper's eqs 11-14.
#pragma once

#include <string>
#include <vector>

namespace enskog::theory {

struct G0 {
  double value;
  double derivative;  // d g0 / d phi
};

struct ClosureParameters {
  // phi_max of the closures that have one; <= 0 picks each closure's default:
  // Ma-Ahmadi 0.64356, Lun-Savage and Sinclair-Jackson 0.64, Savage and Ding-Gidaspow
  // 0.7405 (FCC close packing; the paper prints 0.7495, very likely a typo).
  double phi_max = 0.0;
  // Ma-Ahmadi's phi^2 coefficient: 4.5904 (the paper and the virial series) or 4.5094
  // (as MFiX codes it).
  bool ma_ahmadi_mfix_coefficient = false;
};

// g0 of the named closure ("carnahan_starling", "ma_ahmadi", "savage", "ding_gidaspow",
// "lun_savage", "sinclair_jackson", "torquato", "hansen_goos"); throws enskog::Error for
// an unknown name or a phi outside (0, phi_max).
G0 contact_value(const std::string& closure, double phi, const ClosureParameters& parameters = {});
std::vector<std::string> closure_names();

// Carnahan-Starling g0 = (1 - phi/2) / (1 - phi)^3 (eq 11), the one home of the form the
// runs use (the driver's first amplitude, the Enskog mean free time, sweep estimates).
double carnahan_starling_g0(double phi);
// Hansen-Goos compressibility factor Z = p V / (N k T) of the hard-sphere fluid.
double hansen_goos_z(double phi);
// Excess compressibility of Carnahan-Starling (eq 29), y = (4 phi - 2 phi^2) / (1 - phi)^3.
double carnahan_starling_y(double phi);
// Kinetic theory: y1 = 4 phi g0 (eqs 3-4, elastic) and y2 = 2 (1 + e) phi g0 (eqs 7-8, 30).
inline double enskog_y(double phi, double g0) { return 4.0 * phi * g0; }
inline double inelastic_y(double phi, double g0, double restitution) { return 2.0 * (1.0 + restitution) * phi * g0; }
// Their ratio y2 / y1 = (1 + e) / 2, whatever phi and g0 (eq 30 against eq 4).
inline double inelastic_y_ratio(double restitution) { return 0.5 * (1.0 + restitution); }

}  // namespace enskog::theory

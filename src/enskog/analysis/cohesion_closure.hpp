// The cohesion closure a two-fluid code can use: y3 of eq 28 from contacts
// (theory/cohesive_virial.hpp: the binary collisions with the tail, and the bound pairs),
// with a correction in phi to the first and the fraction beta of the second fitted to
// measured y3,
//
//   y3 = y3_binary(phi, g0_CS(phi), A, T, K, e, Z0) sum_k c_k phi^k + beta y3_bound(...),
//
// and the solids pressure with it, p_s = n T (1 + 2 (1 + e) phi g0 e^(2w) + P(phi) y3_tail):
// not eq 30 plus y3, since the spring cancels y3's contact part (theory/cohesive_virial.hpp). The
// closure is dimensionally consistent: in reduced units (d = 2, rho_p = 1) or in SI
// (d in m, rho_p in kg/m^3, A in J, K in N/m, Z0 and the range in m, T = m Theta in J).
// t_c is the spring-dashpot contact's duration (contact/spring_dashpot.hpp) at the
// reduced mass m / 2. closure.json holds it as JSON (to_json / cohesion_closure_from_json),
// which `enskog export closure` turns into code.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "enskog/analysis/linear_fit.hpp"
#include "enskog/theory/cohesive_virial.hpp"

namespace enskog::analysis {

// The name of the form in closure.json, which the exporters recognise.
inline constexpr const char* kContactClosureForm = "contacts_times_phi_polynomial";

struct CohesionMaterial {
  double diameter = 2.0;        // d (reduced: 2, the radius is the length unit)
  double density = 1.0;         // rho_p, so m = rho_p pi d^3 / 6
  double cohesion_range = 0.2;  // Z_max
  double length_factor = 1.0;   // the Hamaker convention: F = A (length_factor d) / (12 Z^2)
  [[nodiscard]] double mass() const;
};

struct CohesionClosure {
  CohesionMaterial material;
  std::vector<double> coefficients{1.0};  // c_k of sum_k c_k phi^k, k = 0, 1, ...
  double bound_fraction = 1.0;            // beta
  double bound_fraction_error = 0.0;
  LinearFit fit;                        // errors, covariance, chi^2 of the fitted c_k
  double phi_min = 0.0, phi_max = 0.0;  // where it was fitted
  double w_max = 0.0;                   // the largest w = a / (Z0 T) fitted (a = A L / 12)
  double s_max = 0.0;                   // the largest s = a / (Z0^2 sqrt(2 K T)) fitted

  // y3 at phi for temperature T (energy), stiffness K, restitution e, inner cut-off Z0.
  [[nodiscard]] double y3(double phi, double hamaker, double temperature, double stiffness, double z0,
                          double restitution = 1.0) const;
  // p_s = n T (1 + 2 (1 + e) phi g0 e^(2w) + P(phi) y3_tail), n = phi / (pi d^3 / 6).
  [[nodiscard]] double solids_pressure(double phi, double temperature, double restitution, double hamaker,
                                       double stiffness, double z0) const;
};

// The parts of theory/cohesive_virial.hpp with g0 of Carnahan-Starling and t_c of the
// spring-dashpot contact, and y3 = binary + beta bound with no fitted correction.
theory::CohesiveVirialParts contact_model_parts(const CohesionMaterial& material, double phi, double hamaker,
                                                double temperature, double stiffness, double z0, double restitution);
double contact_model_y3(const CohesionMaterial& material, double phi, double hamaker, double temperature,
                        double stiffness, double z0, double restitution, double bound_fraction);

// One measured point of y3 and the conditions it was measured at.
struct CohesionPoint {
  double phi = 0.0, hamaker = 0.0, temperature = 1.0, stiffness = 0.0, restitution = 1.0, z0 = 8e-6;
  double y3 = 0.0, y3_err = 0.0;
};

// Fits c_0 ... c_degree and beta to the points (weights 1 / y3_err^2); beta is left at 0
// when no point has bound pairs to speak of (every y3_bound below 1e-3 of its y3_binary).
// Throws enskog::Error (key "closure.degree") for a negative degree or too few points.
CohesionClosure fit_cohesion_closure(std::span<const CohesionPoint> points, int degree,
                                     const CohesionMaterial& material);

// The closure.json entry: form, formula, coefficients and their errors, reduced chi^2,
// the material and the fitted ranges. cohesion_closure_from_json reads one back and throws
// enskog::Error naming the missing or malformed key.
[[nodiscard]] nlohmann::json to_json(const CohesionClosure& closure);
CohesionClosure cohesion_closure_from_json(const nlohmann::json& entry);

// The human form of the formula, for reports and generated code.
std::string cohesion_closure_formula();

}  // namespace enskog::analysis

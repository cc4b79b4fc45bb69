#include "enskog/analysis/cohesion_closure.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "enskog/contact/spring_dashpot.hpp"
#include "enskog/core/error.hpp"
#include "enskog/theory/cohesive_virial.hpp"
#include "enskog/theory/radial_distribution.hpp"
#include "enskog/theory/transport.hpp"

namespace enskog::analysis {

double CohesionMaterial::mass() const { return density * std::numbers::pi * diameter * diameter * diameter / 6.0; }

theory::CohesiveVirialParts contact_model_parts(const CohesionMaterial& material, double phi, double hamaker,
                                                double temperature, double stiffness, double z0, double restitution) {
  const double m = material.mass();
  const double reduced_mass = 0.5 * m;
  theory::CohesiveVirialInputs in;
  in.phi = phi;
  in.g0 = theory::carnahan_starling_g0(phi);
  in.hamaker_length_over_12 = hamaker * material.length_factor * material.diameter / 12.0;
  in.mass = m;
  in.temperature = temperature;
  in.stiffness = stiffness;
  in.contact_time = SpringDashpot::from_restitution(stiffness, restitution, reduced_mass).collision_time(reduced_mass);
  in.inner_cutoff = z0;
  in.outer_range = material.cohesion_range;
  return theory::cohesive_virial_parts(in);
}

double contact_model_y3(const CohesionMaterial& material, double phi, double hamaker, double temperature,
                        double stiffness, double z0, double restitution, double bound_fraction) {
  const auto parts = contact_model_parts(material, phi, hamaker, temperature, stiffness, z0, restitution);
  return parts.binary + bound_fraction * parts.bound;
}

namespace {

double correction(std::span<const double> c, double phi) {
  double sum = 0.0;
  for (std::size_t k = c.size(); k-- > 0;) sum = sum * phi + c[k];  // Horner
  return sum;
}

}  // namespace

double CohesionClosure::y3(double phi, double hamaker, double temperature, double stiffness, double z0,
                           double restitution) const {
  const auto parts = contact_model_parts(material, phi, hamaker, temperature, stiffness, z0, restitution);
  return parts.binary * correction(coefficients, phi) + bound_fraction * parts.bound;
}

double CohesionClosure::solids_pressure(double phi, double temperature, double restitution, double hamaker,
                                        double stiffness, double z0) const {
  // Not eq 30 plus y3: the spring cancels the contact part of y3 (theory/cohesive_virial.hpp).
  const double d = material.diameter;
  const double n = theory::number_density(phi, d);
  const auto parts = contact_model_parts(material, phi, hamaker, temperature, stiffness, z0, restitution);
  const double y_collisions = theory::inelastic_y(phi, theory::carnahan_starling_g0(phi), restitution) * parts.edge;
  return n * temperature * (1.0 + y_collisions + parts.tail * correction(coefficients, phi));
}

CohesionClosure fit_cohesion_closure(std::span<const CohesionPoint> points, int degree,
                                     const CohesionMaterial& material) {
  if (degree < 0 || static_cast<std::size_t>(degree) + 1 > points.size())
    throw Error("closure.degree", std::to_string(degree),
                fmt::format("must be in [0, {}] (the points less one)", static_cast<int>(points.size()) - 1));
  std::vector<theory::CohesiveVirialParts> parts;
  bool bound_matters = false;
  for (const CohesionPoint& p : points) {
    parts.push_back(contact_model_parts(material, p.phi, p.hamaker, p.temperature, p.stiffness, p.z0, p.restitution));
    bound_matters = bound_matters || std::abs(parts.back().bound) > 1e-3 * std::abs(parts.back().binary);
  }
  std::vector<std::vector<double>> design;
  std::vector<double> y, sigma;
  CohesionClosure closure;
  closure.material = material;
  closure.phi_min = points.front().phi;
  closure.phi_max = points.front().phi;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CohesionPoint& p = points[i];
    std::vector<double> row;
    for (int k = 0; k <= degree; ++k) row.push_back(parts[i].binary * std::pow(p.phi, k));
    if (bound_matters) row.push_back(parts[i].bound);
    design.push_back(std::move(row));
    y.push_back(p.y3);
    sigma.push_back(p.y3_err);
    closure.phi_min = std::min(closure.phi_min, p.phi);
    closure.phi_max = std::max(closure.phi_max, p.phi);
    const double a = p.hamaker * material.length_factor * material.diameter / 12.0;
    closure.w_max = std::max(closure.w_max, a / (p.z0 * p.temperature));
    closure.s_max = std::max(closure.s_max, theory::contact_cohesion_number(a, p.z0, p.stiffness, p.temperature));
  }
  closure.fit = fit_linear(design, y, sigma, "closure.points");
  closure.coefficients.assign(closure.fit.coefficients.begin(), closure.fit.coefficients.begin() + degree + 1);
  // Not fitted where no point has bound pairs: the equilibrium count.
  closure.bound_fraction = bound_matters ? closure.fit.coefficients.back() : 1.0;
  closure.bound_fraction_error = bound_matters ? closure.fit.standard_errors.back() : 0.0;
  return closure;
}

std::string cohesion_closure_formula() {
  return "y3 = P(phi) Y (l_c e^(2w) (2 - e^(s^2) erfc(s)) + 2 Z0 - Z0^2 / Z_max) + beta Y l_c e^(2w) 2 (e^(s^2) - 1), "
         "Y = -4 phi g0 a / (T Z0^2), P(phi) = sum_k c_k phi^k, l_c = t_c sqrt(T / (pi m)), w = a / (Z0 T), "
         "s = a / (Z0^2 sqrt(2 K T)), "
         "a = A L / 12 with L = d (paper) or d / 2 (derjaguin), g0 = (1 - phi/2) / (1 - phi)^3, "
         "t_c = pi / sqrt(K / m_eff - eta^2 / (4 m_eff^2)), m_eff = m / 2, "
         "eta = 2 sqrt(m_eff K) (-ln e) / sqrt(pi^2 + ln^2 e), m = rho_p pi d^3 / 6";
}

nlohmann::json to_json(const CohesionClosure& closure) {
  nlohmann::json j = to_json(closure.fit);
  j["name"] = kContactClosureForm;
  j["form"] = cohesion_closure_formula();
  j["coefficients"] = closure.coefficients;
  j["bound_pair_fraction"] = closure.bound_fraction;
  j["bound_pair_fraction_error"] = closure.bound_fraction_error;
  j["bound_pair_fraction_fitted"] = closure.bound_fraction_error > 0.0;
  j["material"] = {{"diameter", closure.material.diameter},
                   {"density", closure.material.density},
                   {"cohesion_range", closure.material.cohesion_range},
                   {"length_factor", closure.material.length_factor}};
  j["g0"] = "carnahan_starling";
  j["validity"] = {{"phi", {closure.phi_min, closure.phi_max}}, {"w_max", closure.w_max}, {"s_max", closure.s_max}};
  return j;
}

namespace {

double number_at(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key) || !j.at(key).is_number())
    throw Error(path + key, j.contains(key) ? j.at(key).dump() : "missing", "must be a number");
  return j.at(key).get<double>();
}

}  // namespace

CohesionClosure cohesion_closure_from_json(const nlohmann::json& entry) {
  const nlohmann::json* name = entry.is_object() && entry.contains("name") ? &entry.at("name") : nullptr;
  if (name == nullptr || !name->is_string() || name->get<std::string>() != kContactClosureForm)
    throw Error("closure.name", name != nullptr ? name->dump() : (entry.is_object() ? "missing" : entry.dump()),
                fmt::format("must be \"{}\"", kContactClosureForm));
  if (!entry.contains("coefficients") || !entry.at("coefficients").is_array() || entry.at("coefficients").empty())
    throw Error("closure.coefficients", entry.contains("coefficients") ? entry.at("coefficients").dump() : "missing",
                "must be a non-empty array of numbers");
  CohesionClosure closure;
  closure.coefficients.clear();
  for (const auto& c : entry.at("coefficients")) {
    if (!c.is_number()) throw Error("closure.coefficients", c.dump(), "must be a number");
    closure.coefficients.push_back(c.get<double>());
  }
  closure.bound_fraction = number_at(entry, "bound_pair_fraction", "closure.");
  if (!entry.contains("material")) throw Error("closure.material", "missing", "must be an object");
  const nlohmann::json& m = entry.at("material");
  closure.material.diameter = number_at(m, "diameter", "closure.material.");
  closure.material.density = number_at(m, "density", "closure.material.");
  closure.material.cohesion_range = number_at(m, "cohesion_range", "closure.material.");
  closure.material.length_factor = number_at(m, "length_factor", "closure.material.");
  if (entry.contains("reduced_chi_squared") && entry.at("reduced_chi_squared").is_number())
    closure.fit.reduced_chi_squared = entry.at("reduced_chi_squared").get<double>();
  if (entry.contains("validity")) {
    const auto& v = entry.at("validity");
    if (v.contains("phi")) {
      const auto& phi = v.at("phi");
      if (!phi.is_array() || phi.size() != 2 || !phi[0].is_number() || !phi[1].is_number())
        throw Error("closure.validity.phi", phi.dump(), "must be two numbers, [phi_min, phi_max]");
      closure.phi_min = phi[0].get<double>();
      closure.phi_max = phi[1].get<double>();
    }
    if (v.contains("w_max") && v.at("w_max").is_number()) closure.w_max = v.at("w_max").get<double>();
    if (v.contains("s_max") && v.at("s_max").is_number()) closure.s_max = v.at("s_max").get<double>();
  }
  return closure;
}

}  // namespace enskog::analysis

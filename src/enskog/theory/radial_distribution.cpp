#include "enskog/theory/radial_distribution.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>

#include "enskog/core/error.hpp"
#include "enskog/core/names.hpp"

namespace enskog::theory {

namespace {

using Closure = std::function<G0(double phi, const ClosureParameters&)>;

double phi_max_or(const ClosureParameters& p, double fallback) { return p.phi_max > 0.0 ? p.phi_max : fallback; }

void require_below(double phi, double phi_max, const char* closure) {
  if (!(phi > 0.0 && phi < phi_max)) {
    throw Error("phi", fmt::format("{}", phi), fmt::format("must be in (0, {}) for the {} closure", phi_max, closure));
  }
}

G0 carnahan_starling(double phi) {
  const double u = 1.0 - phi;
  return {carnahan_starling_g0(phi), (2.5 - phi) / (u * u * u * u)};
}

// k / (1 - (phi / phi_max)^(1/3)): Savage (k = 1), Ding-Gidaspow (k = 3/5), Sinclair-Jackson.
G0 cube_root_form(double phi, double phi_max, double k) {
  const double s = std::cbrt(phi / phi_max);
  const double d = 1.0 - s;
  return {k / d, k * s / (3.0 * phi * d * d)};
}

Closure cube_root_closure(const char* name, double default_phi_max, double k) {
  return [=](double phi, const ClosureParameters& p) {
    const double pm = phi_max_or(p, default_phi_max);
    require_below(phi, pm, name);
    return cube_root_form(phi, pm, k);
  };
}

constexpr double hg_a = 8.0;
constexpr std::array<double, 8> hg_b = {9.0, -19.0, 47.0 / 3.0, -2.635232, -1.265575, 0.041212, 0.248245, -0.096495};

double hansen_goos_z_derivative(double phi) {
  const double u = 1.0 - phi;
  double poly = 0.0;
  double poly_prime = 0.0;
  for (std::size_t i = 0; i < hg_b.size(); ++i) {
    poly += hg_b[i] * std::pow(phi, static_cast<double>(i));
    if (i > 0) poly_prime += static_cast<double>(i) * hg_b[i] * std::pow(phi, static_cast<double>(i) - 1.0);
  }
  const double log_term = hg_a * (-1.0 / (u * phi) - std::log1p(-phi) / (phi * phi));
  return log_term + poly_prime / (u * u * u) + 3.0 * poly / (u * u * u * u);
}

const std::map<std::string, Closure>& registry() {
  static const std::map<std::string, Closure> closures = {
      {"carnahan_starling",
       [](double phi, const ClosureParameters&) {
         require_below(phi, 1.0, "carnahan_starling");
         return carnahan_starling(phi);
       }},
      {"ma_ahmadi",
       [](double phi, const ClosureParameters& p) {
         const double pm = phi_max_or(p, 0.64356);
         require_below(phi, pm, "ma_ahmadi");
         constexpr double exponent = 0.67802;
         const double c2 = p.ma_ahmadi_mfix_coefficient ? 4.5094 : 4.5904;
         const double num = 1.0 + 2.5 * phi + c2 * phi * phi + 4.515439 * phi * phi * phi;
         const double num_prime = 2.5 + 2.0 * c2 * phi + 3.0 * 4.515439 * phi * phi;
         const double den = 1.0 - std::pow(phi / pm, 3);
         const double value = num / std::pow(den, exponent);
         const double derivative = num_prime / std::pow(den, exponent) +
                                   3.0 * exponent * phi * phi * num / (pm * pm * pm * std::pow(den, exponent + 1.0));
         return G0{value, derivative};
       }},
      {"savage", cube_root_closure("savage", 0.7405, 1.0)},
      {"ding_gidaspow", cube_root_closure("ding_gidaspow", 0.7405, 0.6)},
      {"sinclair_jackson", cube_root_closure("sinclair_jackson", 0.64, 1.0)},
      {"lun_savage",
       [](double phi, const ClosureParameters& p) {
         const double pm = phi_max_or(p, 0.64);
         require_below(phi, pm, "lun_savage");
         const double base = 1.0 - phi / pm;
         return G0{std::pow(base, -2.5 * pm), 2.5 * std::pow(base, -2.5 * pm - 1.0)};
       }},
      {"torquato",
       [](double phi, const ClosureParameters& p) {
         // Torquato (1995): Carnahan-Starling up to freezing, then diverging at random
         // close packing.
         constexpr double freezing = 0.49;
         const double close_packing = phi_max_or(p, 0.64);
         require_below(phi, close_packing, "torquato");
         if (phi <= freezing) return carnahan_starling(phi);
         const double g_f = carnahan_starling(freezing).value * (close_packing - freezing);
         const double gap = close_packing - phi;
         return G0{g_f / gap, g_f / (gap * gap)};
       }},
      {"hansen_goos",
       [](double phi, const ClosureParameters&) {
         require_below(phi, 1.0, "hansen_goos");
         // The contact value consistent with the equation of state: (Z - 1) / (4 phi).
         const double z = hansen_goos_z(phi);
         return G0{(z - 1.0) / (4.0 * phi), (hansen_goos_z_derivative(phi) * phi - (z - 1.0)) / (4.0 * phi * phi)};
       }},
  };
  return closures;
}

}  // namespace

double carnahan_starling_g0(double phi) { return (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3); }

std::vector<std::string> closure_names() { return names_of(registry()); }

G0 contact_value(const std::string& closure, double phi, const ClosureParameters& parameters) {
  const auto it = registry().find(closure);
  if (it == registry().end()) {
    throw Error("closure", "\"" + closure + "\"", "must be one of " + quoted_list(closure_names()));
  }
  return it->second(phi, parameters);
}

double hansen_goos_z(double phi) {
  const double u = 1.0 - phi;
  double poly = 0.0;
  for (std::size_t i = 0; i < hg_b.size(); ++i) poly += hg_b[i] * std::pow(phi, static_cast<double>(i));
  return hg_a * std::log1p(-phi) / phi + poly / (u * u * u);  // log1p: exact as phi -> 0
}

double carnahan_starling_y(double phi) {
  const double u = 1.0 - phi;
  return (4.0 * phi - 2.0 * phi * phi) / (u * u * u);
}

}  // namespace enskog::theory

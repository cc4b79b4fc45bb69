// The C header and the Python module of `enskog export closure`, and the placeholder
// filling that all templates share.
#include <fmt/format.h>

#include "enskog/core/version.hpp"
#include "enskog/export/closure_templates.hpp"

namespace enskog {

std::string fill_closure_template(std::string text, const ClosureTemplateValues& v, const std::string& separator,
                                  const std::string& suffix) {
  // A real literal in every language: 2 -> 2.0 (Fortran would read 2_dp as an integer).
  const auto real = [&suffix](std::string x) {
    if (x.find_first_of(".eEn") == std::string::npos) x += ".0";
    return x + suffix;
  };
  std::string coefs;
  for (std::size_t k = 0; k < v.coefficients.size(); ++k)
    coefs += (k ? separator : std::string()) + real(v.coefficients[k]);
  const std::vector<std::pair<std::string, std::string>> values = {
      {"@SOURCE@", v.source},
      {"@FORMULA@", v.formula},
      {"@VALIDITY@", v.validity},
      {"@NCOEF@", std::to_string(v.coefficients.size())},
      {"@COEFS@", coefs},
      {"@D@", real(v.diameter)},
      {"@RHO@", real(v.density)},
      {"@RANGE@", real(v.cohesion_range)},
      {"@LF@", real(v.length_factor)},
      {"@BETA@", real(v.bound_fraction)},
      {"@VERSION@", std::string(version) + " (" + git_version + ")"}};
  for (const auto& [key, value] : values) {
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
      text.replace(at, key.size(), value);
  }
  return text;
}

namespace {

constexpr const char* kCHeader = R"(/* enskog_closure.h: the cohesion closure of enskog @VERSION@, from @SOURCE@.
 *
 *   @FORMULA@
 *
 * and the solids pressure p_s = n T (1 + 2 (1 + e) phi g0 e^(2w) + P(phi) y3_tail), n = phi / (pi d^3 / 6):
 * not eq 30 plus y3, since the spring cancels y3's contact part; y3_tail = Y (2 Z0 - Z0^2 / Z_max).
 * @VALIDITY@.
 * Units: any consistent set. The functions without suffix use the material the closure
 * was fitted with (enskog's reduced units: d = 2, rho_p = 1); the _material ones take d,
 * rho_p and the vdW range, e.g. in SI (T = m Theta in J, A in J, K in N/m, lengths in m).
 * Generated code: regenerate with `enskog export closure ... --format c`, do not edit. */
#ifndef ENSKOG_CLOSURE_H
#define ENSKOG_CLOSURE_H

#include <math.h>

#define ENSKOG_CLOSURE_NCOEF @NCOEF@
static const double enskog_closure_coefficients[ENSKOG_CLOSURE_NCOEF] = {@COEFS@};
static const double enskog_closure_bound_fraction = @BETA@;
static const double enskog_closure_diameter = @D@;
static const double enskog_closure_density = @RHO@;
static const double enskog_closure_cohesion_range = @RANGE@;
static const double enskog_closure_length_factor = @LF@;
static const double enskog_closure_pi = 3.14159265358979323846;

/* Carnahan-Starling contact value. */
static inline double enskog_closure_g0(double phi) {
  const double u = 1.0 - phi;
  return (1.0 - 0.5 * phi) / (u * u * u);
}

/* 2 - e^(s^2) erfc(s), with the asymptotic series where e^(s^2) would overflow. */
static inline double enskog_closure_binary_factor(double s) {
  if (s > 26.0) {
    const double inv2 = 1.0 / (2.0 * s * s);
    return 2.0 - (1.0 - inv2 * (1.0 - 3.0 * inv2 * (1.0 - 5.0 * inv2))) / (s * sqrt(enskog_closure_pi));
  }
  return 2.0 - exp(s * s) * erfc(s);
}

/* Duration of a binary spring-dashpot contact of reduced mass m / 2. */
static inline double enskog_closure_contact_time(double stiffness, double restitution, double mass) {
  const double pi = enskog_closure_pi;
  const double m_eff = 0.5 * mass;
  const double le = log(restitution);
  const double eta = 2.0 * sqrt(m_eff * stiffness) * (-le) / sqrt(pi * pi + le * le);
  return pi / sqrt(stiffness / m_eff - eta * eta / (4.0 * m_eff * m_eff));
}

static inline double enskog_closure_y3_material(double phi, double hamaker, double temperature, double stiffness,
                                                double z0, double restitution, double diameter, double density,
                                                double cohesion_range) {
  const double pi = enskog_closure_pi;
  const double mass = density * pi * diameter * diameter * diameter / 6.0;
  const double a = hamaker * enskog_closure_length_factor * diameter / 12.0;
  const double w = a / (z0 * temperature);
  const double s = (a / (z0 * z0)) / sqrt(2.0 * stiffness * temperature);
  const double edge = exp(2.0 * w);
  const double binary = enskog_closure_binary_factor(s);
  const double bound = 2.0 * expm1(s * s);
  const double lc = enskog_closure_contact_time(stiffness, restitution, mass) * sqrt(temperature / (pi * mass));
  const double tail = 2.0 * z0 - z0 * z0 / cohesion_range;
  const double prefactor = -(4.0 * phi * enskog_closure_g0(phi) * a / (temperature * z0 * z0));
  double correction = 0.0;
  for (int k = ENSKOG_CLOSURE_NCOEF - 1; k >= 0; --k) correction = correction * phi + enskog_closure_coefficients[k];
  return prefactor * (lc * edge * binary + tail) * correction +
         enskog_closure_bound_fraction * prefactor * lc * edge * bound;
}

static inline double enskog_closure_y3(double phi, double hamaker, double temperature, double stiffness, double z0,
                                       double restitution) {
  return enskog_closure_y3_material(phi, hamaker, temperature, stiffness, z0, restitution, enskog_closure_diameter,
                                    enskog_closure_density, enskog_closure_cohesion_range);
}

static inline double enskog_closure_solids_pressure_material(double phi, double temperature, double restitution,
                                                             double hamaker, double stiffness, double z0,
                                                             double diameter, double density,
                                                             double cohesion_range) {
  const double n = phi / (enskog_closure_pi * diameter * diameter * diameter / 6.0);
  const double a = hamaker * enskog_closure_length_factor * diameter / 12.0;
  const double edge = exp(2.0 * a / (z0 * temperature));
  const double y_collisions = 2.0 * (1.0 + restitution) * phi * enskog_closure_g0(phi) * edge;
  const double tail = -(4.0 * phi * enskog_closure_g0(phi) * a / (temperature * z0 * z0)) *
                      (2.0 * z0 - z0 * z0 / cohesion_range);
  double correction = 0.0;
  for (int k = ENSKOG_CLOSURE_NCOEF - 1; k >= 0; --k) correction = correction * phi + enskog_closure_coefficients[k];
  (void)stiffness;
  (void)density;
  return n * temperature * (1.0 + y_collisions + tail * correction);
}

static inline double enskog_closure_solids_pressure(double phi, double temperature, double restitution,
                                                    double hamaker, double stiffness, double z0) {
  return enskog_closure_solids_pressure_material(phi, temperature, restitution, hamaker, stiffness, z0,
                                                 enskog_closure_diameter, enskog_closure_density,
                                                 enskog_closure_cohesion_range);
}

#endif /* ENSKOG_CLOSURE_H */
)";

constexpr const char* kPythonModule = R"LIT("""The cohesion closure of enskog @VERSION@, from @SOURCE@.

    @FORMULA@

and the solids pressure p_s = n T (1 + 2 (1 + e) phi g0 e^(2w) + P(phi) y3_tail), n = phi / (pi d^3 / 6):
not eq 30 plus y3, since the spring cancels y3's contact part; y3_tail = Y (2 Z0 - Z0^2 / Z_max).
@VALIDITY@.

In the paper's reduced units by default (radius 1, particle density 1, vdW range 0.1 d,
temperature T as an energy); pass diameter, density and cohesion_range for another
consistent set (SI: T = m Theta in J, A in J, K in N/m, lengths in m). phi may be a
numpy array; the other arguments are numbers. Generated code: regenerate with
`enskog export closure ... --format python`, do not edit.
"""

import math

COEFFICIENTS = (@COEFS@,)
BOUND_PAIR_FRACTION = @BETA@
DIAMETER = @D@
DENSITY = @RHO@
COHESION_RANGE = @RANGE@
LENGTH_FACTOR = @LF@


def g0(phi):
    """Carnahan-Starling contact value."""
    u = 1.0 - phi
    return (1.0 - 0.5 * phi) / (u * u * u)


def binary_factor(s):
    """2 - e^(s^2) erfc(s), with the asymptotic series where e^(s^2) would overflow."""
    if s > 26.0:
        inv2 = 1.0 / (2.0 * s * s)
        return 2.0 - (1.0 - inv2 * (1.0 - 3.0 * inv2 * (1.0 - 5.0 * inv2))) / (s * math.sqrt(math.pi))
    return 2.0 - math.exp(s * s) * math.erfc(s)


def contact_time(stiffness, restitution, mass):
    """Duration of a binary spring-dashpot contact of reduced mass m / 2."""
    m_eff = 0.5 * mass
    le = math.log(restitution)
    eta = 2.0 * math.sqrt(m_eff * stiffness) * (-le) / math.sqrt(math.pi * math.pi + le * le)
    return math.pi / math.sqrt(stiffness / m_eff - eta * eta / (4.0 * m_eff * m_eff))


def y3(phi, hamaker, temperature, stiffness, z0=8e-6, restitution=1.0, diameter=DIAMETER, density=DENSITY,
       cohesion_range=COHESION_RANGE):
    """The cohesive part of the virial, y3 (negative)."""
    mass = density * math.pi * diameter ** 3 / 6.0
    a = hamaker * LENGTH_FACTOR * diameter / 12.0
    w = a / (z0 * temperature)
    s = (a / (z0 * z0)) / math.sqrt(2.0 * stiffness * temperature)
    edge = math.exp(2.0 * w)
    binary = binary_factor(s)
    bound = 2.0 * math.expm1(s * s)
    lc = contact_time(stiffness, restitution, mass) * math.sqrt(temperature / (math.pi * mass))
    tail = 2.0 * z0 - z0 * z0 / cohesion_range
    prefactor = -(4.0 * phi * g0(phi) * a / (temperature * z0 * z0))
    correction = 0.0
    for c in reversed(COEFFICIENTS):
        correction = correction * phi + c
    return prefactor * (lc * edge * binary + tail) * correction + BOUND_PAIR_FRACTION * prefactor * lc * edge * bound


def solids_pressure(phi, temperature, restitution, hamaker, stiffness, z0=8e-6, diameter=DIAMETER,
                    density=DENSITY, cohesion_range=COHESION_RANGE):
    """p_s = n T (1 + 2 (1 + e) phi g0 e^(2w) + P(phi) y3_tail)."""
    n = phi / (math.pi * diameter ** 3 / 6.0)
    a = hamaker * LENGTH_FACTOR * diameter / 12.0
    edge = math.exp(2.0 * a / (z0 * temperature))
    y_collisions = 2.0 * (1.0 + restitution) * phi * g0(phi) * edge
    tail = -(4.0 * phi * g0(phi) * a / (temperature * z0 * z0)) * (2.0 * z0 - z0 * z0 / cohesion_range)
    correction = 0.0
    for c in reversed(COEFFICIENTS):
        correction = correction * phi + c
    return n * temperature * (1.0 + y_collisions + tail * correction)
)LIT";

}  // namespace

ClosureCode closure_code_c(const ClosureTemplateValues& v) {
  return {{{"enskog_closure.h", fill_closure_template(kCHeader, v, ", ")}}};
}

ClosureCode closure_code_python(const ClosureTemplateValues& v) {
  return {{{"enskog_closure.py", fill_closure_template(kPythonModule, v, ", ")}}};
}

}  // namespace enskog

// The cohesion closure from contacts (theory/cohesive_virial.hpp, analysis/
// cohesion_closure.hpp): its closed form against a direct quadrature of eq 28 with the
// pair distribution it assumes (g0 outside contact, g0 times the Boltzmann factor of the
// overlap inside), the fit recovering known coefficients, the JSON round trip, and the
// refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "enskog/analysis/cohesion_closure.hpp"
#include "enskog/contact/hamaker.hpp"
#include "enskog/contact/spring_dashpot.hpp"
#include "enskog/core/error.hpp"
#include "enskog/theory/cohesive_virial.hpp"
#include "enskog/theory/radial_distribution.hpp"

namespace enskog {
namespace {

// y3 = (2 pi n / (3 T)) int r^3 F(r) g(r) dr by the midpoint rule on a fine grid, with
// g = g0 for r > d and, in the overlap delta = d - r, the equilibrium pair density of a
// linear spring under the saturated force, g0 exp(-(K delta^2 / 2 - F_s delta - 2 a / Z0) / T)
// (for an elastic contact the collision count omega t_c / 2 equals this one).
double quadrature_y3(double phi, double hamaker, double temperature, double stiffness, double z0, double range) {
  const HamakerCohesion vdw{hamaker, 2.0, z0, range, 1.0};
  const double d = vdw.diameter;
  const double n = 6.0 * phi / (std::numbers::pi * d * d * d);
  const double g0 = theory::carnahan_starling_g0(phi);
  const double fs = vdw.ad12() / (z0 * z0);
  double sum = 0.0;
  // Overlaps out to where the Gaussian has died (10 widths beyond its peak).
  const double peak = fs / stiffness;
  const double width = std::sqrt(temperature / stiffness);
  const double max_overlap = peak + 12.0 * width;
  const int steps = 400000;
  const double h = max_overlap / steps;
  for (int i = 0; i < steps; ++i) {
    const double delta = (i + 0.5) * h;
    const double r = d - delta;
    const double energy = 0.5 * stiffness * delta * delta - fs * delta - 2.0 * vdw.ad12() / z0;
    sum += r * r * r * vdw.force(-delta) * g0 * std::exp(-energy / temperature) * h;
  }
  // The tail on a grid refined near Z0 (log-spaced in Z beyond it).
  const int tail_steps = 200000;
  for (int i = 0; i < tail_steps; ++i) {
    const double z = z0 * (i + 0.5) / tail_steps;
    sum += std::pow(d + z, 3) * vdw.force(z) * g0 * (z0 / tail_steps);
  }
  const double lo = std::log(z0);
  const double hi = std::log(range);
  for (int i = 0; i < tail_steps; ++i) {
    const double u = lo + (hi - lo) * (i + 0.5) / tail_steps;
    const double z = std::exp(u);
    sum += std::pow(d + z, 3) * vdw.force(z) * g0 * z * (hi - lo) / tail_steps;
  }
  return 2.0 * std::numbers::pi * n / (3.0 * temperature) * sum;
}

analysis::CohesionMaterial paper_material() { return {}; }

TEST(CohesiveVirial, ClosedFormAgreesWithTheQuadratureOfEq28) {
  // From weak cohesion (the binding factor 1) to s = 1 (5 times as many contacts).
  for (const double hamaker : {3e-10, 3e-8, 1.44e-7}) {
    for (const double phi : {0.1, 0.4}) {
      for (const double temperature : {0.5, 2.0}) {
        const double closed =
            analysis::contact_model_y3(paper_material(), phi, hamaker, temperature, 7e4, 8e-6, 1.0, 1.0);
        const double direct = quadrature_y3(phi, hamaker, temperature, 7e4, 8e-6, 0.2);
        // The closed form takes r^3 = d^3 across the overlap and the tail: O(overlap / d),
        // 0.3 % to 1 % here.
        EXPECT_NEAR(closed / direct, 1.0, 1.5e-2) << "A = " << hamaker << " phi = " << phi << " T = " << temperature;
      }
    }
  }
}

// The binary factor against the flux-weighted mean duration of a collision under the
// constant pull F_s, by quadrature: (pi + 2 arctan(sqrt(2) s / u)) / pi at the reduced
// normal speed u, flux-weighted as u exp(-u^2 / 2).
double binary_factor_by_quadrature(double s) {
  double sum = 0.0;
  const int steps = 200000;
  const double top = 12.0;
  for (int i = 0; i < steps; ++i) {
    const double u = (i + 0.5) * top / steps;
    sum +=
        u * std::exp(-0.5 * u * u) * (1.0 + 2.0 / std::numbers::pi * std::atan(std::sqrt(2.0) * s / u)) * top / steps;
  }
  return sum;
}

TEST(CohesiveVirial, BinaryAndBoundFactorsAgreeWithTheirDefinitions) {
  for (const double s : {0.0, 0.05, 0.3, 1.0, 3.0, 25.0}) {
    EXPECT_NEAR(theory::binary_contact_factor(s), binary_factor_by_quadrature(s), 2e-5) << "s = " << s;
    // Binary and bound together are the Boltzmann count e^(s^2) erfc(-s).
    if (s < 5.0)
      EXPECT_NEAR(theory::binary_contact_factor(s) + theory::bound_pair_factor(s), std::exp(s * s) * std::erfc(-s),
                  1e-12 * std::exp(s * s))
          << "s = " << s;
  }
  EXPECT_DOUBLE_EQ(theory::binary_contact_factor(0.0), 1.0);
  EXPECT_DOUBLE_EQ(theory::bound_pair_factor(0.0), 0.0);
  EXPECT_NEAR(theory::binary_contact_factor(1e3), 2.0, 1e-3);
  const double a = 3e-8 * 2.0 / 12.0;
  EXPECT_NEAR(theory::contact_cohesion_number(a, 8e-6, 7e4, 1.0), (a / 6.4e-11) / std::sqrt(1.4e5), 1e-12);
}

TEST(CohesionClosure, FitRecoversTheCoefficientsOfSyntheticData) {
  std::vector<analysis::CohesionPoint> points;
  for (const double phi : {0.05, 0.1, 0.2, 0.3, 0.4, 0.45}) {
    for (const double hamaker : {3e-10, 3e-8, 1.44e-7}) {
      analysis::CohesionPoint p;
      p.phi = phi;
      p.hamaker = hamaker;
      p.temperature = 1.0;
      p.stiffness = 7e4;
      p.restitution = 0.9;
      const auto parts = analysis::contact_model_parts(paper_material(), phi, hamaker, 1.0, 7e4, 8e-6, 0.9);
      p.y3 = parts.binary * (1.02 - 0.05 * phi) + 0.6 * parts.bound;
      p.y3_err = 1e-3 * std::abs(p.y3);
      points.push_back(p);
    }
  }
  const auto closure = analysis::fit_cohesion_closure(points, 1, paper_material());
  ASSERT_EQ(closure.coefficients.size(), 2U);
  EXPECT_NEAR(closure.coefficients[0], 1.02, 1e-9);
  EXPECT_NEAR(closure.coefficients[1], -0.05, 1e-9);
  EXPECT_NEAR(closure.bound_fraction, 0.6, 1e-9);
  EXPECT_LT(closure.fit.reduced_chi_squared, 1e-12);
  EXPECT_DOUBLE_EQ(closure.phi_min, 0.05);
  EXPECT_DOUBLE_EQ(closure.phi_max, 0.45);
  EXPECT_GT(closure.s_max, 0.9);
  EXPECT_NEAR(closure.y3(0.3, 3e-8, 1.0, 7e4, 8e-6, 0.9), points[10].y3, 1e-12 * std::abs(points[10].y3));
  EXPECT_THROW(analysis::fit_cohesion_closure(points, -1, paper_material()), Error);
  EXPECT_THROW(analysis::fit_cohesion_closure(std::span(points).first(2), 2, paper_material()), Error);
}

TEST(CohesionClosure, JsonRoundTripAndRefusals) {
  analysis::CohesionClosure closure;
  closure.coefficients = {0.99, 0.03};
  closure.bound_fraction = 0.7;
  closure.material.length_factor = hamaker_length_factor("derjaguin");
  closure.phi_min = 0.1;
  closure.phi_max = 0.45;
  const auto back = analysis::cohesion_closure_from_json(analysis::to_json(closure));
  EXPECT_EQ(back.coefficients, closure.coefficients);
  EXPECT_DOUBLE_EQ(back.bound_fraction, 0.7);
  EXPECT_DOUBLE_EQ(back.material.length_factor, 0.5);
  for (const double phi : {0.1, 0.3})
    EXPECT_DOUBLE_EQ(back.y3(phi, 3e-10, 1.0, 7e4, 8e-6), closure.y3(phi, 3e-10, 1.0, 7e4, 8e-6));
  // p_s = n T (1 + 2 (1 + e) phi g0 e^(2w) + P(phi) y3_tail): y3's contact part is not in it.
  const double phi = 0.3;
  const double n = phi / (std::numbers::pi * 8.0 / 6.0);
  const double g0 = theory::carnahan_starling_g0(phi);
  const double a = 3e-10 * 0.5 * 2.0 / 12.0;  // the derjaguin convention
  const double tail = -(4.0 * phi * g0 * a / (1.5 * 6.4e-11)) * (1.6e-5 - 6.4e-11 / 0.2);
  EXPECT_NEAR(closure.solids_pressure(phi, 1.5, 0.9, 3e-10, 7e4, 8e-6),
              n * 1.5 * (1.0 + 3.8 * phi * g0 * std::exp(2.0 * a / (8e-6 * 1.5)) + tail * (0.99 + 0.03 * phi)), 1e-13);
  EXPECT_GT(closure.solids_pressure(phi, 1.5, 0.9, 3e-10, 7e4, 8e-6),
            n * 1.5 * (1.0 + 3.8 * phi * g0 + closure.y3(phi, 3e-10, 1.5, 7e4, 8e-6, 0.9)));
  nlohmann::json bad = analysis::to_json(closure);
  bad["name"] = "eq32";
  try {
    (void)analysis::cohesion_closure_from_json(bad);
    FAIL() << "an unknown form was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "closure.name");
  }
  bad = analysis::to_json(closure);
  bad["material"].erase("density");
  try {
    (void)analysis::cohesion_closure_from_json(bad);
    FAIL() << "a closure without its density was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "closure.material.density");
  }
}

}  // namespace
}  // namespace enskog

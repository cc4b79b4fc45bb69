// The study of `enskog reproduce cohesion`: the two modes and their sweep points, each a
// run given as config overrides.
#include "enskog/reproduce/cohesion_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "enskog/reproduce/evidence.hpp"

namespace enskog::reproduce::detail {

namespace {

using Values = std::vector<std::pair<std::string, std::string>>;

std::string num(double v) { return fmt::format("{}", v); }
std::string str(const std::string& v) { return "\"" + v + "\""; }

struct PointSpec {
  double phi = 0.3, hamaker = 0.0, temperature = 1.0, stiffness = 7.0e4, restitution = 1.0, dt = 1.0e-4;
};

Values point(const CohesionStudy& s, const PointSpec& p) {
  // Dilute gases collide rarely: measure longer, as 0.2 / phi, up to the cap.
  const double longer = std::clamp(0.2 / p.phi, 1.0, s.dilute_factor_cap);
  const bool elastic = p.restitution >= 1.0;
  const double time = s.time * longer;
  return {{"system.model", str("soft")},
          {"system.n_particles", "500"},
          {"system.phi", num(p.phi)},
          {"system.init", str("random")},
          {"contact.stiffness", num(p.stiffness)},
          {"contact.restitution", num(p.restitution)},
          {"contact.hamaker", num(p.hamaker)},
          {"contact.z0", "8.0e-6"},
          {"contact.cohesion_range", "0.2"},
          {"drive.kind", str(elastic ? "rescale" : "random_acceleration")},
          {"drive.temperature", num(p.temperature)},
          {"run.dt", num(p.dt)},
          // Random acceleration tunes its amplitude while equilibrating: give it longer.
          {"run.equilibration_time", num(s.equilibration * (elastic ? 1.0 : 2.0) * longer)},
          {"run.time", num(time)},
          {"run.sample_interval", "0.05"},
          {"run.seed", "1"},
          {"measure.rdf_every", "0"},
          {"measure.structure_interval", num(time / 50.0)},
          {"measure.bond_order_interval", num(time / 5.0)}};
}

}  // namespace

CohesionStudy make_cohesion_study(bool full) {
  CohesionStudy s;
  if (!full) {
    s.mode = "quick";
    s.phis = {0.05, 0.1, 0.2, 0.3, 0.4, 0.45, 0.5, 0.55};
    s.map_hamaker = {3.0e-12, 3.0e-10, 3.0e-8, 1.44e-7, 3.0e-7};
    s.scan_hamaker = {3.0e-11, 3.0e-9, 7.2e-8};
    s.inelastic_phis = {0.1, 0.3, 0.45};
    s.inelastic_hamaker = {3.0e-10, 3.0e-8, 7.2e-8};
    return s;
  }
  s.mode = "full";
  for (int k = 1; k <= 11; ++k) s.phis.push_back(k / 20.0);
  s.map_hamaker = {3.0e-12, 3.0e-11, 3.0e-10, 3.0e-9, 3.0e-8, 7.2e-8, 1.44e-7, 3.0e-7};
  s.scan_hamaker = {};
  s.scan_cold_temperatures = {0.3, 0.1, 0.03, 0.01};
  s.inelastic_phis = {0.1, 0.2, 0.3, 0.4, 0.45};
  s.inelastic_hamaker = {3.0e-10, 3.0e-9, 3.0e-8, 7.2e-8, 1.44e-7};
  s.equilibration = 20.0;
  s.time = 300.0;
  s.dilute_factor_cap = 3.0;
  return s;
}

std::string map_name(double hamaker, double phi) { return fmt::format("map/A={:.3g}_phi={}", hamaker, p2(phi)); }
std::string scan_name(double hamaker, double temperature) {
  return temperature == 1.0 ? fmt::format("scan/A={:.3g}", hamaker)
                            : fmt::format("scan/A={:.3g}_T={}", hamaker, p2(temperature));
}
std::string inelastic_name(double hamaker, double phi) {
  return fmt::format("inelastic/A={:.3g}_phi={}", hamaker, p2(phi));
}
std::string scaling_temperature_name(double temperature) { return fmt::format("scaling/T={}", p2(temperature)); }
std::string scaling_stiffness_name(double stiffness) { return fmt::format("scaling/K={:.3g}", stiffness); }
std::string stiff_name() { return "scaling/stiff"; }

std::vector<NamedPoint> cohesion_points(const CohesionStudy& s) {
  std::vector<NamedPoint> points;
  auto add = [&](const std::string& name, const PointSpec& p) { points.push_back({name, point(s, p)}); };
  for (const double a : s.map_hamaker)
    for (const double phi : s.phis) add(map_name(a, phi), {phi, a, 1.0, s.stiffness});
  for (const double a : s.scan_hamaker) add(scan_name(a), {s.scan_phi, a, 1.0, s.stiffness});
  const double largest = s.map_hamaker.back();
  for (const double t : s.scan_cold_temperatures) add(scan_name(largest, t), {s.scan_phi, largest, t, s.stiffness});
  for (const double a : s.inelastic_hamaker)
    for (const double phi : s.inelastic_phis) add(inelastic_name(a, phi), {phi, a, 1.0, s.stiffness, 0.9});
  for (const double t : s.scaling_temperatures)
    add(scaling_temperature_name(t), {s.scan_phi, s.scaling_hamaker, t, s.stiffness});
  for (const double k : s.scaling_stiffness) add(scaling_stiffness_name(k), {s.scan_phi, s.scaling_hamaker, 1.0, k});
  // The stiff contact lasts sqrt(100) times shorter: a time step 10 times smaller.
  add(stiff_name(), {s.scan_phi, largest, 1.0, s.stiff_stiffness, 1.0, 1.0e-5});
  return points;
}

}  // namespace enskog::reproduce::detail

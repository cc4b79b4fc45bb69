// The figures of `enskog reproduce cohesion` about where the closure from contacts holds:
// Fig 1 (measured y3 over it against s), Fig 2 (the map of the homogeneous state), Fig 3
// (structure against w at one phi) and Fig 5 (inelastic spheres), and the reading of one
// point that they share.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <span>
#include <vector>

#include "enskog/contact/hamaker.hpp"
#include "enskog/core/system.hpp"
#include "enskog/core/units.hpp"
#include "enskog/measure/block_average.hpp"
#include "enskog/reproduce/cohesion_figures.hpp"
#include "enskog/reproduce/plot.hpp"
#include "enskog/serial/csv_table.hpp"
#include "enskog/theory/cohesive_virial.hpp"
#include "enskog/theory/structure_factor.hpp"

namespace enskog::reproduce::detail {

namespace {

Estimate estimate_of(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("mean") || !j["mean"].is_number()) return {};
  return {j["mean"].get<double>(), j.value("stderr", 0.0)};
}

// The relative change of the number of contacts from the first half of the measured run
// to the second, with its standard error (block averages of each half).
Change contact_drift(const std::filesystem::path& timeseries, double measured_from) {
  const Change none{std::numeric_limits<double>::quiet_NaN(), 0.0};
  if (!std::filesystem::exists(timeseries)) return none;
  const CsvTable ts(timeseries);
  if (!ts.has("contacts")) return none;
  const auto& t = ts.column("t");
  const auto& contacts = ts.column("contacts");
  std::vector<double> measured;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] > measured_from) measured.push_back(contacts[k]);
  if (measured.size() < 64) return none;
  const std::size_t half = measured.size() / 2;
  const auto first = block_average(std::span(measured).first(half), 8);
  const auto second = block_average(std::span(measured).subspan(half), 8);
  if (!(first.mean > 0.0)) return {0.0, 0.0};  // no contacts at all: nothing agglomerates
  return relative_change({first.mean, first.stderr_}, {second.mean, second.stderr_});
}

}  // namespace

const CohesionRun& CohesionContext::run(const std::string& name) const {
  const auto it = runs_read.find(name);
  if (it != runs_read.end()) return it->second;
  return runs_read.emplace(name, read_cohesion_run(results, name)).first->second;
}

CohesionRun read_cohesion_run(const Results& results, const std::string& name) {
  CohesionRun r;
  const auto* o = results.find(name);
  const auto y3 = results.get(name, "y_cohesive");
  if (o == nullptr || !y3.ok() || !o->summary.contains("parameters") || !o->summary.contains("structure")) return r;
  const auto& q = o->summary["parameters"];
  const auto& con = q["contact"];
  r.material.diameter = units::diameter;
  r.material.density = units::density;
  r.material.cohesion_range = con["cohesion_range"].get<double>();
  r.material.length_factor = hamaker_length_factor(con["hamaker_convention"].get<std::string>());
  auto& p = r.point;
  p.phi = q["system"]["phi"].get<double>();
  p.hamaker = con["hamaker"].get<double>();
  p.temperature = o->summary["T"]["mean"].get<double>();
  p.stiffness = con["stiffness"].get<double>();
  p.restitution = con["restitution"].get<double>();
  p.z0 = con["z0"].get<double>();
  p.y3 = y3.mean;
  p.y3_err = std::max(y3.err, 1e-6 * std::abs(y3.mean) + 1e-300);
  const double a = p.hamaker * r.material.length_factor * r.material.diameter / 12.0;
  r.w = a / (p.z0 * p.temperature);
  r.s = theory::contact_cohesion_number(a, p.z0, p.stiffness, p.temperature);
  const auto parts =
      analysis::contact_model_parts(r.material, p.phi, p.hamaker, p.temperature, p.stiffness, p.z0, p.restitution);
  r.binary = parts.binary;
  r.bound = parts.bound;
  r.predicted = parts.binary + parts.bound;
  r.ratio = {p.y3 / r.predicted, p.y3_err / std::abs(r.predicted)};
  r.y = results.get(name, "y");
  r.y3_from_rdf = results.get(name, "y_cohesive_from_rdf");
  const auto& st = o->summary["structure"];
  r.s_kmin = estimate_of(st["s_kmin"]);
  r.largest_cluster = estimate_of(st["largest_cluster_fraction"]);
  r.local_temperature = estimate_of(st["local_temperature_ratio"]);
  const double length = box_length_for(q["system"]["n_particles"].get<std::size_t>(), p.phi, units::diameter);
  r.s_kmin_fluid = theory::percus_yevick_structure_factor(p.phi, 2.0 * std::numbers::pi / length * units::diameter);
  if (o->summary.contains("bond_order")) r.q6 = o->summary["bond_order"]["last"]["Q6"].get<double>();
  const double measured_from = q["run"]["equilibration_steps"].get<double>() * q["run"]["dt"].get<double>();
  const auto drift = contact_drift(results.dir(name) / "timeseries.csv", measured_from);
  r.contact_drift = drift.change;
  r.contact_drift_err = drift.sigma;
  r.steady = std::isfinite(drift.change) && std::abs(drift.change) <= kSteadyTolerance + 3.0 * drift.sigma;
  r.homogeneous = r.steady && r.s_kmin.ok() && r.s_kmin.mean < kHomogeneityFactor * r.s_kmin_fluid;
  r.ok = true;
  return r;
}

FigureReport cohesion_against_closure(const CohesionContext& c) {
  const std::string file = "data/fig01.csv";
  LongTable table({"s", "ratio", "err", "phi", "w"});
  Panel p{"measured y3 over the closure from contacts (no fitted coefficient)",
          "s = F_s / sqrt(2 K T)",
          "y3 / y3(contacts)",
          true,
          true,
          "[1e-5:10]",
          "[0.05:2]",
          "bottom left",
          {}};
  ToleranceCheck fluid(0.05);
  int rdf_points = 0;
  int rdf_agree = 0;
  double rdf_worst = 0.0;
  ToleranceCheck scaling(0.05);
  std::string fluid_text, binding_text, dense_text, scaling_text;
  int color = 1;
  for (const double phi : c.study.phis) {
    const std::string series = fmt::format("phi={}", p2(phi));
    bool any = false;
    for (const double a : c.study.map_hamaker) {
      const CohesionRun& r = c.run(map_name(a, phi));
      if (!r.ok) continue;
      table.add(r.homogeneous ? series : "inhomogeneous", {r.s, r.ratio.mean, r.ratio.err, phi, r.w});
      any = any || r.homogeneous;
      if (!r.homogeneous) continue;
      if (r.y3_from_rdf.ok()) {
        const double sigma = std::hypot(r.y3_from_rdf.err, r.point.y3_err);
        const double pull = (r.y3_from_rdf.mean - r.point.y3) / sigma;
        ++rdf_points;
        rdf_agree += std::abs(pull) <= 3.0 ? 1 : 0;
        rdf_worst = std::abs(pull) > std::abs(rdf_worst) ? pull : rdf_worst;
      }
      if (phi > 0.45 + 1e-9) {
        dense_text += fmt::format("{:.2f}/{:.0e}: {}; ", phi, a, pm(r.ratio));
      } else if (r.s <= 0.5) {
        fluid.add(r.ratio.mean - 1.0, r.ratio.err);
        fluid_text += fmt::format("{:.2f}/{:.0e}: {}; ", phi, a, pm(r.ratio));
      }
      if (std::abs(r.bound) > 0.1 * std::abs(r.binary))
        binding_text += fmt::format(
            "phi {:.2f}, s = {:.2f}: measured / binary = {:.2f}, equilibrium / binary = {:.2f}, "
            "beta = {:.2f}; ",
            phi, r.s, r.point.y3 / r.binary, r.predicted / r.binary, r.implied_bound_fraction());
    }
    if (any) p.curves.push_back(points_curve(file, series, series, color));
    ++color;
  }
  std::vector<std::string> scaling_names;
  for (const double t : c.study.scaling_temperatures) scaling_names.push_back(scaling_temperature_name(t));
  for (const double k : c.study.scaling_stiffness) scaling_names.push_back(scaling_stiffness_name(k));
  scaling_names.push_back(stiff_name());
  for (const auto& name : scaling_names) {
    const CohesionRun& r = c.run(name);
    if (!r.ok) {
      scaling.missing();
      continue;
    }
    table.add("T, K varied", {r.s, r.ratio.mean, r.ratio.err, r.point.phi, r.w});
    scaling.add(r.ratio.mean - 1.0, r.ratio.err);
    scaling_text += fmt::format("T = {:.3g}, K = {:.3g}, A = {:.2g} (s = {:.2f}, w = {:.2e}): {}; ",
                                r.point.temperature, r.point.stiffness, r.point.hamaker, r.s, r.w, pm(r.ratio));
  }
  p.curves.push_back(points_curve(file, "T, K varied", "T or K varied (phi = 0.30)", 7));
  p.curves.push_back(
      {file, "inhomogeneous", "not homogeneous (S(k_min) > 2 S_PY or contacts drifting)", "points", 2, 3, 4, 7});
  table.write(c.dir / file);
  FigureReport r = draw_report(
      c.dir, Figure{1, {p}}, "The cohesive virial against the closure from contacts",
      fmt::format("Soft spheres, N = 500, e = 1 rescaled to T (1 unless stated), K = {:.3g} unless stated, Z0 = 8e-6, "
                  "vdW range 0.1 d; {} + {} time units (dilute up to {}x). The closure: y3 = -(4 phi g0 a / (T Z0^2)) "
                  "(l_c e^(2w) B + 2 Z0 - Z0^2 / Z_max) with the equilibrium count of contacts, B = e^(s^2) erfc(-s), "
                  "and no fitted coefficient (docs/cohesion.md).",
                  c.study.stiffness, c.study.equilibration, c.study.time, c.study.dilute_factor_cap));
  r.findings.push_back(
      {"with no fitted coefficient the closure from contacts (equilibrium count) gives y3 within "
       "5 % at every homogeneous elastic point with phi <= 0.45 and s <= 0.5 (phi / A: measured / "
       "closure)",
       fluid.summary() + "; " + fluid_text, fluid.verdict()});
  r.findings.push_back(
      {"y3 from the finely binned g(r) agrees with the virial's within 3 combined standard errors "
       "(homogeneous map points)",
       fmt::format("{} of {} agree; the largest deviation is {:+.2f} standard errors", rdf_agree, rdf_points,
                   rdf_worst),
       rdf_points > 0 && rdf_agree == rdf_points ? Verdict::reproduced : Verdict::not_reproduced});
  r.findings.push_back(
      {"its scaling with T and K (y3 ~ T^-1/2 K^-1/2 at weak cohesion, through B beyond) holds "
       "within 5 %",
       scaling.summary() + "; " + scaling_text, scaling.verdict()});
  r.findings.push_back(
      {"where bound pairs matter (s of order 1) the gas holds a fraction beta of the equilibrium "
       "count: between binary collisions (beta = 0) and equilibrium (beta = 1)",
       binding_text.empty() ? "(no homogeneous point with bound pairs above 10 %)" : binding_text, Verdict::shown});
  r.findings.push_back({"above freezing (phi = 0.5, 0.55) the fluid's g0 no longer sets the contacts",
                        dense_text.empty() ? "(none)" : dense_text, Verdict::shown});
  return r;
}

FigureReport cohesion_map(const CohesionContext& c, nlohmann::json& closure) {
  const std::string file = "data/fig02.csv";
  LongTable table({"phi", "w", "s_kmin_over_fluid", "s"});
  Panel p{"where the homogeneous state holds",
          "packing fraction phi",
          "w = |U(Z0)| / kT",
          false,
          true,
          "[0:0.6]",
          "",
          "top right",
          {}};
  nlohmann::json map = nlohmann::json::array();
  std::string text;
  double boundary_s_low = 0.0;
  double boundary_s_high = std::numeric_limits<double>::infinity();
  auto record = [&](const CohesionRun& r, double phi) {
    table.add(r.homogeneous ? "homogeneous" : "inhomogeneous", {phi, r.w, r.s_kmin_over_fluid(), r.s});
    map.push_back({{"phi", phi},
                   {"hamaker", r.point.hamaker},
                   {"temperature", r.point.temperature},
                   {"stiffness", r.point.stiffness},
                   {"restitution", r.point.restitution},
                   {"w", r.w},
                   {"s", r.s},
                   {"s_kmin_over_percus_yevick", r.s_kmin_over_fluid()},
                   {"largest_cluster_fraction", r.largest_cluster.mean},
                   {"local_over_global_temperature", r.local_temperature.mean},
                   {"y3_over_closure", r.ratio.mean},
                   {"contact_drift", r.contact_drift},
                   {"homogeneous", r.homogeneous}});
    if (r.point.restitution < 1.0) return;
    if (r.homogeneous) boundary_s_low = std::max(boundary_s_low, r.s);
    if (!r.homogeneous) boundary_s_high = std::min(boundary_s_high, r.s);
  };
  for (const double phi : c.study.phis) {
    double last_homogeneous = 0.0;
    double first_not = 0.0;
    for (const double a : c.study.map_hamaker) {
      const CohesionRun& r = c.run(map_name(a, phi));
      if (!r.ok) continue;
      record(r, phi);
      if (r.homogeneous && first_not == 0.0) last_homogeneous = r.w;
      if (!r.homogeneous && first_not == 0.0) first_not = r.w;
    }
    text +=
        first_not > 0.0
            ? fmt::format("phi {:.2f}: homogeneous up to w = {:.2g}, not at {:.2g}; ", phi, last_homogeneous, first_not)
            : fmt::format("phi {:.2f}: homogeneous up to w = {:.2g} (the largest run); ", phi, last_homogeneous);
  }
  std::string extra;
  std::vector<std::string> names;
  for (const double a : c.study.scan_hamaker) names.push_back(scan_name(a));
  for (const double t : c.study.scan_cold_temperatures) names.push_back(scan_name(c.study.map_hamaker.back(), t));
  names.push_back(stiff_name());
  for (const auto& name : names) {
    const CohesionRun& r = c.run(name);
    if (!r.ok) continue;
    record(r, r.point.phi);
    extra += fmt::format("{}: w = {:.2g}, s = {:.2f}, {}; ", name, r.w, r.s, r.homogeneous ? "homogeneous" : "not");
  }
  p.curves.push_back({file, "homogeneous", "homogeneous", "points", 2, 3, 4, 2});
  p.curves.push_back({file, "inhomogeneous", "inhomogeneous", "points", 2, 3, 4, 1});
  // The same points against s: at phi = 0.3 one w is homogeneous with a stiff contact and
  // not with the paper's, which s tells apart.
  Panel by_s{"the same against s",
             "packing fraction phi",
             "s = F_s / sqrt(2 K T)",
             false,
             true,
             "[0:0.6]",
             "",
             "top right",
             {}};
  by_s.curves.push_back({file, "homogeneous", "homogeneous", "points", 2, 5, 4, 2});
  by_s.curves.push_back({file, "inhomogeneous", "inhomogeneous", "points", 2, 5, 4, 1});
  table.write(c.dir / file);
  closure["map"] = {{"criterion", fmt::format("homogeneous while S(k_min) < {} S_PY(k_min), the Percus-Yevick "
                                              "structure factor of the fluid at the box's smallest wave vector, and "
                                              "the number of contacts is steady: its mean over the second half of "
                                              "the measured run within {} plus 3 standard errors of the first half's",
                                              kHomogeneityFactor, kSteadyTolerance)},
                    {"points", map}};
  FigureReport r =
      draw_report(c.dir, Figure{2, {p, by_s}}, "The map of the homogeneous state",
                  "The map's points, the w scan at phi = 0.3 (to the lowest T) and the stiff contact; all elastic "
                  "(Fig 5 has the inelastic ones). "
                  "Criterion: homogeneous while S(k_min) < 2 S_PY(k_min) and the number of contacts is "
                  "steady (its second half within 10 % plus 3 standard errors of its first).");
  r.findings.push_back({"where the homogeneous state holds, by phi (elastic, K = 7e4, T = 1)", text, Verdict::shown});
  r.findings.push_back(
      {"the homogeneous state fails between these contact cohesion numbers s (elastic points): the saturated "
       "force, not w, decides",
       fmt::format("largest homogeneous s = {:.2f}, smallest inhomogeneous s = {:.2f}; {}", boundary_s_low,
                   boundary_s_high, extra),
       Verdict::shown});
  return r;
}

FigureReport cohesion_structure(const CohesionContext& c) {
  const std::string file = "data/fig03.csv";
  LongTable table({"w", "value", "err"});
  std::vector<CohesionRun> runs;
  for (const double a : c.study.map_hamaker) runs.push_back(c.run(map_name(a, c.study.scan_phi)));
  for (const double a : c.study.scan_hamaker) runs.push_back(c.run(scan_name(a)));
  for (const double t : c.study.scan_cold_temperatures) runs.push_back(c.run(scan_name(c.study.map_hamaker.back(), t)));
  std::erase_if(runs, [](const CohesionRun& r) { return !r.ok; });
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.w < b.w; });
  std::string text;
  for (const auto& r : runs) {
    table.add("S_kmin", {r.w, r.s_kmin_over_fluid(), r.s_kmin.err / r.s_kmin_fluid});
    table.add("largest", {r.w, r.largest_cluster.mean, r.largest_cluster.err});
    table.add("local_T", {r.w, r.local_temperature.mean, r.local_temperature.err});
    table.add("drift", {r.w, 100.0 * r.contact_drift, 100.0 * r.contact_drift_err});
    text += fmt::format(
        "w = {:.2g} (s = {:.2f}, T = {:.2g}): S/S_PY = {:.2f}, largest = {:.2f}, T_local/T = {:.3f}, "
        "contacts drift {:+.0f} %, y3/closure = {:.3g}, Q6 = {:.3f}; ",
        r.w, r.s, r.point.temperature, r.s_kmin_over_fluid(), r.largest_cluster.mean, r.local_temperature.mean,
        100.0 * r.contact_drift, r.ratio.mean, r.q6);
  }
  Panel a{"long-wavelength density fluctuations", "w", "S(k_min) / S_PY(k_min)", true, true, "", "", "top left", {}};
  a.curves.push_back(line_curve(file, "S_kmin", "", 1, "errorbars"));
  Panel b{"clusters and local temperature", "w", "fraction, ratio", true, false, "[*:*]", "[0:1.2]", "bottom left", {}};
  b.curves.push_back(line_curve(file, "largest", "largest cluster / N", 2, "errorbars"));
  b.curves.push_back(line_curve(file, "local_T", "local / global T", 3, "errorbars"));
  Panel y{"agglomeration: the contacts' drift",
          "w",
          "second half over first half of the run - 1 (%)",
          true,
          false,
          "",
          "",
          "top left",
          {}};
  y.curves.push_back(line_curve(file, "drift", "", 4, "errorbars"));
  table.write(c.dir / file);
  FigureReport r =
      draw_report(c.dir, Figure{3, {a, b, y}}, fmt::format("Structure against w at phi = {:.2f}", c.study.scan_phi),
                  "Elastic, rescaled; T = 1 but for the largest w (the largest A at lower T). Clusters: particles "
                  "joined by pairs within the vdW range d + 0.1 d; local T in 27 cells about their mean velocity.");
  r.findings.push_back({"the structure from weak to agglomerating cohesion", text, Verdict::shown});
  return r;
}

FigureReport cohesion_inelastic(const CohesionContext& c) {
  const std::string file = "data/fig05.csv";
  LongTable table({"s", "ratio", "err"});
  Panel p{
      "inelastic spheres (e = 0.9, random acceleration)", "s", "y3 / y3(contacts)", true, true, "", "", "top left", {}};
  ToleranceCheck weak(0.10);
  std::string text;
  int color = 1;
  for (const double phi : c.study.inelastic_phis) {
    const std::string series = fmt::format("phi={}", p2(phi));
    for (const double a : c.study.inelastic_hamaker) {
      const CohesionRun& r = c.run(inelastic_name(a, phi));
      if (!r.ok) continue;
      table.add(series, {r.s, r.ratio.mean, r.ratio.err});
      if (r.homogeneous) weak.add(r.ratio.mean - 1.0, r.ratio.err);
      text += fmt::format("phi {:.2f}, A = {:.2g}: s = {:.2f}, T = {:.3f}, y3/closure = {}, S/S_PY = {:.2f} ({}); ",
                          phi, a, r.s, r.point.temperature, pm(r.ratio), r.s_kmin_over_fluid(),
                          r.homogeneous ? "homogeneous" : "not");
    }
    p.curves.push_back(points_curve(file, series, series, color++));
  }
  table.write(c.dir / file);
  FigureReport r = draw_report(c.dir, Figure{5, {p}}, "Inelastic cohesive spheres",
                               "e = 0.9, random acceleration tuned to T = 1, K = 7e4; the closure at the measured T.");
  r.findings.push_back({"at e = 0.9 the closure from contacts holds within 10 % where the gas stays homogeneous",
                        weak.summary() + "; " + text, weak.verdict()});
  return r;
}

}  // namespace enskog::reproduce::detail

// The viscosity figures of `enskog reproduce transport`: Fig 1 (eta / eta_Enskog against
// phi), Fig 2 (the Newtonian plateau), Fig 3 (Green-Kubo against Lees-Edwards) and the
// fitted closure.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "enskog/analysis/linear_fit.hpp"
#include "enskog/reproduce/closure_grade.hpp"
#include "enskog/reproduce/plot.hpp"
#include "enskog/reproduce/transport_evidence.hpp"
#include "enskog/reproduce/transport_figures.hpp"
#include "enskog/serial/csv_table.hpp"
#include "enskog/theory/garzo_dufty.hpp"
#include "enskog/theory/radial_distribution.hpp"
#include "enskog/theory/transport.hpp"

namespace enskog::reproduce::detail {

namespace {

double garzo_dufty_over_enskog(double phi, double e) {
  const double g = theory::carnahan_starling_g0(phi);
  return theory::garzo_dufty_viscosity(phi, g, e).ratio / theory::enskog_viscosity_ratio(phi, g);
}

// The closure: eta = eta_GD(phi, e, T) [c0 + c1 x^2 + c2 x^3 + c3 (1 - e) + c4 (1 - e) x^2],
// x = phi g0 (Carnahan-Starling); fitted to eta / eta_GD. Empirical in its powers: the
// excess over the kinetic theory in dense gases grows with x (correlated collisions), less
// for inelastic spheres; the (1 - e) term is the driven gas's kinetic part, which lacks
// the cooling term of Garzo & Dufty's homogeneous cooling state (eta_k* with nu_eta*
// alone: about 1 - zeta* / (2 nu_eta*) of theirs). Below phi = 0.1 the shear rate is no
// longer small against the collision frequency at N = 500, so those points are left out.
constexpr const char* closure_form =
    "eta = eta_GD(phi, e, T) [c0 + c1 x^2 + c2 x^3 + c3 (1 - e) + c4 (1 - e) x^2], x = phi g0, eta_GD Garzo & "
    "Dufty's, g0 Carnahan-Starling";
constexpr double closure_min_phi = 0.1;
std::vector<double> closure_basis(double phi, double e) {
  const double x = phi * theory::carnahan_starling_g0(phi);
  return {1.0, x * x, x * x * x, 1.0 - e, (1.0 - e) * x * x};
}
// The closure's eta / eta_Enskog.
double closure_value(const std::vector<double>& c, double phi, double e) {
  const auto f = closure_basis(phi, e);
  double s = 0.0;
  for (std::size_t j = 0; j < c.size(); ++j) s += c[j] * f[j];
  return s * garzo_dufty_over_enskog(phi, e);
}

}  // namespace

FigureReport transport_viscosity(const TransportContext& c) {
  const std::string file = "data/fig01.csv";
  const std::string theory_file = "data/fig01_theory.csv";
  LongTable table({"phi", "eta_over_enskog", "err"});
  LongTable theory({"phi", "eta_over_enskog"});
  Panel p{"shear viscosity over Enskog's (Carnahan-Starling g0, measured T)",
          "packing fraction phi",
          "eta / eta(Enskog)",
          false,
          false,
          "[0:0.6]",
          "",
          "top left",
          {}};
  ToleranceCheck dilute_elastic(0.10);
  ToleranceCheck inelastic(0.10);
  std::string dense_text, inelastic_text, missing_text;
  // Pairs of estimates: how many agree within 3 combined standard errors, and each pull.
  struct Agreement {
    int agree = 0, compared = 0;
    std::string text;
    void add(const Estimate& a, const Estimate& b, double phi, const std::string& label) {
      const double sigma = std::hypot(a.err, b.err);
      ++compared;
      agree += std::abs(a.mean - b.mean) <= 3.0 * sigma ? 1 : 0;
      text += fmt::format("{}phi = {:.2f}: {:+.1f} sigma; ", label, phi, (a.mean - b.mean) / sigma);
    }
  } methods, models, dense_methods;
  int color = 1;
  for (const double e : c.study.restitutions) {
    for (const bool hard : {false, true}) {
      const std::string series = fmt::format("{}_e={}", hard ? "hard" : "soft", p2(e));
      if (!hard && !c.study.soft_at(e)) continue;
      for (const double phi : hard ? c.study.phis : c.study.soft_phis) {
        if (hard && phi > c.study.hard_max_phi + 1e-9) continue;
        const auto v = viscosity_of(c.results, hard ? hard_sheared_name(e, phi) : sheared_name(e, phi));
        if (!v.eta.ok()) {
          missing_text += fmt::format("{} e = {:.2f}, phi = {:.2f}: {}; ", hard ? "hard" : "soft", e, phi, v.error);
          if (e == 1.0 && phi <= 0.3 + 1e-9) dilute_elastic.missing();
          if (e < 1.0) inelastic.missing();
          continue;
        }
        const auto r = v.over_enskog();
        table.add(series, {phi, r.mean, r.err});
        if (e == 1.0) {
          if (phi <= 0.3 + 1e-9) dilute_elastic.add(r.mean - 1.0, r.err);
          if (phi >= 0.4 - 1e-9) dense_text += fmt::format("{} phi = {:.2f}: {}; ", hard ? "hard" : "soft", phi, pm(r));
        } else {
          const auto g = v.over_garzo_dufty();
          if (phi <= 0.4 + 1e-9) inelastic.add(g.mean - 1.0, g.err);
          inelastic_text += fmt::format("{} e = {:.2f}, phi = {:.2f}: {}; ", hard ? "hard" : "soft", e, phi, pm(g));
        }
        if (hard) {
          const auto soft = viscosity_of(c.results, sheared_name(e, phi));
          if (soft.eta.ok()) {
            models.add(soft.over_enskog(), r, phi, fmt::format("e = {:.2f}, ", e));
          }
        }
      }
      p.curves.push_back(line_curve(file, series,
                                    fmt::format("{}, Lees-Edwards, e = {:.2f}", hard ? "hard" : "soft", e), color,
                                    hard ? "points" : "errorbars"));
    }
    if (e < 1.0) {
      for (int k = 1; k <= 58; ++k) theory.add("gd_" + p2(e), {0.01 * k, garzo_dufty_over_enskog(0.01 * k, e)});
      p.curves.push_back(
          line_curve(theory_file, "gd_" + p2(e), fmt::format("Garzo-Dufty, e = {:.2f}", e), color, "dashed"));
    }
    ++color;
  }
  for (const double phi : c.study.phis) {
    if (phi > c.study.hard_max_phi + 1e-9) continue;
    const auto v = viscosity_of(c.results, green_kubo_name("hard", phi), "viscosity_green_kubo");
    if (!v.eta.ok()) {
      missing_text += fmt::format("hard Green-Kubo phi = {:.2f}: {}; ", phi, v.error);
      if (phi <= 0.3 + 1e-9) dilute_elastic.missing();
      continue;
    }
    const auto r = v.over_enskog();
    table.add("hard_green_kubo", {phi, r.mean, r.err});
    if (phi <= 0.3 + 1e-9) dilute_elastic.add(r.mean - 1.0, r.err);
    const auto sheared = viscosity_of(c.results, hard_sheared_name(1.0, phi));
    if (!sheared.eta.ok()) continue;
    (phi <= 0.4 + 1e-9 ? methods : dense_methods).add(sheared.over_enskog(), r, phi, "");
  }
  p.curves.push_back(line_curve(file, "hard_green_kubo", "hard, Green-Kubo, e = 1", color, "errorbars"));
  table.write(c.dir / file);
  theory.write(c.dir / theory_file);
  FigureReport r = draw_report(
      c.dir, Figure{1, {p}}, "The shear viscosity against phi",
      fmt::format("N = 500, random starts, sheared at G = min(0.05, 1 / L): soft spheres (K = 7e4, dt = 1e-4) "
                  "{} + {} time units at every phi, hard spheres {} time units up to phi = {} (x (0.3/phi) up to 3 "
                  "in dilute gases); elastic ones rescaled, inelastic ones driven by random acceleration; eta = "
                  "-<P_xy> / G. Elastic hard spheres also unsheared and undriven, by Green-Kubo. Enskog and "
                  "Garzo-Dufty at each run's measured T.",
                  c.study.equilibration, c.study.time, c.study.hard_time, c.study.hard_max_phi));
  const auto verdict_of = [](const Agreement& a) {
    const int agree = a.agree, compared = a.compared;
    return compared > 0 && agree == compared       ? Verdict::reproduced
           : compared > 0 && agree >= compared - 1 ? Verdict::partly
                                                   : Verdict::not_reproduced;
  };
  r.findings.push_back(
      {"elastic spheres (soft and hard sheared, hard Green-Kubo) have Enskog's viscosity within 10 % "
       "up to phi = 0.3",
       dilute_elastic.summary(), dilute_elastic.verdict()});
  r.findings.push_back(
      {"two methods, one viscosity: elastic hard spheres sheared (Lees-Edwards) and unsheared "
       "(Green-Kubo) agree within 3 combined standard errors up to phi = 0.4",
       fmt::format("{} of {} agree; sheared - Green-Kubo: {}", methods.agree, methods.compared, methods.text),
       verdict_of(methods)});
  r.findings.push_back(
      {"two models, one viscosity: sheared soft (K = 7e4) and hard spheres agree within 3 combined "
       "standard errors at every phi and e",
       fmt::format("{} of {} agree; soft - hard: {}", models.agree, models.compared, models.text), verdict_of(models)});
  r.findings.push_back(
      {"dense elastic gases (phi >= 0.4): the measured eta / eta_Enskog (molecular dynamics finds "
       "it above 1 there, from correlated collisions, since Alder, Gass & Wainwright 1970); above "
       "phi = 0.4 Green-Kubo and Lees-Edwards part: the stress correlations outlast the Green-Kubo "
       "window and the shear rate is no longer small against the structural relaxation",
       (dense_text.empty() ? std::string("(no point)") : dense_text) +
           (dense_methods.text.empty() ? std::string() : " hard sheared - Green-Kubo: " + dense_methods.text),
       Verdict::shown});
  r.findings.push_back(
      {"inelastic spheres driven by random acceleration follow Garzo & Dufty's viscosity at the measured T within "
       "10 % up to phi = 0.4 (eta / eta_GD below; denser, the excess the elastic gas shows too)",
       inelastic.summary() + ": " + inelastic_text, inelastic.verdict()});
  if (!missing_text.empty()) r.note = "Points without a viscosity: " + missing_text;
  return r;
}

FigureReport transport_plateau(const TransportContext& c) {
  const std::string file = "data/fig02.csv";
  LongTable table({"G", "eta_over_enskog", "err"});
  Panel p{fmt::format("eta against the shear rate at phi = {:.2f}", c.study.plateau_phi),
          "shear rate G",
          "eta / eta(Enskog)",
          true,
          false,
          "",
          "",
          "bottom left",
          {}};
  std::string text;
  int within = 0, count = 0;
  int color = 1;
  for (const double e : c.study.plateau_e) {
    std::vector<std::pair<double, std::string>> rates;
    for (const double g : c.study.plateau_rates) rates.emplace_back(g, plateau_name(e, g));
    const double base_rate = 0.05;
    rates.emplace_back(base_rate, sheared_name(e, c.study.plateau_phi));
    std::sort(rates.begin(), rates.end());
    const auto base = viscosity_of(c.results, sheared_name(e, c.study.plateau_phi)).over_enskog();
    const std::string series = "e=" + p2(e);
    for (const auto& [g, name] : rates) {
      const auto v = viscosity_of(c.results, name);
      if (!v.eta.ok()) {
        text += fmt::format("e = {:.2f}, G = {}: {}; ", e, g, v.error);
        continue;
      }
      const auto r = v.over_enskog();
      table.add(series, {g, r.mean, r.err});
      text += fmt::format("e = {:.2f}, G = {}: {} (T = {:.3f}); ", e, g, pm(r), v.temperature);
      if (g != base_rate && base.ok()) {
        ++count;
        within += std::abs(r.mean - base.mean) <= 3.0 * std::hypot(r.err, base.err) ? 1 : 0;
      }
    }
    p.curves.push_back(line_curve(file, series, fmt::format("e = {:.2f}", e), color++, "errorbars"));
  }
  table.write(c.dir / file);
  FigureReport r = draw_report(
      c.dir, Figure{2, {p}}, "The Newtonian plateau",
      fmt::format("phi = {:.2f}, N = 500, soft spheres as in Fig 1; G = 0.05 is Fig 1's point.", c.study.plateau_phi));
  r.findings.push_back(
      {fmt::format("eta does not depend on G from {} to {} (the Newtonian plateau that Fig 1's G = 0.05 lies on): "
                   "every rate within 3 combined standard errors of G = 0.05",
                   c.study.plateau_rates.front(), c.study.plateau_rates.back()),
       fmt::format("{} of {} within; {}", within, count, text),
       count > 0 && within == count ? Verdict::reproduced : Verdict::not_reproduced});
  return r;
}

FigureReport transport_green_kubo(const TransportContext& c) {
  const std::string file = "data/fig03.csv";
  LongTable table({"tau", "eta", "err"});
  const double phi = c.study.plateau_phi;
  Panel p{fmt::format("Green-Kubo integrals and the sheared value, phi = {:.2f}, e = 1", phi),
          "correlation time tau",
          "eta (reduced units)",
          false,
          false,
          "",
          "",
          "bottom right",
          {}};
  const auto sheared = viscosity_of(c.results, sheared_name(1.0, phi));
  std::string text;
  std::vector<Estimate> values;
  int color = 1;
  for (const std::string model : {"soft", "hard"}) {
    const std::string name = green_kubo_name(model, phi);
    const auto v = viscosity_of(c.results, name, "viscosity_green_kubo");
    const auto dir = c.results.dir(name);
    if (!v.eta.ok() || dir.empty()) {
      text += fmt::format("{} Green-Kubo: {}; ", model, v.error);
      continue;
    }
    const CsvTable running(dir / "green_kubo.csv");
    const auto& tau = running.column("tau");
    const auto& eta = running.column("eta");
    const std::size_t stride = std::max<std::size_t>(1, tau.size() / 400);
    for (std::size_t k = 0; k < tau.size(); k += stride) table.add(model, {tau[k], eta[k], 0.0});
    p.curves.push_back(line_curve(file, model, model + " spheres, Green-Kubo", color++, "lines"));
    values.push_back(v.eta);
    text += fmt::format("{} Green-Kubo {} (Enskog {:.4f}); ", model, pm(v.eta, 4), v.enskog);
  }
  if (sheared.eta.ok()) {
    for (const double tau : {0.0, 1e9}) table.add("lees_edwards", {tau, sheared.eta.mean, sheared.eta.err});
    p.curves.push_back(Curve{file, "lees_edwards", "soft, Lees-Edwards", "lines", 2, 3, 4, color});
    text += fmt::format("soft Lees-Edwards {}", pm(sheared.eta, 4));
  }
  table.write(c.dir / file);
  FigureReport r =
      draw_report(c.dir, Figure{3, {p}}, "Two routes to one viscosity",
                  fmt::format("phi = {:.2f}, e = 1, N = 500: soft spheres unsheared over {} time units sampled "
                              "every 10 steps, hard spheres over {} time units; the integral's plateau from "
                              "8 blocks. Lees-Edwards as in Fig 1.",
                              phi, c.study.time, c.study.hard_time));
  int agree = 0;
  for (const auto& v : values) {
    agree += sheared.eta.ok() && std::abs(v.mean - sheared.eta.mean) <= 3.0 * std::hypot(v.err, sheared.eta.err);
  }
  r.findings.push_back(
      {"the Green-Kubo viscosity of the unsheared gas equals the Lees-Edwards one within 3 combined "
       "standard errors (two independent methods, one number)",
       text,
       values.size() == 2 && agree == 2 ? Verdict::reproduced
       : agree >= 1                     ? Verdict::partly
                                        : Verdict::not_reproduced});
  return r;
}

FigureReport transport_closure(const TransportContext& c, nlohmann::json& closure) {
  std::vector<std::vector<double>> design;
  std::vector<double> y, sigma, phis, es;
  std::vector<Estimate> measured;  // eta / eta_Enskog, for the figure
  for (const double e : c.study.restitutions) {
    for (const double phi : c.study.phis) {
      if (phi > c.study.hard_max_phi + 1e-9 || phi < closure_min_phi - 1e-9) continue;
      const auto v = viscosity_of(c.results, hard_sheared_name(e, phi));
      if (!v.eta.ok()) continue;
      const auto r = v.over_garzo_dufty();
      design.push_back(closure_basis(phi, e));
      y.push_back(r.mean);
      sigma.push_back(r.err);
      measured.push_back(v.over_enskog());
      phis.push_back(phi);
      es.push_back(e);
    }
  }
  const std::string title = "The fitted viscosity closure (closure.json)";
  const std::string conditions = fmt::format(
      "Weighted least squares over Fig 1's sheared hard-sphere points (smooth hard spheres, the "
      "particles of the kinetic theory): {}.",
      closure_form);
  if (design.size() <= closure_basis(0.3, 1.0).size()) {
    FigureReport r;
    r.title = title;
    r.conditions = conditions;
    r.findings.push_back({"a closure eta = eta_Enskog f(phi, e) fitted to the measured viscosities",
                          fmt::format("only {} points: no fit", design.size()), Verdict::not_reproduced});
    return r;
  }
  const auto fit = analysis::fit_linear(design, y, sigma, "closure.basis");
  const std::string file = "data/fig07.csv";
  LongTable table({"phi", "eta_over_enskog", "err"});
  Panel p{"the closure (lines) and the measured viscosities",
          "packing fraction phi",
          "eta / eta(Enskog)",
          false,
          false,
          "[0:0.6]",
          "",
          "top left",
          {}};
  int color = 1;
  for (const double e : c.study.restitutions) {
    const std::string series = "e=" + p2(e);
    for (std::size_t i = 0; i < y.size(); ++i) {
      if (es[i] == e) table.add("measured_" + series, {phis[i], measured[i].mean, measured[i].err});
    }
    for (int k = 10; k <= 50; ++k)  // the validity range
      table.add("closure_" + series, {0.01 * k, closure_value(fit.coefficients, 0.01 * k, e), 0.0});
    p.curves.push_back(
        line_curve(file, "measured_" + series, fmt::format("measured, e = {:.2f}", e), color, "errorbars"));
    p.curves.push_back(line_curve(file, "closure_" + series, fmt::format("closure, e = {:.2f}", e), color, "lines"));
    ++color;
  }
  table.write(c.dir / file);
  FigureReport r = draw_report(c.dir, Figure{7, {p}}, title, conditions);
  nlohmann::json entry = analysis::to_json(fit);
  entry["form"] = closure_form;
  entry["eta_Enskog"] =
      "(1 + 8/5 phi g0)^2 / g0 + 768/(25 pi) phi^2 g0 times 5/(16 d^2) sqrt(m T / pi), g0 of "
      "Carnahan-Starling, T the granular temperature";
  entry["validity"] = {
      {"phi", {*std::min_element(phis.begin(), phis.end()), *std::max_element(phis.begin(), phis.end())}},
      {"e", {*std::min_element(es.begin(), es.end()), *std::max_element(es.begin(), es.end())}},
      {"shear_rate", "G = min(0.05, 1 / L) at N = 500, small against the collision frequency from phi = 0.1"},
      {"n_particles", 500},
      {"model",
       "hard spheres (event-driven), sheared (Lees-Edwards), random acceleration for e < 1 and rescaling for e = 1 "
       "(each point's config.toml under runs/)"}};
  nlohmann::json data = nlohmann::json::array();
  for (std::size_t i = 0; i < y.size(); ++i) {
    data.push_back({{"phi", phis[i]}, {"e", es[i]}, {"eta_over_eta_GD", y[i]}, {"stderr", sigma[i]}});
  }
  entry["data"] = std::move(data);
  std::string coefficients;
  for (std::size_t j = 0; j < fit.coefficients.size(); ++j) {
    coefficients += fmt::format("c{} = {:.4g} ± {:.2g}; ", j, fit.coefficients[j], fit.standard_errors[j]);
  }
  // The form's misfit as a user meets it: the closure against each point, relative.
  const RelativeMisfit misfit = relative_misfit(fit.residuals, y);
  entry["misfit"] = {{"rms_relative", misfit.rms},
                     {"max_relative", misfit.worst},
                     {"max_at", {{"phi", phis[misfit.worst_at]}, {"e", es[misfit.worst_at]}}}};
  closure["viscosity"] = entry;
  // Pooled over replicas the form misfits beyond the errors of many runs, though within
  // those of one quick run (docs/transport.md). A closure within 2 % rms of its points is
  // still usable, so that grades partly rather than not.
  r.findings.push_back(
      {"a closure eta = eta_Enskog f(phi, e) describes every measured viscosity within its error "
       "(chi^2/dof at most 2; partly: within 2 % rms)",
       fmt::format("{} points: {}chi^2/dof = {:.3g}; misfit {:.2f} % rms, at most {:.2f} % (phi = {}, e = {}); "
                   "f(0.3, 1) = {:.4f}, f(0.3, 0.8) = {:.4f}",
                   y.size(), coefficients, fit.reduced_chi_squared, 100.0 * misfit.rms, 100.0 * misfit.worst,
                   phis[misfit.worst_at], es[misfit.worst_at], closure_value(fit.coefficients, 0.3, 1.0),
                   closure_value(fit.coefficients, 0.3, 0.8)),
       closure_verdict(fit.reduced_chi_squared, misfit.rms)});
  return r;
}

}  // namespace enskog::reproduce::detail

// The figures of the closures: Fig. 10 (y against phi for four restitutions, against eq 30
// with the Carnahan-Starling and Ma-Ahmadi g0), Fig. 11 (y with weak cohesion) and Figs
// 12-13 (the cohesive part y3 against powers of phi, and the closure y3 = sum C_i phi^i
// written to closure.json).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "enskog/analysis/cohesion_closure.hpp"
#include "enskog/analysis/power_fit.hpp"
#include "enskog/contact/hamaker.hpp"
#include "enskog/reproduce/ye2005_figures.hpp"
#include "enskog/serial/csv_table.hpp"
#include "enskog/theory/radial_distribution.hpp"

namespace enskog::reproduce::detail {

FigureReport figure10(const Context& c) {
  const std::string file = "data/fig10.csv";
  const std::string theory_file = "data/fig10_theory.csv";
  LongTable table({"phi", "y", "y_err"});
  LongTable theory({"phi", "y"});
  std::string cs_text;
  std::string ma_text;
  int cs_count = 0;
  int cs_good = 0;
  int dense_count = 0;
  int ma_better = 0;
  int color = 1;
  Panel p{"y against phi for four e (eq 30: lines CS, dashed MA, as the paper)",
          "packing fraction phi",
          "y",
          false,
          false,
          "[0:0.65]",
          "",
          "top left",
          {}};
  for (const double e : c.study.fig10_e) {
    const std::string series = "e=" + p2(e);
    double worst_cs = 0.0;
    for (const double phi : c.study.phis) {
      const auto y = c.results.get(fmt::format("fig10/e={}_phi={}", p2(e), p2(phi)));
      if (!y.ok()) continue;
      table.add(series, {phi, y.mean, y.err});
      const double dev_cs = y.mean / eq30("carnahan_starling", phi, e) - 1.0;
      const double dev_ma = y.mean / eq30("ma_ahmadi", phi, e) - 1.0;
      if (phi <= 0.5 + 1e-9) {
        worst_cs = std::max(worst_cs, std::abs(dev_cs));
        ++cs_count;
        cs_good += std::abs(dev_cs) <= 0.05 ? 1 : 0;
      } else {
        ++dense_count;
        ma_better += std::abs(dev_ma) < std::abs(dev_cs) ? 1 : 0;
        ma_text += fmt::format("e = {:.2f}, phi = {:.2f}: {} vs CS, {} vs MA; ", e, phi, pct(dev_cs), pct(dev_ma));
      }
    }
    cs_text += fmt::format("e = {:.2f}: largest |y/y_CS - 1| for phi <= 0.5 {:.1f} %; ", e, 100.0 * worst_cs);
    for (int k = 1; k <= 60; ++k) {
      const double phi = 0.01 * k;
      theory.add("MA_" + series, {phi, eq30("ma_ahmadi", phi, e)});
      theory.add("CS_" + series, {phi, eq30("carnahan_starling", phi, e)});
    }
    p.curves.push_back(points_curve(file, series, "e = " + p2(e), color));
    p.curves.push_back(line_curve(theory_file, "CS_" + series, "", color));
    p.curves.push_back(line_curve(theory_file, "MA_" + series, "", color++, "dashed"));
  }
  table.write(c.dir / file);
  theory.write(c.dir / theory_file);
  FigureReport r =
      draw_figure(c, Figure{10, {p}}, "y against phi for four restitution coefficients, against eq 30",
                  fmt::format("Random start, K = 7e4, A = 0, T = 1, N = 500; rescaling below phi = 0.45, random "
                              "acceleration from 0.45 (elastic e = 1: rescaling throughout); {} + {} time units.",
                              c.study.equilibration, c.study.time));
  r.findings.push_back({"eq 30 with Carnahan-Starling holds up to phi ~ 0.5 (criterion: within 5 %)",
                        cs_text + fmt::format("{} of {} points within 5 %", cs_good, cs_count),
                        cs_good == cs_count && cs_count > 0 ? Verdict::reproduced
                        : cs_good * 4 >= cs_count * 3       ? Verdict::partly
                                                            : Verdict::not_reproduced});
  r.findings.push_back({"above phi ~ 0.55 Ma-Ahmadi describes y better than Carnahan-Starling",
                        ma_text + fmt::format("MA closer at {} of {} points", ma_better, dense_count),
                        dense_count > 0 && ma_better == dense_count       ? Verdict::reproduced
                        : ma_better * 2 >= dense_count && dense_count > 0 ? Verdict::partly
                                                                          : Verdict::not_reproduced});
  // Rescaled inelastic points whose y drifts down during the measurement: the same
  // breakdown of rescaling as in Figs 5 and 7, which random acceleration does not show.
  std::string drifting;
  for (const double e : c.study.fig10_e) {
    for (const double phi : c.study.phis) {
      if (e >= 1.0 || fig10_driver(phi, e) != "rescale") continue;
      const auto dir = c.results.dir(fmt::format("fig10/e={}_phi={}", p2(e), p2(phi)));
      if (dir.empty()) continue;
      const CsvTable ts(dir / "timeseries.csv");
      const double t_end = ts.column("t").back();
      const double t0 = c.study.equilibration;
      const auto first = window_mean(ts, t0, t0 + 0.25 * (t_end - t0));
      const auto last = window_mean(ts, t_end - 0.25 * (t_end - t0), t_end);
      if (!first.ok() || !last.ok()) continue;
      const auto [change, sigma] = relative_change(first, last);
      if (-change > 3.0 * sigma) {
        drifting += fmt::format("e = {:.2f}, phi = {:.2f}: {}; ", e, phi, pct(change));
      }
    }
  }
  if (!drifting.empty()) {
    r.note =
        "With rescaling, these inelastic points drift down during the measurement (last quarter against the "
        "first, more than 3 standard errors): " +
        drifting +
        "the breakdown of rescaling of Figs 5 and 7 (energy going into a collective flow), which lowers their "
        "y below eq 30; the random-acceleration points (phi >= 0.45) stay on it.";
  }
  return r;
}

FigureReport figure11(const Context& c) {
  const std::string file = "data/fig11.csv";
  const std::string theory_file = "data/fig11_theory.csv";
  LongTable table({"phi", "y", "y_err"});
  LongTable theory({"phi", "y"});
  std::string evidence;
  double worst = 0.0;
  bool complete = true;
  ToleranceCheck check(0.03);
  for (const double phi : c.study.phis) {
    const auto base = c.results.get(fmt::format("fig10/e=1.00_phi={}", p2(phi)));
    if (base.ok()) table.add("A=0", {phi, base.mean, base.err});
    for (const double a : {3.0e-12, 3.0e-10}) {
      const auto y = c.results.get(fmt::format("fig11/A={:.0e}_phi={}", a, p2(phi)));
      if (!y.ok() || !base.ok()) {
        complete = false;
        continue;
      }
      table.add(fmt::format("A={:.0e}", a), {phi, y.mean, y.err});
      const double change = y.mean / base.mean - 1.0;
      const double sigma = std::hypot(y.err / base.mean, base.err * y.mean / (base.mean * base.mean));
      worst = std::max(worst, std::abs(change));
      check.add(change, sigma);
      evidence += fmt::format("phi = {:.2f}, A = {:.0e}: {} ± {:.1f} %; ", phi, a, pct(change), 100.0 * sigma);
    }
  }
  for (int k = 1; k <= 60; ++k) theory.add("MA", {0.01 * k, eq30("ma_ahmadi", 0.01 * k, 1.0)});
  table.write(c.dir / file);
  theory.write(c.dir / theory_file);
  Panel p{
      "y against phi with cohesion, e = 1", "packing fraction phi", "y", false, false, "[0:0.65]", "", "top left", {}};
  p.curves = {line_curve(theory_file, "MA", "eq 30, Ma-Ahmadi", 7), points_curve(file, "A=0", "A = 0", 1),
              points_curve(file, "A=3e-12", "A = 3e-12", 2), points_curve(file, "A=3e-10", "A = 3e-10", 3)};
  FigureReport r =
      draw_figure(c, Figure{11, {p}}, "y with weak cohesion",
                  fmt::format("Random start, e = 1, T = 1, K = 7e4, rescaling, vdW outer range 0.2 (0.1 d); A = 0 "
                              "from Fig. 10 (same start and seed); {} + {} time units.",
                              c.study.equilibration, c.study.time));
  r.findings.push_back({"the two Hamaker constants change y only slightly (criterion: within 3 % of A = 0)",
                        evidence + fmt::format("largest |y(A)/y(0) - 1| {:.2f} %; ", 100.0 * worst) + check.summary(),
                        complete ? check.verdict() : Verdict::not_reproduced});
  return r;
}

namespace {

// Figs 12-13 and closure.json: y3 against phi^k with straight-line fits, and the closure
// y3 = sum C_i phi^i.
FigureReport figure_cohesion(const Context& c, int number, double hamaker, nlohmann::json& closures,
                             std::vector<double>& y3_means) {
  const std::string file = fmt::format("data/fig{:02}.csv", number);
  const std::string fit_file = fmt::format("data/fig{:02}_fits.csv", number);
  LongTable table({"x", "y3", "y3_err", "phi"});
  LongTable fits({"x", "y3"});
  std::vector<double> phi;
  std::vector<double> y3;
  std::vector<double> err;
  for (const double p : c.study.phis) {
    const auto e = c.results.get(fmt::format("fig11/A={:.0e}_phi={}", hamaker, p2(p)), "y_cohesive");
    if (!e.ok()) continue;
    phi.push_back(p);
    y3.push_back(e.mean);
    err.push_back(std::max(e.err, 1e-6 * std::abs(e.mean) + 1e-300));
  }
  y3_means = y3;
  std::vector<Panel> panels;
  std::string linear_text;
  nlohmann::json entry = {
      {"hamaker", hamaker},
      {"phi_range", phi.empty() ? nlohmann::json::array() : nlohmann::json::array({phi.front(), phi.back()})},
      {"phi", phi},
      {"y3", y3},
      {"y3_stderr", err}};
  // The conditions as the runs had them (their config, in summary.json's parameters).
  for (const double p : c.study.phis) {
    const auto* point = c.results.find(fmt::format("fig11/A={:.0e}_phi={}", hamaker, p2(p)));
    if (point == nullptr || !point->summary.contains("parameters")) continue;
    const auto& q = point->summary["parameters"];
    entry["restitution"] = q["contact"]["restitution"];
    entry["stiffness"] = q["contact"]["stiffness"];
    entry["z0"] = q["contact"]["z0"];
    entry["cohesion_range"] = q["contact"]["cohesion_range"];
    entry["temperature"] = q["drive"]["temperature"];
    entry["drive"] = q["drive"]["kind"];
    entry["n_particles"] = q["system"]["n_particles"];
    entry["dt"] = q["run"]["dt"];
    break;
  }
  for (int k = 1; k <= 4; ++k) {
    std::vector<double> x;
    for (const double p : phi) x.push_back(std::pow(p, k));
    const std::string series = fmt::format("phi^{}", k);
    for (std::size_t i = 0; i < x.size(); ++i) table.add(series, {x[i], y3[i], err[i], phi[i]});
    Panel panel{fmt::format("y3 against phi^{}", k),
                k == 1 ? "phi" : fmt::format("phi^{}", k),
                "y3",
                false,
                false,
                "",
                "",
                "bottom left",
                {}};
    // Tight x range: the measured points and a margin of 3 % of their span.
    if (x.size() >= 2) {
      const double margin = 0.03 * (x.back() - x.front());
      panel.xrange = fmt::format("[{:.6g}:{:.6g}]", x.front() - margin, x.back() + margin);
    }
    panel.curves.push_back(points_curve(file, series, "measured", 1));
    if (x.size() >= 3) {
      const double powers[2] = {0.0, 1.0};
      const auto fit = analysis::fit_powers(x, y3, err, powers);
      for (int s = 0; s <= 20; ++s) {
        const double xx = x.front() + (x.back() - x.front()) * s / 20.0;
        fits.add(series, {xx, analysis::evaluate(fit, xx)});
      }
      panel.curves.push_back(line_curve(fit_file, series, "weighted linear fit", 2));
      linear_text += fmt::format("y3 = a + b phi^{}: chi2/dof = {:.3g}; ", k, fit.reduced_chi_squared);
      entry["linear_fits"][series] = analysis::to_json(fit, "y3", series);
    }
    panels.push_back(std::move(panel));
  }
  std::string closure_text = "(too few points)";
  if (phi.size() > c.fit_powers.size()) {
    const auto fit = analysis::fit_powers(phi, y3, err, c.fit_powers);
    entry["closure"] = analysis::to_json(fit, "y3", "phi");
    entry["reduced_chi_squared"] = entry["closure"]["reduced_chi_squared"];
    entry["recommended"] = false;
    closure_text = analysis::form(fit, "y3", "phi") + ": ";
    for (std::size_t i = 0; i < fit.powers.size(); ++i) {
      closure_text += fmt::format("C{} = {:.4g} ± {:.2g} (scaled {:.2g}); ", fit.powers[i], fit.coefficients[i],
                                  fit.standard_errors[i], fit.scaled_standard_errors[i]);
    }
    closure_text += fmt::format("chi2/dof = {:.3g}", fit.reduced_chi_squared);
  }
  // Beyond the paper: y3 in proportion to the density of pairs at contact, phi g0(phi)
  // (as y1 = 4 phi g0), one coefficient per g0 closure; fitted where the closure is defined.
  std::string contact_text;
  for (const std::string closure : {"carnahan_starling", "ma_ahmadi"}) {
    std::vector<double> x;
    std::vector<double> yy;
    std::vector<double> ee;
    for (std::size_t i = 0; i < phi.size(); ++i) {
      x.push_back(phi[i] * theory::contact_value(closure, phi[i]).value);
      yy.push_back(y3[i]);
      ee.push_back(err[i]);
    }
    if (x.size() < 2) continue;
    const double one[1] = {1.0};
    const auto fit = analysis::fit_powers(x, yy, ee, one);
    auto j = analysis::to_json(fit, "y3", "phi g0");
    j["g0"] = closure;
    entry["contact_forms"].push_back(j);
    contact_text += fmt::format("y3 = C phi g0_{}: C = {:.4g} ± {:.2g}, chi2/dof = {:.3g}; ", closure,
                                fit.coefficients[0], fit.standard_errors[0], fit.reduced_chi_squared);
  }
  closures.push_back(entry);
  table.write(c.dir / file);
  fits.write(c.dir / fit_file);
  FigureReport r =
      draw_figure(c, Figure{number, panels},
                  fmt::format("The cohesive part y3 against phi, phi^2, phi^3, phi^4 (A = {:.0e})", hamaker),
                  "The runs of Fig. 11; y3 from the vdW part of the virial (eq 28); weighted least squares with the "
                  "block-averaging standard errors (closure.json).");
  const bool negative = !y3.empty() && std::all_of(y3.begin(), y3.end(), [](double v) { return v < 0.0; });
  bool growing = y3.size() >= 2;
  for (std::size_t i = 1; i < y3.size(); ++i)
    growing = growing && y3[i] < y3[i - 1] + 2.0 * std::hypot(err[i], err[i - 1]);
  std::string values;
  for (std::size_t i = 0; i < y3.size(); ++i) values += fmt::format("{:.2f}: {:.3e}; ", phi[i], y3[i]);
  r.findings.push_back({"y3 < 0 at every phi", values, negative ? Verdict::reproduced : Verdict::not_reproduced});
  r.findings.push_back({"|y3| grows with phi", growing ? "monotone within 2 standard errors" : "not monotone",
                        growing ? Verdict::reproduced : Verdict::not_reproduced});
  r.findings.push_back({hamaker < 1e-11 ? "the paper fits y3 = C1 phi^3 - C2 phi^4 (eq 32)"
                                        : "the paper finds y3 close to linear in phi or phi^2",
                        closure_text + "; " + linear_text, Verdict::shown});
  r.findings.push_back(
      {"beyond the paper: y3 in proportion to the contact-pair density phi g0(phi)", contact_text, Verdict::shown});
  return r;
}

// The measured y3 of Fig. 11's cohesive runs up to phi_max, with the conditions of each
// run (its config and its measured T), for the closure from contacts.
std::vector<analysis::CohesionPoint> cohesion_points(const Context& c, double hamaker, double phi_max,
                                                     analysis::CohesionMaterial& material) {
  std::vector<analysis::CohesionPoint> points;
  for (const double p : c.study.phis) {
    const std::string name = fmt::format("fig11/A={:.0e}_phi={}", hamaker, p2(p));
    const auto* point = c.results.find(name);
    const auto e = c.results.get(name, "y_cohesive");
    if (p > phi_max + 1e-12 || point == nullptr || !e.ok() || !point->summary.contains("parameters")) continue;
    const auto& q = point->summary["parameters"]["contact"];
    material.cohesion_range = q["cohesion_range"].get<double>();
    material.length_factor = hamaker_length_factor(q["hamaker_convention"].get<std::string>());
    analysis::CohesionPoint cp;
    cp.phi = p;
    cp.hamaker = q["hamaker"].get<double>();
    cp.temperature = point->summary["T"]["mean"].get<double>();
    cp.stiffness = q["stiffness"].get<double>();
    cp.restitution = q["restitution"].get<double>();
    cp.z0 = q["z0"].get<double>();
    cp.y3 = e.mean;
    cp.y3_err = std::max(e.err, 1e-6 * std::abs(e.mean) + 1e-300);
    points.push_back(cp);
  }
  return points;
}

// Beyond the paper: y3 from the contacts and the tail of eq 28 (no fitted coefficient),
// then with a fitted correction c0 + c1 phi + ... over the fluid (phi <= 0.45, below freezing,
// where the Carnahan-Starling g0 holds). The recommended closure is the one of lowest
// degree with chi^2/dof <= 2, else the one with the lowest chi^2/dof.
Finding contact_closure(const Context& c, nlohmann::json& closures) {
  constexpr double kFluidPhiMax = 0.45;  // below freezing (0.494): the fluid branch of g0
  analysis::CohesionMaterial material;
  std::vector<analysis::CohesionPoint> points;
  for (const double hamaker : {3.0e-12, 3.0e-10})
    for (const auto& p : cohesion_points(c, hamaker, kFluidPhiMax, material)) points.push_back(p);
  std::string text = "measured / predicted y3 with no fitted coefficient: ";
  for (const auto& p : points) {
    const double predicted =
        analysis::contact_model_y3(material, p.phi, p.hamaker, p.temperature, p.stiffness, p.z0, p.restitution, 1.0);
    text += fmt::format("A = {:.0e}, phi = {:.2f}: {:.3f} ± {:.3f}; ", p.hamaker, p.phi, p.y3 / predicted,
                        p.y3_err / std::abs(predicted));
  }
  if (points.size() < 3) return {"beyond the paper: y3 from contacts", text + "(too few points)", Verdict::shown};
  std::vector<nlohmann::json> entries;
  int recommended = -1;
  double best = std::numeric_limits<double>::infinity();
  int best_index = 0;
  for (int degree = 0; degree <= 2; ++degree) {
    const auto closure = analysis::fit_cohesion_closure(points, degree, material);
    nlohmann::json j = analysis::to_json(closure);
    j["source"] = "enskog reproduce ye2005: Fig. 11's cohesive runs with phi <= 0.45";
    entries.push_back(j);
    const double chi = closure.fit.reduced_chi_squared;
    if (recommended < 0 && chi <= 2.0) recommended = degree;
    if (chi < best) best = chi, best_index = degree;
    text += fmt::format("; degree {}: c = [", degree);
    for (std::size_t k = 0; k < closure.coefficients.size(); ++k)
      text += fmt::format("{}{:.4g} ± {:.2g}", k ? ", " : "", closure.coefficients[k], closure.fit.standard_errors[k]);
    text += fmt::format("], chi2/dof = {:.3g}", chi);
  }
  if (recommended < 0) recommended = best_index;
  for (int degree = 0; degree < static_cast<int>(entries.size()); ++degree) {
    entries[degree]["recommended"] = degree == recommended;
    closures.push_back(entries[degree]);
  }
  text += fmt::format("; recommended: degree {} (closure.json, `enskog export closure`)", recommended);
  return {"beyond the paper: y3 from the contacts (omega t_c / 2 per particle) and the tail of eq 28", text,
          Verdict::shown};
}

}  // namespace

std::vector<FigureReport> figures_cohesion(const Context& c, nlohmann::json& closures) {
  std::vector<double> y3_weak;
  std::vector<double> y3_strong;
  std::vector<FigureReport> figures;
  figures.push_back(figure_cohesion(c, 12, 3.0e-12, closures, y3_weak));
  figures.push_back(figure_cohesion(c, 13, 3.0e-10, closures, y3_strong));
  // |y3| grows with A: the ratio of the two cohesive parts at equal phi.
  std::string text;
  bool grows = !y3_weak.empty() && y3_weak.size() == y3_strong.size();
  for (std::size_t i = 0; i < y3_weak.size() && i < y3_strong.size(); ++i) {
    grows = grows && std::abs(y3_strong[i]) > std::abs(y3_weak[i]);
    text += fmt::format("{:.3g}; ", y3_strong[i] / y3_weak[i]);
  }
  figures.back().findings.push_back({"|y3| grows with A (y3(A = 3e-10) / y3(A = 3e-12) at each phi)", text,
                                     grows ? Verdict::reproduced : Verdict::not_reproduced});
  figures.back().findings.push_back(contact_closure(c, closures));
  return figures;
}

}  // namespace enskog::reproduce::detail

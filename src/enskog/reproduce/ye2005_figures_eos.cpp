// The figures of the equation of state and of restitution: Figs 1-2 (our implementation of
// the van der Waals force and potential, eqs 16-23), Fig. 3 (soft and hard spheres against
// Carnahan-Starling, and the fluid-solid transition) and Fig. 4 (y(e) / y(1) of a dilute
// system against (1 + e)/2, eq 30).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "enskog/contact/hamaker.hpp"
#include "enskog/core/units.hpp"
#include "enskog/reproduce/ye2005_figures.hpp"
#include "enskog/theory/radial_distribution.hpp"
#include "enskog/theory/solid_eos.hpp"

namespace enskog::reproduce::detail {

FigureReport figure_vdw(const Context& c, int number) {
  // Figs 1 and 2: the force and potential of our Hamaker implementation against Z.
  LongTable table({"Z", "force_magnitude", "potential_magnitude"});
  for (const double a : {3.0e-12, 3.0e-10}) {
    const HamakerCohesion law{a, units::diameter, 8.0e-6, 0.2};
    for (int k = 0; k <= 200; ++k) {
      const double z = std::pow(10.0, -7.0 + 6.2 * k / 200.0);  // 1e-7 .. 0.16
      table.add(fmt::format("A={:.0e}", a), {z, std::abs(law.force(z)), std::abs(law.potential(z))});
    }
  }
  const std::string file = fmt::format("data/fig{:02}.csv", number);
  table.write(c.dir / file);
  const bool force = number == 1;
  Panel p;
  p.title = force ? "van der Waals force (eqs 16-17)" : "van der Waals potential (eqs 18-19, integrated force)";
  p.xlabel = "surface distance Z (reduced units; Z0 = 8e-6)";
  p.ylabel = force ? "|F| (reduced units)" : "|U| (reduced units)";
  p.log_x = p.log_y = true;
  p.key = "top right";
  for (int k = 0; k < 2; ++k) {
    Curve curve = line_curve(file, k == 0 ? "A=3e-12" : "A=3e-10", k == 0 ? "A = 3e-12" : "A = 3e-10", k + 1);
    curve.y_column = force ? 3 : 4;
    p.curves.push_back(curve);
  }
  FigureReport r = draw_figure(
      c, Figure{number, {p}}, force ? "van der Waals force against the surface distance" : "van der Waals potential",
      "Eqs 16-19 as implemented (HamakerCohesion), d = 2, Z0 = 8e-6, outer range 0.2 (0.1 d).");
  const HamakerCohesion weak{3.0e-12, units::diameter, 8.0e-6, 0.2};
  const HamakerCohesion strong{3.0e-10, units::diameter, 8.0e-6, 0.2};
  if (force) {
    const double saturated = 3.0e-12 * 2.0 / (12.0 * 8.0e-6 * 8.0e-6);
    r.findings.push_back(
        {"|F| = A d / (12 Z^2) above Z0 and saturates at A d / (12 Z0^2) below it, also for "
         "overlapping pairs (eq 17)",
         fmt::format("A = 3e-12: |F(Z0/10)| = {:.4e}, |F(-0.001)| = {:.4e}, A d/(12 Z0^2) = {:.4e}; "
                     "|F(1e-3)| / (A d / 12e-6) = {:.6f}",
                     std::abs(weak.force(8e-7)), std::abs(weak.force(-1e-3)), saturated,
                     std::abs(weak.force(1e-3)) / (3e-12 * 2.0 / 12.0e-6)),
         std::abs(std::abs(weak.force(8e-7)) / saturated - 1.0) < 1e-12 ? Verdict::reproduced
                                                                        : Verdict::not_reproduced});
    const double ratio_weak = std::abs(weak.force(0.0)) / (0.005 * 7.0e4 * 2.0);
    const double ratio_strong = std::abs(strong.force(0.0)) / (0.005 * 7.0e4 * 2.0);
    r.findings.push_back(
        {"eq 23: F(vdW)/F(contact) at an overlap of 0.005 d and K = 7e4 is 1.11e-5 (A = 3e-12) and 1.11e-3 "
         "(A = 3e-10)",
         fmt::format("{:.3e} and {:.3e}", ratio_weak, ratio_strong),
         std::abs(ratio_weak / 1.11e-5 - 1.0) < 0.01 && std::abs(ratio_strong / 1.11e-3 - 1.0) < 0.01
             ? Verdict::reproduced
             : Verdict::not_reproduced});
  } else {
    const double w_weak = std::abs(weak.potential(8.0e-6));
    const double w_strong = std::abs(strong.potential(8.0e-6));
    r.findings.push_back({"eqs 21-22: w = |U(Z0)| / T = 6.25e-8 (A = 3e-12) and 6.25e-6 (A = 3e-10) at T = 1",
                          fmt::format("{:.4e} and {:.4e}", w_weak, w_strong),
                          std::abs(w_weak / 6.25e-8 - 1.0) < 1e-6 && std::abs(w_strong / 6.25e-6 - 1.0) < 1e-6
                              ? Verdict::reproduced
                              : Verdict::not_reproduced});
    r.findings.push_back(
        {"the potential is continuous at Z0 and its slope is the saturated force below Z0",
         fmt::format("U(Z0 - 1e-12) - U(Z0 + 1e-12) = {:.2e} (of U(Z0) = {:.3e})",
                     weak.potential(8e-6 - 1e-12) - weak.potential(8e-6 + 1e-12), weak.potential(8e-6)),
         Verdict::shown});
    r.note =
        "The paper's printed eq 19 is not the integral of its eq 17; we use the potential that integrates the "
        "force (docs/theory.md, eq 19), which gives the quoted w either way.";
  }
  return r;
}

FigureReport figure3(const Context& c) {
  const std::string file = "data/fig03.csv";
  const std::string theory_file = "data/fig03_theory.csv";
  LongTable table({"phi", "y", "y_err"});
  LongTable theory({"phi", "y"});
  const std::vector<double> phis = fig3_phis(c.study);
  double worst_soft = 0.0;
  double worst_hard = 0.0;
  ToleranceCheck soft_check(0.02);
  ToleranceCheck hard_check(0.02);
  std::string fluid_text;
  std::string solid_text;
  bool solid_ok = true;
  bool all_ok = true;
  for (const double phi : phis) {
    const auto soft = c.results.get("fig03/soft_phi=" + p2(phi));
    const auto hard = c.results.get("fig03/hard_phi=" + p2(phi));
    if (soft.ok()) table.add("soft", {phi, soft.mean, soft.err});
    if (hard.ok()) table.add("hard", {phi, hard.mean, hard.err});
    all_ok = all_ok && soft.ok() && hard.ok();
    if (phi <= 0.45 + 1e-9) {
      const double cs = cs_y(phi);
      soft_check.add(soft.mean / cs - 1.0, soft.err / cs);
      hard_check.add(hard.mean / cs - 1.0, hard.err / cs);
      fluid_text +=
          fmt::format("phi = {:.2f}: soft {} ± {:.1f} %, hard {} ± {:.1f} %; ", phi, pct(soft.mean / cs - 1.0),
                      100.0 * soft.err / cs, pct(hard.mean / cs - 1.0), 100.0 * hard.err / cs);
      if (soft.ok()) worst_soft = std::max(worst_soft, std::abs(soft.mean / cs - 1.0));
      if (hard.ok()) worst_hard = std::max(worst_hard, std::abs(hard.mean / cs - 1.0));
    } else if (phi >= 0.55 - 1e-9) {
      const double solid = theory::speedy_fcc_z(phi) - 1.0;
      solid_text += fmt::format("phi = {:.2f}: soft {} , hard {} vs solid {:.2f} (CS {:.2f}); ", phi,
                                pct(soft.mean / solid - 1.0), pct(hard.mean / solid - 1.0), solid, cs_y(phi));
      solid_ok = solid_ok && std::abs(soft.mean / solid - 1.0) < 0.05 && std::abs(hard.mean / solid - 1.0) < 0.05 &&
                 soft.mean < cs_y(phi) && hard.mean < cs_y(phi);
    }
  }
  for (int k = 1; k <= 64; ++k) theory.add("CS", {0.01 * k, cs_y(0.01 * k)});
  for (int k = 0; k <= 30; ++k) {
    const double phi = 0.545 + 0.005 * k;
    theory.add("solid", {phi, theory::speedy_fcc_z(phi) - 1.0});
  }
  table.write(c.dir / file);
  theory.write(c.dir / theory_file);
  Panel p{"y against phi, e = 1, FCC start",
          "packing fraction phi",
          "excess compressibility y",
          false,
          false,
          "[0:0.68]",
          "[0:40]",
          "top left",
          {}};
  p.curves = {line_curve(theory_file, "CS", "Carnahan-Starling (eq 29)", 7),
              line_curve(theory_file, "solid", "FCC solid (Speedy 1998)", 3, "dashed"),
              points_curve(file, "soft", "soft spheres, K = 7e4", 1),
              points_curve(file, "hard", "hard spheres (EDMD)", 2)};
  FigureReport r = draw_figure(
      c, Figure{3, {p}}, "Soft and hard spheres against Carnahan-Starling; the fluid-solid transition",
      fmt::format("N = 500, FCC start, e = 1, T = 1, rescaling; soft K = 7e4, dt = 1e-4, {} + {} time units; "
                  "hard spheres {} time units measured.",
                  c.study.equilibration, c.study.time, c.study.hard_time));
  r.findings.push_back(
      {"soft spheres (K = 7e4) follow Carnahan-Starling in the fluid (within 2 % for phi <= 0.45)",
       fluid_text + fmt::format("soft: largest |y/y_CS - 1| {:.2f} %; ", 100.0 * worst_soft) + soft_check.summary(),
       all_ok ? soft_check.verdict() : Verdict::not_reproduced});
  r.findings.push_back({"hard spheres follow Carnahan-Starling in the fluid (within 2 % for phi <= 0.45)",
                        fmt::format("hard: largest |y/y_CS - 1| {:.2f} %; ", 100.0 * worst_hard) + hard_check.summary(),
                        all_ok ? hard_check.verdict() : Verdict::not_reproduced});
  r.findings.push_back(
      {"above melting the FCC start stays solid: y on the solid branch, below the fluid's CS value "
       "(the transition is visible)",
       solid_text + "criterion: within 5 % of the solid branch and below CS",
       solid_ok ? Verdict::reproduced : Verdict::not_reproduced});
  r.note =
      "Soft spheres sit slightly below hard spheres because overlaps shrink the effective diameter "
      "(reference/README.md: 1.5-3 % at K = 7e4, phi = 0.3-0.45).";
  return r;
}

FigureReport figure4(const Context& c) {
  const std::string file = "data/fig04.csv";
  const std::string theory_file = "data/fig04_theory.csv";
  LongTable table({"e", "ratio", "ratio_err", "y", "y_err"});
  LongTable theory({"e", "ratio"});
  std::string evidence[2];
  double worst[2] = {0.0, 0.0};
  ToleranceCheck checks[2] = {ToleranceCheck(0.02), ToleranceCheck(0.02)};
  bool ok[2] = {true, true};
  const std::vector<double>* es[2] = {&c.study.fig4_soft_e, &c.study.fig4_hard_e};
  const char* models[2] = {"soft", "hard"};
  for (int m = 0; m < 2; ++m) {
    const auto elastic = c.results.get(fmt::format("fig04/{}_e=1.00", models[m]));
    for (const double e : *es[m]) {
      const auto y = c.results.get(fmt::format("fig04/{}_e={}", models[m], p2(e)));
      if (!y.ok() || !elastic.ok()) {
        ok[m] = false;
        continue;
      }
      const double ratio = y.mean / elastic.mean;
      const double err = e == 1.0 ? 0.0 : ratio * std::hypot(y.err / y.mean, elastic.err / elastic.mean);
      table.add(models[m], {e, ratio, err, y.mean, y.err});
      const double dev = ratio / theory::inelastic_y_ratio(e) - 1.0;
      worst[m] = std::max(worst[m], std::abs(dev));
      if (e < 1.0) checks[m].add(dev, err / theory::inelastic_y_ratio(e));
      if (e < 1.0) evidence[m] += fmt::format("e = {:.2f}: {:.4f} ± {:.4f} ({}); ", e, ratio, err, pct(dev));
    }
  }
  for (int k = 0; k <= 20; ++k) theory.add("eq30", {0.8 + 0.01 * k, theory::inelastic_y_ratio(0.8 + 0.01 * k)});
  table.write(c.dir / file);
  theory.write(c.dir / theory_file);
  Panel p{"y(e) / y(e = 1) at phi = 0.05",
          "coefficient of restitution e",
          "y(e) / y(1)",
          false,
          false,
          "[0.78:1.02]",
          "",
          "top left",
          {}};
  p.curves = {line_curve(theory_file, "eq30", "(1 + e)/2 (eq 30)", 7), points_curve(file, "soft", "soft spheres", 1),
              points_curve(file, "hard", "hard spheres", 2)};
  FigureReport r =
      draw_figure(c, Figure{4, {p}}, "The effect of e on y in a dilute system",
                  fmt::format("phi = 0.05, N = 500, FCC start, rescaling, T = 1; soft K = 7e4, {} time units; hard {} "
                              "time units (rescaled every 0.1).",
                              c.study.fig4_soft_time, c.study.fig4_hard_time));
  for (int m = 0; m < 2; ++m) {
    r.findings.push_back(
        {fmt::format("{} spheres: y(e)/y(1) within 2 % of (1 + e)/2 for e = 0.8..1.0", models[m]),
         evidence[m] + fmt::format("largest deviation {:.2f} %; ", 100.0 * worst[m]) + checks[m].summary(),
         ok[m] ? checks[m].verdict() : Verdict::not_reproduced});
  }
  return r;
}

}  // namespace enskog::reproduce::detail

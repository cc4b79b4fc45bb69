#include "enskog/reproduce/ye2005.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <thread>

#include "enskog/analysis/power_fit.hpp"
#include "enskog/contact/hamaker.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/units.hpp"
#include "enskog/core/version.hpp"
#include "enskog/io/atomic_file.hpp"
#include "enskog/io/csv_table.hpp"
#include "enskog/measure/block_average.hpp"
#include "enskog/reproduce/plot.hpp"
#include "enskog/reproduce/report.hpp"
#include "enskog/sweep/sweep_runner.hpp"
#include "enskog/theory/radial_distribution.hpp"
#include "enskog/theory/solid_eos.hpp"

namespace enskog::reproduce {

namespace {

namespace fs = std::filesystem;
using Values = std::vector<std::pair<std::string, std::string>>;

// ---------------------------------------------------------------------------------------
// The study: run lengths and point sets of the two modes.

struct Study {
  std::string mode;
  std::vector<double> phis;         // Figs 3, 10, 11
  double equilibration = 10.0;      // time units before measuring (soft)
  double time = 30.0;               // measured time (soft)
  double series_time = 120.0;       // Figs 5, 7, 8: total length of y(t)
  std::vector<double> fig4_soft_e;  // Fig 4 soft restitutions
  // phi = 0.05 collides rarely: long runs, but shorter than the time after which an
  // inelastic rescaled system at N = 500 turns its energy into a collective flow (about
  // 2500 time units at e = 0.8, measured with hard spheres).
  double fig4_soft_time = 1200.0;
  double hard_time = 200.0;  // hard-sphere measured time
  double fig4_hard_time = 1500.0;
  std::vector<double> fig10_e{1.0, 0.95, 0.9, 0.8};
  std::vector<double> fig4_hard_e{0.8, 0.85, 0.9, 0.95, 1.0};
};

Study make_study(bool full) {
  Study s;
  if (!full) {
    s.mode = "quick";
    s.phis = {0.1, 0.2, 0.3, 0.4, 0.45, 0.5, 0.55, 0.6};
    s.fig4_soft_e = {0.8, 0.9, 1.0};
    return s;
  }
  s.mode = "full";
  for (int k = 1; k <= 12; ++k) s.phis.push_back(0.05 * k);
  s.equilibration = 20.0;
  s.time = 200.0;
  s.series_time = 200.0;
  s.fig4_soft_e = {0.8, 0.85, 0.9, 0.95, 1.0};
  s.fig4_soft_time = 2000.0;
  s.hard_time = 1000.0;
  return s;
}

std::string num(double v) { return fmt::format("{}", v); }
std::string str(const std::string& v) { return "\"" + v + "\""; }

Values soft_point(double phi, double e, const std::string& init, const std::string& driver, double equilibration,
                  double time, double stiffness = 7.0e4, double hamaker = 0.0) {
  Values v = {{"system.model", str("soft")},
              {"system.n_particles", "500"},
              {"system.phi", num(phi)},
              {"system.init", str(init)},
              {"contact.stiffness", num(stiffness)},
              {"contact.restitution", num(e)},
              {"contact.hamaker", num(hamaker)},
              {"drive.kind", str(driver)},
              {"drive.temperature", "1.0"},
              {"run.dt", "1.0e-4"},
              {"run.equilibration_time", num(equilibration)},
              {"run.time", num(time)},
              {"run.sample_interval", "0.05"},
              {"run.seed", "1"}};
  return v;
}

Values hard_point(double phi, double e, const std::string& init, double equilibration, double time) {
  return {{"system.model", str("hard")},
          {"system.n_particles", "500"},
          {"system.phi", num(phi)},
          {"system.init", str(init)},
          {"contact.restitution", num(e)},
          {"drive.kind", str("rescale")},
          {"drive.temperature", "1.0"},
          {"run.equilibration_time", num(equilibration)},
          {"run.time", num(time)},
          {"run.sample_interval", num(std::max(0.05, time / 2000.0))},
          {"run.seed", "1"}};
}

std::string p2(double v) { return fmt::format("{:.2f}", v); }

// Dilute systems collide rarely: their measured time grows as (0.3 / phi)^power so that
// the standard error of y stays near that at phi = 0.3 (power 3, Fig. 3's 2 % test) or
// within a few percent (power 2, Figs 10-11).
double dilute_time(double time, double phi, double power) {
  return time * std::clamp(std::pow(0.3 / phi, power), 1.0, 30.0);
}

// Figs 10-11 drive: rescaling below phi = 0.45, random acceleration from 0.45 (the
// paper's choice); elastic systems cannot tune a random-acceleration amplitude (no
// dissipation) and are rescaled throughout.
std::string fig10_driver(double phi, double e) {
  return phi >= 0.45 - 1e-9 && e < 1.0 ? "random_acceleration" : "rescale";
}

// Fig. 3 adds phi = 0.65 to the study's fractions: the solid branch needs a point past 0.6.
std::vector<double> fig3_phis(const Study& s) {
  auto p = s.phis;
  if (std::find_if(p.begin(), p.end(), [](double x) { return std::abs(x - 0.65) < 1e-9; }) == p.end()) {
    p.push_back(0.65);
  }
  return p;
}

std::vector<NamedPoint> study_points(const Study& s) {
  std::vector<NamedPoint> points;
  auto add = [&](const std::string& name, Values v) { points.push_back({name, std::move(v)}); };
  for (const double phi : fig3_phis(s)) {
    add("fig03/soft_phi=" + p2(phi),
        soft_point(phi, 1.0, "fcc", "rescale", s.equilibration, dilute_time(s.time, phi, 3.0)));
    add("fig03/hard_phi=" + p2(phi), hard_point(phi, 1.0, "fcc", 0.1 * s.hard_time, s.hard_time));
  }
  for (const double e : s.fig4_soft_e) {
    add("fig04/soft_e=" + p2(e), soft_point(0.05, e, "fcc", "rescale", 0.05 * s.fig4_soft_time, s.fig4_soft_time));
  }
  for (const double e : s.fig4_hard_e) {
    add("fig04/hard_e=" + p2(e), hard_point(0.05, e, "fcc", 0.05 * s.fig4_hard_time, s.fig4_hard_time));
  }
  const double eq_series = 0.25 * s.series_time;
  for (const std::string driver : {"rescale", "random_acceleration"}) {
    for (const double phi : {0.40, 0.45, 0.55, 0.60}) {
      auto v = soft_point(phi, 0.9, "fcc", driver, eq_series, s.series_time - eq_series);
      v.emplace_back("measure.histogram_times", "[0.0, 25.0, 35.0]");
      v.emplace_back("measure.bond_order_interval", num(s.series_time / 12.0));
      add("fig05/" + driver + "_phi=" + p2(phi), std::move(v));
    }
    for (const double phi : {0.54, 0.60}) {
      // The bond order tells crystallisation (the stable phase above phi = 0.545) from
      // the clustering collapse of rescaled systems.
      auto v = soft_point(phi, 0.9, "random", driver, eq_series, s.series_time - eq_series);
      v.emplace_back("measure.bond_order_interval", num(s.series_time / 12.0));
      add("fig07/" + driver + "_phi=" + p2(phi), std::move(v));
    }
  }
  for (const double e : {0.9, 1.0}) {
    for (const double k : {700.0, 7000.0, 70000.0, 700000.0}) {
      auto v = soft_point(0.54, e, "random", "rescale", eq_series, s.series_time - eq_series, k);
      // K = 700 overlaps by up to ~10 % of d at T = 1: that is the point of the figure.
      v.emplace_back("run.max_overlap", "0.25");
      add(fmt::format("fig08/e={}_K={:.0f}", p2(e), k), std::move(v));
    }
    add("fig08/hard_e=" + p2(e), hard_point(0.54, e, "random", eq_series, s.series_time - eq_series));
  }
  for (const double e : s.fig10_e) {
    for (const double phi : s.phis) {
      add(fmt::format("fig10/e={}_phi={}", p2(e), p2(phi)),
          soft_point(phi, e, "random", fig10_driver(phi, e), s.equilibration, dilute_time(s.time, phi, 2.0)));
    }
  }
  for (const double a : {3.0e-12, 3.0e-10}) {
    for (const double phi : s.phis) {
      add(fmt::format("fig11/A={:.0e}_phi={}", a, p2(phi)),
          soft_point(phi, 1.0, "random", "rescale", s.equilibration, dilute_time(s.time, phi, 2.0), 7.0e4, a));
    }
  }
  return points;
}

// ---------------------------------------------------------------------------------------
// Reading results.

struct Estimate {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double err = std::numeric_limits<double>::quiet_NaN();
  [[nodiscard]] bool ok() const { return std::isfinite(mean); }
};

class Results {
 public:
  explicit Results(const SweepResult& r) {
    for (const auto& o : r.points) outcomes_[o.point->name] = &o;
  }
  [[nodiscard]] const PointOutcome* find(const std::string& name) const {
    const auto it = outcomes_.find(name);
    if (it == outcomes_.end() || it->second->status == PointOutcome::Status::failed ||
        it->second->status == PointOutcome::Status::pending) {
      return nullptr;
    }
    return it->second;
  }
  [[nodiscard]] Estimate get(const std::string& name, const char* quantity = "y") const {
    const auto* o = find(name);
    if (o == nullptr || !o->summary.contains(quantity)) return {};
    return {o->summary[quantity]["mean"].get<double>(), o->summary[quantity]["stderr"].get<double>()};
  }
  [[nodiscard]] fs::path dir(const std::string& name) const {
    const auto* o = find(name);
    return o == nullptr ? fs::path() : o->dir;
  }
  [[nodiscard]] std::vector<std::string> failed() const {
    std::vector<std::string> names;
    for (const auto& [name, o] : outcomes_) {
      if (o->status == PointOutcome::Status::failed) names.push_back(name + ": " + o->error);
    }
    return names;
  }

 private:
  std::map<std::string, const PointOutcome*> outcomes_;
};

std::string pct(double fraction) { return fmt::format("{:+.1f} %", 100.0 * fraction); }
std::string pm(const Estimate& e, int digits = 3) {
  return e.ok() ? fmt::format("{:.{}f} ± {:.{}f}", e.mean, digits, e.err, digits) : std::string("(failed)");
}

double cs_y(double phi) { return theory::carnahan_starling_y(phi); }
double eq30(const std::string& closure, double phi, double e) {
  return theory::inelastic_y(phi, theory::contact_value(closure, phi).value, e);
}

// The mean of y over samples with t in [t0, t1], with a block-averaged standard error.
Estimate window_mean(const CsvTable& ts, double t0, double t1) {
  const auto& t = ts.column("t");
  const auto& y = ts.column("y");
  std::vector<double> w;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] >= t0 && t[k] <= t1) w.push_back(y[k]);
  }
  if (w.size() < 16) return {};
  const auto b = block_average(w, 8);
  return {b.mean, b.stderr_};
}

// A relative deviation tested against a tolerance, point by point: reproduced when every
// point is within it, partly when those outside are within 2 standard errors of it.
class ToleranceCheck {
 public:
  explicit ToleranceCheck(double tolerance) : tolerance_(tolerance) {}
  void add(double deviation, double sigma) {
    ++total_;
    if (!std::isfinite(deviation)) return;
    if (std::abs(deviation) <= tolerance_) {
      ++within_;
    } else if (std::abs(deviation) - 2.0 * sigma <= tolerance_) {
      ++consistent_;
    }
  }
  void missing() { ++total_; }
  [[nodiscard]] Verdict verdict() const {
    if (total_ == 0) return Verdict::not_reproduced;
    if (within_ == total_) return Verdict::reproduced;
    return within_ + consistent_ == total_ ? Verdict::partly : Verdict::not_reproduced;
  }
  [[nodiscard]] std::string summary() const {
    return fmt::format("{} of {} within {:.0f} %, {} more within 2 standard errors of it", within_, total_,
                       100.0 * tolerance_, consistent_);
  }

 private:
  double tolerance_;
  int total_ = 0;
  int within_ = 0;
  int consistent_ = 0;
};

// y(t) averaged over windows of one time unit, for plotting.
std::vector<std::pair<double, double>> smoothed(const CsvTable& ts, double window = 1.0) {
  const auto& t = ts.column("t");
  const auto& y = ts.column("y");
  std::vector<std::pair<double, double>> out;
  double sum_t = 0.0;
  double sum_y = 0.0;
  int count = 0;
  double end = window;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k] > end + 1e-9 && count > 0) {
      out.emplace_back(sum_t / count, sum_y / count);
      sum_t = sum_y = 0.0;
      count = 0;
      while (end < t[k] - 1e-9) end += window;
    }
    sum_t += t[k];
    sum_y += y[k];
    ++count;
  }
  if (count > 0) out.emplace_back(sum_t / count, sum_y / count);
  return out;
}

// The windows of the y(t) figures: the plateau early on, and the end of the run.
constexpr double plateau_begin = 0.1;
constexpr double plateau_end = 0.4;
constexpr double end_begin = 0.85;

// ---------------------------------------------------------------------------------------
// The figures. Each writes data/figNN.csv (and _theory.csv), draws, and returns its findings.

struct Context {
  const Study& study;
  const Results& results;
  fs::path dir;
  std::vector<double> fit_powers;
};

// The plateau value of a y(t) run (Figs 8-9): the mean over the plateau window.
Estimate plateau(const Context& c, const std::string& name) {
  const auto dir = c.results.dir(name);
  if (dir.empty()) return {};
  const double total = c.study.series_time;
  return window_mean(CsvTable(dir / "timeseries.csv"), plateau_begin * total, plateau_end * total);
}

Curve points_curve(const std::string& file, const std::string& series, const std::string& title, int color) {
  return Curve{file, series, title, "errorbars", 2, 3, 4, color};
}
Curve line_curve(const std::string& file, const std::string& series, const std::string& title, int color,
                 const std::string& style = "lines") {
  return Curve{file, series, title, style, 2, 3, 4, color};
}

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
  draw(Figure{number, {p}}, c.dir);

  FigureReport r;
  r.number = number;
  r.title = force ? "van der Waals force against the surface distance" : "van der Waals potential";
  r.conditions = "Eqs 16-19 as implemented (HamakerCohesion), d = 2, Z0 = 8e-6, outer range 0.2 (0.1 d).";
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
        "force (EQUATIONS.md), which gives the quoted w either way.";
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
  draw(Figure{3, {p}}, c.dir);

  FigureReport r;
  r.number = 3;
  r.title = "Soft and hard spheres against Carnahan-Starling; the fluid-solid transition";
  r.conditions = fmt::format(
      "N = 500, FCC start, e = 1, T = 1, rescaling; soft K = 7e4, dt = 1e-4, {} + {} time units; "
      "hard spheres {} time units measured.",
      c.study.equilibration, c.study.time, c.study.hard_time);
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
      const double dev = ratio / (0.5 * (1.0 + e)) - 1.0;
      worst[m] = std::max(worst[m], std::abs(dev));
      if (e < 1.0) checks[m].add(dev, err / (0.5 * (1.0 + e)));
      if (e < 1.0) evidence[m] += fmt::format("e = {:.2f}: {:.4f} ± {:.4f} ({}); ", e, ratio, err, pct(dev));
    }
  }
  for (int k = 0; k <= 20; ++k) theory.add("eq30", {0.8 + 0.01 * k, 0.5 * (1.8 + 0.01 * k)});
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
  draw(Figure{4, {p}}, c.dir);
  FigureReport r;
  r.number = 4;
  r.title = "The effect of e on y in a dilute system";
  r.conditions = fmt::format(
      "phi = 0.05, N = 500, FCC start, rescaling, T = 1; soft K = 7e4, {} time units; hard {} "
      "time units (rescaled every 0.1).",
      c.study.fig4_soft_time, c.study.fig4_hard_time);
  for (int m = 0; m < 2; ++m) {
    r.findings.push_back(
        {fmt::format("{} spheres: y(e)/y(1) within 2 % of (1 + e)/2 for e = 0.8..1.0", models[m]),
         evidence[m] + fmt::format("largest deviation {:.2f} %; ", 100.0 * worst[m]) + checks[m].summary(),
         ok[m] ? checks[m].verdict() : Verdict::not_reproduced});
  }
  return r;
}

// Figs 5, 7: y(t) under rescaling (a) and random acceleration (b); the plateau early on
// against the end of the run.
FigureReport figure_series(const Context& c, int number, const std::vector<double>& phis, const std::string& init) {
  const std::string file = fmt::format("data/fig{:02}.csv", number);
  LongTable table({"t", "y"});
  const double total = c.study.series_time;
  std::vector<Panel> panels;
  std::string evidence[2];
  double worst_drop = 0.0;    // rescaling, the largest significant fall of y at phi >= 0.54
  double worst_change = 0.0;  // random acceleration, the largest |change|
  ToleranceCheck hold(0.03);
  bool complete = true;
  double crystallising_at_060 = 0.0;  // Fig 7, random acceleration: gain of the crystal-like fraction
  double drift_at_060 = 0.0;
  const char* drivers[2] = {"rescale", "random_acceleration"};
  for (int d = 0; d < 2; ++d) {
    Panel p{fmt::format("({}) {}", d == 0 ? 'a' : 'b', d == 0 ? "rescaling" : "random acceleration"),
            "time t",
            "y(t)",
            false,
            false,
            "",
            "",
            "top right",
            {}};
    int color = 1;
    for (const double phi : phis) {
      const std::string name = fmt::format("fig{:02}/{}_phi={}", number, drivers[d], p2(phi));
      const auto dir = c.results.dir(name);
      if (dir.empty()) {
        complete = false;
        continue;
      }
      const CsvTable ts(dir / "timeseries.csv");
      const std::string series = fmt::format("{}_phi={}", drivers[d], p2(phi));
      for (const auto& [tt, yy] : smoothed(ts)) table.add(series, {tt, yy});
      Curve curve = line_curve(file, series, "phi = " + p2(phi), color++);
      p.curves.push_back(curve);
      const auto early = window_mean(ts, plateau_begin * total, plateau_end * total);
      const auto late = window_mean(ts, end_begin * total, total);
      if (!early.ok() || !late.ok()) continue;
      const double change = late.mean / early.mean - 1.0;
      const double sigma = std::hypot(late.err, early.err) / early.mean;
      std::string order;
      if (std::filesystem::exists(dir / "bond_order.csv")) {
        const CsvTable bo(dir / "bond_order.csv");
        const auto& crystal = bo.column("crystal_fraction");
        if (!crystal.empty()) {
          order = fmt::format(", crystal-like {:.1f} % -> {:.1f} %", 100.0 * crystal.front(), 100.0 * crystal.back());
          if (number == 7 && d == 1 && phi > 0.59) {
            crystallising_at_060 = crystal.back() - crystal.front();
            drift_at_060 = change;
          }
        }
      }
      evidence[d] += fmt::format("phi = {:.2f}: y {:.2f} -> {:.2f} ({}, {:.1f} sigma{}); ", phi, early.mean, late.mean,
                                 pct(change), change / sigma, order);
      if (d == 0 && phi >= 0.54 && change < 0.0 && -change > 3.0 * sigma) worst_drop = std::max(worst_drop, -change);
      if (d == 1) {
        worst_change = std::max(worst_change, std::abs(change));
        hold.add(change, sigma);
      }
    }
    panels.push_back(std::move(p));
  }
  table.write(c.dir / file);
  draw(Figure{number, panels}, c.dir);
  FigureReport r;
  r.number = number;
  r.title = number == 5 ? "y(t) of dense inelastic systems: rescaling against random acceleration (FCC start)"
                        : "y(t) of dense inelastic systems from a random start";
  r.conditions = fmt::format(
      "e = 0.9, K = 7e4, T = 1, N = 500, {} start; {} time units; the amplitude of the random "
      "acceleration is tuned during the first {} and then held. Plateau window t in [{:.0f}, "
      "{:.0f}], end window [{:.0f}, {:.0f}]; curves averaged over one time unit. Crystal-like fractions "
      "(ten Wolde et al. 1996: q6 bonds within 1.4 d, 7 or more connections) at the start and the end.",
      init, total, 0.25 * total, plateau_begin * total, plateau_end * total, end_begin * total, total);
  r.findings.push_back(
      {"with rescaling, dense inelastic systems (phi >= 0.54) leave their plateau: y falls",
       evidence[0] + (worst_drop > 0.0 ? fmt::format("largest significant fall {:.1f} %", 100.0 * worst_drop)
                                       : std::string("no significant fall (> 3 sigma) within the run")),
       complete && worst_drop > 0.05  ? Verdict::reproduced
       : complete && worst_drop > 0.0 ? Verdict::partly
                                      : Verdict::not_reproduced});
  r.findings.push_back({"with random acceleration y holds its plateau",
                        evidence[1] + fmt::format("largest |change| {:.1f} %; ", 100.0 * worst_change) + hold.summary(),
                        complete ? hold.verdict() : Verdict::not_reproduced});
  if (number == 7 && worst_change >= 0.03) {
    r.note = fmt::format(
        "The random-acceleration run at phi = 0.60 from a random start drifts ({}) slowly and steadily, without "
        "a collapse, while its crystal-like fraction (ten Wolde's q6 criterion, measure.bond_order_interval) "
        "grows by {:.1f} percentage points: the random packing, above the melting point of hard spheres "
        "(0.545), is crystallising toward its stable solid, whose y is lower (Fig 3). The rescaled runs instead "
        "lose nearly all of y. The paper saw no drift within its (unstated) run time.",
        pct(drift_at_060), 100.0 * crystallising_at_060);
  }
  if (worst_drop < 0.05) {
    r.note =
        "Within this run length and N = 500 the rescaled systems did not leave their plateau as far as the "
        "paper reports; the paper's drop may need longer runs or depend on details of its rescaling that it does "
        "not give (our rescaling acts after every step on the total kinetic energy, eqs 24-25).";
  }
  return r;
}

FigureReport figure6(const Context& c) {
  const std::string file = "data/fig06.csv";
  LongTable table({"v", "pdf", "gaussian_same_T", "gaussian_same_peak"});
  const auto dir = c.results.dir("fig05/rescale_phi=0.60");
  std::string evidence;
  std::vector<double> peak_ratio;
  Panel p{"velocity distribution (y component), phi = 0.60, e = 0.9, rescaling",
          "v_y",
          "pdf",
          false,
          false,
          "",
          "",
          "top right",
          {}};
  if (!dir.empty()) {
    const CsvTable h(dir / "velocity_histograms.csv");
    const auto& req = h.column("requested_t");
    const auto& v = h.column("v");
    const auto& pdf = h.column("pdf_vy");
    const auto& maxwell = h.column("maxwell");
    int color = 1;
    for (const double when : {0.0, 25.0, 35.0}) {
      double peak = 0.0;
      double peak_maxwell = 0.0;
      double m2 = 0.0;
      double m4 = 0.0;
      double norm = 0.0;
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (std::abs(req[k] - when) > 1e-9) continue;
        norm += pdf[k];
        m2 += pdf[k] * v[k] * v[k];
        m4 += pdf[k] * std::pow(v[k], 4);
        if (std::abs(v[k]) < 0.25) {
          peak = std::max(peak, pdf[k]);
          peak_maxwell = std::max(peak_maxwell, maxwell[k]);
        }
      }
      if (norm <= 0.0) continue;
      const double kurtosis = m4 * norm / (m2 * m2) - 3.0;
      const double sigma_peak = 1.0 / (std::sqrt(2.0 * std::numbers::pi) * peak);
      const std::string series = fmt::format("t={:.0f}", when);
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (std::abs(req[k] - when) > 1e-9) continue;
        const double g = std::exp(-0.5 * v[k] * v[k] / (sigma_peak * sigma_peak)) * peak;
        table.add(series, {v[k], pdf[k], maxwell[k], g});
      }
      Curve measured = points_curve(file, series, "t = " + fmt::format("{:.0f}", when), color);
      measured.style = "points";
      Curve fit = line_curve(file, series, "", color++);
      fit.y_column = 5;
      p.curves.push_back(measured);
      p.curves.push_back(fit);
      peak_ratio.push_back(peak / peak_maxwell);
      evidence += fmt::format("t = {:.0f}: peak / Maxwellian peak {:.3f}, excess kurtosis {:+.3f}; ", when,
                              peak / peak_maxwell, kurtosis);
    }
  }
  table.write(c.dir / file);
  draw(Figure{6, {p}}, c.dir);
  FigureReport r;
  r.number = 6;
  r.title = "The velocity distribution under rescaling";
  r.conditions =
      "The phi = 0.60 rescaled run of Fig. 5 (FCC start, e = 0.9); histograms of v_y at t = 0, 25, 35 with "
      "a Gaussian of the same peak height (lines) and the Maxwellian of the same T in data/fig06.csv.";
  const bool narrowed = peak_ratio.size() == 3 && peak_ratio[2] > 1.05 && peak_ratio[1] > 1.0;
  r.findings.push_back({"under rescaling the velocity distribution narrows (peaks above the Maxwellian of the same T)",
                        evidence, narrowed ? Verdict::reproduced : Verdict::not_reproduced});
  return r;
}

FigureReport figure8(const Context& c) {
  const std::string file = "data/fig08.csv";
  LongTable table({"t", "y"});
  std::vector<Panel> panels;
  const double ks[4] = {700.0, 7000.0, 70000.0, 700000.0};
  std::string below;
  std::string reach;
  bool below_ok = true;
  bool reach_ok = true;
  for (const double e : {0.9, 1.0}) {
    Panel p{fmt::format("({}) e = {:.1f}", e < 1.0 ? 'a' : 'b', e),
            "time t",
            "y(t)",
            false,
            false,
            "",
            "",
            "bottom right",
            {}};
    const auto hard = plateau(c, "fig08/hard_e=" + p2(e));
    int color = 1;
    for (const double k : ks) {
      const std::string name = fmt::format("fig08/e={}_K={:.0f}", p2(e), k);
      const auto dir = c.results.dir(name);
      const auto y = plateau(c, name);
      if (dir.empty() || !hard.ok() || !y.ok()) {
        below_ok = reach_ok = false;
        continue;
      }
      const CsvTable ts(dir / "timeseries.csv");
      const std::string series = fmt::format("e={}_K={:.0f}", p2(e), k);
      for (const auto& [tt, yy] : smoothed(ts)) table.add(series, {tt, yy});
      p.curves.push_back(line_curve(file, series, fmt::format("K = {:.0e}", k), color++));
      const double dev = y.mean / hard.mean - 1.0;
      const std::string text =
          fmt::format("e = {:.1f}, K = {:.0e}: y = {} ({} vs hard {:.2f}); ", e, k, pm(y, 2), pct(dev), hard.mean);
      if (k < 1.0e4) {
        below += text;
        below_ok = below_ok && dev < -0.05;
      } else {
        reach += text;
        reach_ok = reach_ok && std::abs(dev) < 0.05;
      }
    }
    if (hard.ok()) {
      table.add(fmt::format("hard_e={}", p2(e)), {0.0, hard.mean});
      table.add(fmt::format("hard_e={}", p2(e)), {c.study.series_time, hard.mean});
      p.curves.push_back(line_curve(file, fmt::format("hard_e={}", p2(e)), "hard spheres", 7, "dashed"));
    }
    panels.push_back(std::move(p));
  }
  table.write(c.dir / file);
  draw(Figure{8, panels}, c.dir);
  FigureReport r;
  r.number = 8;
  r.title = "y(t) for four spring stiffnesses";
  r.conditions = fmt::format(
      "phi = 0.54, random start, rescaling, T = 1, dt = 1e-4, {} time units; the plateau is "
      "the mean over t in [{:.0f}, {:.0f}]; hard spheres at the same phi, start and driver for "
      "comparison; curves averaged over one time unit.",
      c.study.series_time, plateau_begin * c.study.series_time, plateau_end * c.study.series_time);
  r.findings.push_back({"K = 700 and 7 000 stay below the hard-sphere plateau (criterion: more than 5 % below)", below,
                        below_ok ? Verdict::reproduced : Verdict::not_reproduced});
  r.findings.push_back({"K = 7e4 and 7e5 reach the hard-sphere value within a few percent (criterion: 5 %)", reach,
                        reach_ok ? Verdict::reproduced : Verdict::not_reproduced});
  return r;
}

FigureReport figure9(const Context& c) {
  const std::string file = "data/fig09.csv";
  const std::string theory_file = "data/fig09_theory.csv";
  LongTable table({"K", "y", "y_err"});
  LongTable theory({"K", "y"});
  std::string evidence;
  for (const double e : {0.9, 1.0}) {
    for (const double k : {700.0, 7000.0, 70000.0, 700000.0}) {
      const auto y = plateau(c, fmt::format("fig08/e={}_K={:.0f}", p2(e), k));
      if (y.ok()) table.add(fmt::format("e={}", p2(e)), {k, y.mean, y.err});
    }
    const auto hard = plateau(c, "fig08/hard_e=" + p2(e));
    const double ma = eq30("ma_ahmadi", 0.54, e);
    const double cs = eq30("carnahan_starling", 0.54, e);
    for (const double k : {300.0, 3.0e6}) {
      theory.add(fmt::format("MA_e={}", p2(e)), {k, ma});
      theory.add(fmt::format("CS_e={}", p2(e)), {k, cs});
      if (hard.ok()) theory.add(fmt::format("hard_e={}", p2(e)), {k, hard.mean});
    }
    const auto stiff = plateau(c, fmt::format("fig08/e={}_K=700000", p2(e)));
    evidence += fmt::format("e = {:.1f}: K = 7e5 y = {}; eq 30 MA {:.2f}, CS {:.2f}; hard spheres {}; ", e,
                            pm(stiff, 2), ma, cs, pm(hard, 2));
  }
  table.write(c.dir / file);
  theory.write(c.dir / theory_file);
  Panel p{
      "steady y against K, phi = 0.54", "spring stiffness K", "y", true, false, "[300:3e6]", "", "bottom right", {}};
  p.curves = {points_curve(file, "e=0.90", "soft, e = 0.9", 1),
              points_curve(file, "e=1.00", "soft, e = 1", 2),
              line_curve(theory_file, "MA_e=0.90", "eq 30 MA, e = 0.9", 1),
              line_curve(theory_file, "CS_e=0.90", "eq 30 CS, e = 0.9", 1, "dashed"),
              line_curve(theory_file, "MA_e=1.00", "eq 30 MA, e = 1", 2),
              line_curve(theory_file, "CS_e=1.00", "eq 30 CS, e = 1", 2, "dashed"),
              line_curve(theory_file, "hard_e=0.90", "hard spheres, e = 0.9", 3),
              line_curve(theory_file, "hard_e=1.00", "hard spheres, e = 1", 4)};
  draw(Figure{9, {p}}, c.dir);
  FigureReport r;
  r.number = 9;
  r.title = "Steady y against the spring stiffness";
  r.conditions = "The runs of Fig. 8; eq 30 with Ma-Ahmadi and Carnahan-Starling g0 at phi = 0.54.";
  r.findings.push_back({"y rises with K towards the hard-sphere and kinetic-theory value", evidence, Verdict::shown});
  return r;
}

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
  draw(Figure{10, {p}}, c.dir);
  FigureReport r;
  r.number = 10;
  r.title = "y against phi for four restitution coefficients, against eq 30";
  r.conditions = fmt::format(
      "Random start, K = 7e4, A = 0, T = 1, N = 500; rescaling below phi = 0.45, random "
      "acceleration from 0.45 (elastic e = 1: rescaling throughout); {} + {} time units.",
      c.study.equilibration, c.study.time);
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
      const double change = last.mean / first.mean - 1.0;
      if (-change > 3.0 * std::hypot(first.err, last.err) / first.mean) {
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
  draw(Figure{11, {p}}, c.dir);
  FigureReport r;
  r.number = 11;
  r.title = "y with weak cohesion";
  r.conditions = fmt::format(
      "Random start, e = 1, T = 1, K = 7e4, rescaling, vdW outer range 0.2 (0.1 d); A = 0 "
      "from Fig. 10 (same start and seed); {} + {} time units.",
      c.study.equilibration, c.study.time);
  r.findings.push_back({"the two Hamaker constants change y only slightly (criterion: within 3 % of A = 0)",
                        evidence + fmt::format("largest |y(A)/y(0) - 1| {:.2f} %; ", 100.0 * worst) + check.summary(),
                        complete ? check.verdict() : Verdict::not_reproduced});
  return r;
}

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
      {"restitution", 1.0},
      {"stiffness", 7.0e4},
      {"temperature", 1.0},
      {"z0", 8.0e-6},
      {"cohesion_range", 0.2},
      {"n_particles", 500},
      {"phi_range", phi.empty() ? nlohmann::json::array() : nlohmann::json::array({phi.front(), phi.back()})},
      {"phi", phi},
      {"y3", y3},
      {"y3_stderr", err}};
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
  draw(Figure{number, panels}, c.dir);

  FigureReport r;
  r.number = number;
  r.title = fmt::format("The cohesive part y3 against phi, phi^2, phi^3, phi^4 (A = {:.0e})", hamaker);
  r.conditions =
      "The runs of Fig. 11; y3 from the vdW part of the virial (eq 28); weighted least squares with the "
      "block-averaging standard errors (closure.json).";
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

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buffer;
}

}  // namespace

ReproduceResult reproduce_ye2005(const ReproduceOptions& options) {
  require_gnuplot();
  const auto start = std::chrono::steady_clock::now();
  const std::string started = now_text();
  const Study study = make_study(options.full);
  const fs::path& dir = options.out_dir;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec) && !fs::exists(dir / "runs" / "sweep.json") && !options.force) {
    throw Error("output directory '" + dir.string() +
                "' is not empty and holds no reproduction; use --force to write into it or --out elsewhere");
  }
  fs::create_directories(dir / "data", ec);
  if (ec) throw Error("cannot create '" + (dir / "data").string() + "': " + ec.message());

  const SweepSpec spec = make_sweep("ye2005-" + study.mode, toml::table{}, study_points(study), options.parallel);
  SweepOptions sweep_options;
  sweep_options.out_dir = dir / "runs";
  sweep_options.parallel = options.parallel;
  sweep_options.progress = options.progress;
  sweep_options.log = options.log;
  const SweepResult sweep = run_sweep(spec, sweep_options);
  const Results results(sweep);

  if (options.log) fmt::print(stderr, "drawing the figures and writing the report\n");
  const Context context{study, results, dir, options.fit_powers};
  std::vector<FigureReport> figures;
  nlohmann::json closures = nlohmann::json::array();
  std::vector<double> y3_weak;
  std::vector<double> y3_strong;
  figures.push_back(figure_vdw(context, 1));
  figures.push_back(figure_vdw(context, 2));
  figures.push_back(figure3(context));
  figures.push_back(figure4(context));
  figures.push_back(figure_series(context, 5, {0.40, 0.45, 0.55, 0.60}, "FCC"));
  figures.push_back(figure6(context));
  figures.push_back(figure_series(context, 7, {0.54, 0.60}, "random (Lubachevsky-Stillinger)"));
  figures.push_back(figure8(context));
  figures.push_back(figure9(context));
  figures.push_back(figure10(context));
  figures.push_back(figure11(context));
  figures.push_back(figure_cohesion(context, 12, 3.0e-12, closures, y3_weak));
  figures.push_back(figure_cohesion(context, 13, 3.0e-10, closures, y3_strong));
  {
    // |y3| grows with A: the ratio of the two cohesive parts at equal phi.
    std::string text;
    bool grows = !y3_weak.empty() && y3_weak.size() == y3_strong.size();
    for (std::size_t i = 0; i < y3_weak.size() && i < y3_strong.size(); ++i) {
      grows = grows && std::abs(y3_strong[i]) > std::abs(y3_weak[i]);
      text += fmt::format("{:.3g}; ", y3_strong[i] / y3_weak[i]);
    }
    figures.back().findings.push_back({"|y3| grows with A (y3(A = 3e-10) / y3(A = 3e-12) at each phi)", text,
                                       grows ? Verdict::reproduced : Verdict::not_reproduced});
  }

  nlohmann::json closure = {{"paper", "Ye, van der Hoef & Kuipers (2005), eq 32"},
                            {"code_version", git_version},
                            {"enskog_version", version},
                            {"mode", study.mode},
                            {"fit_powers", options.fit_powers},
                            {"closures", closures}};
  write_file_atomically(dir / "closure.json", closure.dump(2) + "\n");

  ReproduceResult result;
  for (const auto& f : figures) {
    for (const auto& x : f.findings) {
      result.reproduced += x.verdict == Verdict::reproduced ? 1 : 0;
      result.partly += x.verdict == Verdict::partly ? 1 : 0;
      result.not_reproduced += x.verdict == Verdict::not_reproduced ? 1 : 0;
    }
  }
  result.failed_points = sweep.failed;
  ReportHeader header;
  header.command = options.command;
  header.mode = study.mode;
  header.code_version = std::string(version) + " (" + git_version + ")";
  header.started = started;
  header.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  header.points = static_cast<int>(spec.points.size());
  header.points_failed = sweep.failed;
  header.runs_summary = fmt::format(
      "soft spheres {} + {} time units (Figs 5, 7, 8: {}), hard spheres {} (Fig. 4: soft "
      "{}, hard {}); {} points finished before this invocation",
      study.equilibration, study.time, study.series_time, study.hard_time, study.fig4_soft_time, study.fig4_hard_time,
      sweep.skipped);
  auto failed = results.failed();
  if (!failed.empty()) {
    FigureReport f;
    f.number = 0;
    f.title = "Failed points";
    for (const auto& text : failed) f.findings.push_back({"a simulation point failed", text, Verdict::not_reproduced});
    figures.push_back(f);
  }
  write_report(dir, header, figures);
  result.report = dir / "report.md";
  return result;
}

}  // namespace enskog::reproduce

// The figures of time series: Figs 5 and 7 (y(t) of dense inelastic systems under
// rescaling against random acceleration, from an FCC and a random start, with their
// crystal-like fractions), Fig. 6 (the velocity distribution under rescaling) and Figs 8-9
// (y(t) and its plateau for four spring stiffnesses, against hard spheres and eq 30).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

#include "enskog/reproduce/ye2005_figures.hpp"
#include "enskog/theory/solid_eos.hpp"

namespace enskog::reproduce::detail {

namespace {

// The windows of the y(t) figures: the plateau early on, and the end of the run.
constexpr double plateau_begin = 0.1;
constexpr double plateau_end = 0.4;
constexpr double end_begin = 0.85;

// The plateau value of a y(t) run (Figs 8-9): the mean over the plateau window.
Estimate plateau(const Context& c, const std::string& name) {
  const auto dir = c.results.dir(name);
  if (dir.empty()) return {};
  const double total = c.study.series_time;
  return window_mean(CsvTable(dir / "timeseries.csv"), plateau_begin * total, plateau_end * total);
}

// A panel of y(t) curves.
Panel series_panel(std::string title, std::string key) {
  return Panel{std::move(title), "time t", "y(t)", false, false, "", "", std::move(key), {}};
}

// One run's y(t), averaged over one time unit, as a series of the table and a curve of the panel.
void add_series(LongTable& table, Panel& p, const std::string& file, const CsvTable& ts, const std::string& series,
                const std::string& title, int color) {
  for (const auto& [tt, yy] : smoothed(ts)) table.add(series, {tt, yy});
  p.curves.push_back(line_curve(file, series, title, color));
}

// A run from one start of Fig 7: the change of y from the plateau window to the end
// window, y at the end and the crystal-like fraction at the end.
struct StartRun {
  Change change;
  double y_end = 0.0;
  double crystal_end = 0.0;
};
// A run whose crystal-like fraction ends above half has crystallised: it left the
// metastable random packing for the stable solid, a phase change and not the collapse of
// the paper's rescaled runs.
constexpr double crystallised_fraction = 0.5;

std::optional<StartRun> start_run(const Context& c, const std::string& name) {
  const auto dir = c.results.dir(name);
  if (dir.empty()) return std::nullopt;
  const CsvTable ts(dir / "timeseries.csv");
  const double total = c.study.series_time;
  const auto early = window_mean(ts, plateau_begin * total, plateau_end * total);
  const auto late = window_mean(ts, end_begin * total, total);
  if (!early.ok() || !late.ok() || !std::filesystem::exists(dir / "bond_order.csv")) return std::nullopt;
  const auto& crystal = CsvTable(dir / "bond_order.csv").column("crystal_fraction");
  if (crystal.empty()) return std::nullopt;
  return StartRun{relative_change(early, late), late.mean, crystal.back()};
}

// The runs of one kind from every start, and the mean change of those that stayed
// amorphous, with its standard error: the spread between the starts, or the runs' own
// block errors where those are larger.
struct Starts {
  std::vector<StartRun> runs;
  Change amorphous_mean;
  int amorphous = 0;
  bool complete = true;
};
Starts starts(const Context& c, const std::string& name, const std::vector<int>& seeds) {
  Starts r;
  double sum = 0.0;
  double own2 = 0.0;
  for (const int seed : seeds) {
    const auto run = start_run(c, with_seed(name, seed));
    if (!run) {
      r.complete = false;
      continue;
    }
    r.runs.push_back(*run);
    if (run->crystal_end < crystallised_fraction) {
      ++r.amorphous;
      sum += run->change.change;
      own2 += run->change.sigma * run->change.sigma;
    }
  }
  if (r.amorphous == 0) return r;
  const double n = r.amorphous;
  const double mean = sum / n;
  double spread2 = 0.0;
  for (const auto& run : r.runs) {
    if (run.crystal_end < crystallised_fraction) spread2 += std::pow(run.change.change - mean, 2);
  }
  const double spread_err = n > 1.0 ? std::sqrt(spread2 / (n - 1.0) / n) : 0.0;
  r.amorphous_mean = Change{mean, std::max(spread_err, std::sqrt(own2) / n)};
  return r;
}

// "-8.1 %, -46.0 % (crystallised: 97 % crystal-like, y 18.07), ..."
std::string starts_list(const Starts& s) {
  std::string text;
  for (const auto& run : s.runs) {
    text += (text.empty() ? "" : ", ") + pct(run.change.change);
    if (run.crystal_end >= crystallised_fraction) {
      text += fmt::format(" (crystallised: {:.0f} % crystal-like, y {:.2f})", 100.0 * run.crystal_end, run.y_end);
    }
  }
  return text;
}

}  // namespace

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
    Panel p = series_panel(fmt::format("({}) {}", d == 0 ? 'a' : 'b', d == 0 ? "rescaling" : "random acceleration"),
                           number == 7 && d == 1 ? "center right" : "top right");
    int color = 1;
    for (const double phi : phis) {
      const std::string name = fmt::format("fig{:02}/{}_phi={}", number, drivers[d], p2(phi));
      const auto dir = c.results.dir(name);
      if (dir.empty()) {
        complete = false;
        continue;
      }
      const CsvTable ts(dir / "timeseries.csv");
      add_series(table, p, file, ts, fmt::format("{}_phi={}", drivers[d], p2(phi)), "phi = " + p2(phi), color++);
      const auto early = window_mean(ts, plateau_begin * total, plateau_end * total);
      const auto late = window_mean(ts, end_begin * total, total);
      if (!early.ok() || !late.ok()) continue;
      const auto [change, sigma] = relative_change(early, late);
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
    if (number == 7 && d == 1) {
      // Every start's run into the table; the elastic references of the first start are
      // drawn too (the driven first start is drawn above).
      for (const std::string kind : {"elastic", "random_acceleration"}) {
        for (const double phi : phis) {
          for (const int seed : c.study.fig7_seeds) {
            const std::string series = with_seed(kind + "_phi=" + p2(phi), seed);
            const auto dir = c.results.dir("fig07/" + series);
            if (dir.empty() || (seed == 1 && kind != "elastic")) continue;
            const CsvTable ts(dir / "timeseries.csv");
            if (seed == 1) {
              add_series(table, p, file, ts, series, "phi = " + p2(phi) + ", elastic", color++);
            } else {
              for (const auto& [tt, yy] : smoothed(ts)) table.add(series, {tt, yy});
            }
          }
        }
      }
    }
    panels.push_back(std::move(p));
  }
  // Fig 7b: random acceleration against the elastic runs from the same starts. Runs that
  // crystallised are set against the solid branch instead: they must end on or above it
  // (a collapse, as under rescaling, ends near y = 0).
  ToleranceCheck hold_against_elastic(0.03);
  std::string against_elastic;
  bool crystals_on_solid_branch = true;
  double driven_at_060 = 0.0;
  double elastic_at_060 = 0.0;
  if (number == 7) {
    for (const double phi : phis) {
      const auto driven = starts(c, "fig07/random_acceleration_phi=" + p2(phi), c.study.fig7_seeds);
      const auto elastic = starts(c, "fig07/elastic_phi=" + p2(phi), c.study.fig7_seeds);
      if (!driven.complete || !elastic.complete || driven.amorphous == 0 || elastic.amorphous == 0) {
        complete = false;
        hold_against_elastic.missing();
        continue;
      }
      const double solid = theory::speedy_fcc_z(phi) - 1.0;
      for (const auto& run : driven.runs) {
        if (run.crystal_end >= crystallised_fraction && run.y_end < 0.9 * solid) crystals_on_solid_branch = false;
      }
      if (phi > 0.59) {
        driven_at_060 = driven.amorphous_mean.change;
        elastic_at_060 = elastic.amorphous_mean.change;
      }
      const double difference = driven.amorphous_mean.change - elastic.amorphous_mean.change;
      const double sigma = std::hypot(driven.amorphous_mean.sigma, elastic.amorphous_mean.sigma);
      hold_against_elastic.add(difference, sigma);
      against_elastic += fmt::format(
          "phi = {:.2f}{}: random acceleration {}, amorphous mean {} ± {:.1f} %; elastic {}, amorphous mean {} ± "
          "{:.1f} %; difference {} ± {:.1f} %; ",
          phi, phi >= 0.545 ? fmt::format(" (solid branch y {:.2f})", solid) : std::string(), starts_list(driven),
          pct(driven.amorphous_mean.change), 100.0 * driven.amorphous_mean.sigma, starts_list(elastic),
          pct(elastic.amorphous_mean.change), 100.0 * elastic.amorphous_mean.sigma, pct(difference), 100.0 * sigma);
    }
  }
  table.write(c.dir / file);
  FigureReport r = draw_figure(
      c, Figure{number, panels},
      number == 5 ? "y(t) of dense inelastic systems: rescaling against random acceleration (FCC start)"
                  : "y(t) of dense inelastic systems from a random start",
      fmt::format("e = 0.9, K = 7e4, T = 1, N = 500, {} start; {} time units; the amplitude of the random "
                  "acceleration is tuned during the first {} and then held. Plateau window t in [{:.0f}, "
                  "{:.0f}], end window [{:.0f}, {:.0f}]; curves averaged over one time unit. Crystal-like fractions "
                  "(ten Wolde et al. 1996: q6 bonds within 1.4 d, 7 or more connections) at the start and the end.",
                  init, total, 0.25 * total, plateau_begin * total, plateau_end * total, end_begin * total, total));
  r.findings.push_back(
      {"with rescaling, dense inelastic systems (phi >= 0.54) leave their plateau: y falls",
       evidence[0] + (worst_drop > 0.0 ? fmt::format("largest significant fall {:.1f} %", 100.0 * worst_drop)
                                       : std::string("no significant fall (> 3 sigma) within the run")),
       complete && worst_drop > 0.05  ? Verdict::reproduced
       : complete && worst_drop > 0.0 ? Verdict::partly
                                      : Verdict::not_reproduced});
  if (number == 5) {
    r.findings.push_back(
        {"with random acceleration y holds its plateau",
         evidence[1] + fmt::format("largest |change| {:.1f} %; ", 100.0 * worst_change) + hold.summary(),
         complete ? hold.verdict() : Verdict::not_reproduced});
  } else {
    // A random packing is not a steady state even for elastic spheres (it ages), so the
    // driver holds equilibrium when y changes as in elastic runs from the same starts.
    r.findings.push_back(
        {"with random acceleration y holds its plateau: the system stays in equilibrium",
         evidence[1] + fmt::format("largest |change| {:.1f} % ({}). ", 100.0 * worst_change, hold.summary()) +
             fmt::format("Changes from {} starts each, random acceleration against elastic runs (e = 1); runs "
                         "ending more than half crystal-like count as crystallised, the rest as amorphous: ",
                         c.study.fig7_seeds.size()) +
             against_elastic + "amorphous random acceleration against elastic: " + hold_against_elastic.summary() +
             (crystals_on_solid_branch ? "; every crystallised run ends within 10 % of the solid branch or above it"
                                       : "; a crystallised run ends below the solid branch"),
         complete && crystals_on_solid_branch ? hold_against_elastic.verdict() : Verdict::not_reproduced});
  }
  if (number == 7 && worst_change >= 0.03) {
    r.note = fmt::format(
        "The random packing at phi = 0.60 ages: y drifts down slowly and steadily, without a collapse, under "
        "random acceleration ({} in the first start, whose crystal-like fraction by ten Wolde's q6 criterion "
        "grows by {:.1f} percentage points; {} on average over the starts that stay amorphous) and also in "
        "elastic runs from the same starts, which dissipate nothing ({} on average). The packing lies above the "
        "melting point of hard spheres (0.545): it relaxes toward states of lower y (Fig 3), and a start may "
        "crystallise outright within the run, the stable phase, under either dynamics (nucleation is a matter "
        "of chance at N = 500). So the plateau test of Fig 7b is made against the elastic runs, and a "
        "crystallised run against the solid branch. The rescaled runs instead lose nearly all of y. The paper "
        "saw no drift within its (unstated) run time.",
        pct(drift_at_060), 100.0 * crystallising_at_060, pct(driven_at_060), pct(elastic_at_060));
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
  Panel p{"velocity distribution (y component), phi = 0.60, e = 0.9, rescaling",
          "v_y",
          "pdf",
          false,
          false,
          "",
          "",
          "top right",
          {}};
  // Excess kurtosis of the three components at each time, and its standard error for a
  // Gaussian, sqrt(24 / n) with n = 3 N values: a snapshot of N = 500 spheres has about
  // 30 in a bin near v = 0, so the largest bin there wanders by 20 % from one trajectory
  // to the next (the peak ratio is given, but the verdict uses the kurtosis).
  std::vector<double> kurtosis;
  double kurtosis_error = 0.0;
  if (const auto* point = c.results.find("fig05/rescale_phi=0.60");
      point != nullptr && point->summary.contains("parameters")) {
    const auto n = point->summary["parameters"]["system"]["n_particles"].get<double>();
    kurtosis_error = std::sqrt(24.0 / (3.0 * n));
  }
  if (!dir.empty()) {
    const CsvTable h(dir / "velocity_histograms.csv");
    const auto& req = h.column("requested_t");
    const auto& v = h.column("v");
    const auto& pdf = h.column("pdf_vy");
    const auto& maxwell = h.column("maxwell");
    const std::vector<const std::vector<double>*> components{&h.column("pdf_vx"), &pdf, &h.column("pdf_vz")};
    int color = 1;
    for (const double when : {0.0, 25.0, 35.0}) {
      double peak = 0.0;
      double peak_maxwell = 0.0;
      double excess = 0.0;
      int found = 0;  // components with a histogram at this time
      for (const auto* component : components) {
        double m2 = 0.0;
        double m4 = 0.0;
        double norm = 0.0;
        for (std::size_t k = 0; k < v.size(); ++k) {
          if (std::abs(req[k] - when) > 1e-9) continue;
          norm += (*component)[k];
          m2 += (*component)[k] * v[k] * v[k];
          m4 += (*component)[k] * std::pow(v[k], 4);
        }
        if (norm <= 0.0) break;
        ++found;
        excess += (m4 * norm / (m2 * m2) - 3.0) / 3.0;
      }
      if (found < 3) continue;
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (std::abs(req[k] - when) > 1e-9) continue;
        if (std::abs(v[k]) < 0.25) {
          peak = std::max(peak, pdf[k]);
          peak_maxwell = std::max(peak_maxwell, maxwell[k]);
        }
      }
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
      kurtosis.push_back(excess);
      evidence += fmt::format("t = {:.0f}: peak of v_y / Maxwellian peak {:.3f}, excess kurtosis {:+.3f} +- {:.3f}; ",
                              when, peak / peak_maxwell, excess, kurtosis_error);
    }
  }
  table.write(c.dir / file);
  FigureReport r =
      draw_figure(c, Figure{6, {p}}, "The velocity distribution under rescaling",
                  "The phi = 0.60 rescaled run of Fig. 5 (FCC start, e = 0.9); histograms of v_y at t = 0, 25, 35 with "
                  "a Gaussian of the same peak height (lines) and the Maxwellian of the same T in data/fig06.csv.");
  // Narrowed: a sharper peak and longer tails than the Maxwellian of the same T, beyond
  // two standard errors of a Gaussian snapshot.
  const bool complete = kurtosis.size() == 3 && kurtosis_error > 0.0;
  const bool narrowed = complete && kurtosis[2] > 2.0 * kurtosis_error;
  if (!complete) {
    evidence += "the histograms at t = 0, 25 and 35 or the run's N are missing";
  } else if (std::abs(kurtosis[2]) < 2.0 * kurtosis_error) {
    evidence += "at this N and run length the distribution at t = 35 is Maxwellian within two standard errors";
  }
  r.findings.push_back(
      {"under rescaling the velocity distribution narrows (excess kurtosis above that of the Maxwellian at t = 35)",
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
    Panel p = series_panel(fmt::format("({}) e = {:.1f}", e < 1.0 ? 'a' : 'b', e), "bottom right");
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
      add_series(table, p, file, CsvTable(dir / "timeseries.csv"), fmt::format("e={}_K={:.0f}", p2(e), k),
                 fmt::format("K = {:.0e}", k), color++);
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
  FigureReport r = draw_figure(
      c, Figure{8, panels}, "y(t) for four spring stiffnesses",
      fmt::format("phi = 0.54, random start, rescaling, T = 1, dt = 1e-4, {} time units; the plateau is "
                  "the mean over t in [{:.0f}, {:.0f}]; hard spheres at the same phi, start and driver for "
                  "comparison; curves averaged over one time unit.",
                  c.study.series_time, plateau_begin * c.study.series_time, plateau_end * c.study.series_time));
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
  FigureReport r = draw_figure(c, Figure{9, {p}}, "Steady y against the spring stiffness",
                               "The runs of Fig. 8; eq 30 with Ma-Ahmadi and Carnahan-Starling g0 at phi = 0.54.");
  r.findings.push_back({"y rises with K towards the hard-sphere and kinetic-theory value", evidence, Verdict::shown});
  return r;
}

}  // namespace enskog::reproduce::detail

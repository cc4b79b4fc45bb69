// Fig 4 of `enskog reproduce cohesion` and closure.json's fitted closures: the closure
// from contacts times c0 + c1 phi + ... fitted on the homogeneous elastic fluid points,
// against the paper's eq 32 (y3 = C3 phi^3 + C4 phi^4, one fit per A).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "enskog/analysis/power_fit.hpp"
#include "enskog/reproduce/cohesion_figures.hpp"
#include "enskog/reproduce/plot.hpp"
#include "enskog/theory/transport.hpp"

namespace enskog::reproduce::detail {

namespace {

// The fluid: below freezing (0.494), where the Carnahan-Starling g0 of the closure holds.
constexpr double kFluidPhiMax = 0.45;

// Where bound pairs stay a minority (s <= 0.5: at most 30 % of the equilibrium contacts,
// so that the fraction beta the gas holds, which grows with phi, matters little); the
// closure is also fitted up to s = 1 for comparison.
constexpr double kClosureSMax = 0.51;  // s = 0.5 and below, with room for rounding
constexpr double kWideSMax = 1.01;

// The homogeneous elastic fluid points with s <= s_max the closure is fitted on.
std::vector<CohesionRun> fit_runs(const CohesionContext& c, double s_max) {
  std::vector<std::string> names;
  for (const double a : c.study.map_hamaker)
    for (const double phi : c.study.phis) names.push_back(map_name(a, phi));
  for (const double a : c.study.scan_hamaker) names.push_back(scan_name(a));
  for (const double t : c.study.scaling_temperatures) names.push_back(scaling_temperature_name(t));
  for (const double k : c.study.scaling_stiffness) names.push_back(scaling_stiffness_name(k));
  names.push_back(stiff_name());
  std::vector<CohesionRun> runs;
  for (const auto& name : names) {
    const CohesionRun& r = c.run(name);
    if (r.ok && r.homogeneous && r.point.phi <= kFluidPhiMax + 1e-9 && r.point.hamaker > 0.0 && r.s <= s_max + 1e-9)
      runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace

FigureReport cohesion_closure(const CohesionContext& c, nlohmann::json& closure) {
  const std::string file = "data/fig04.csv";
  const std::string curve_file = "data/fig04_closure.csv";
  LongTable table({"phi", "minus_y3", "err"});
  LongTable curves({"phi", "minus_y3"});
  Panel p{"the cohesive part of the pressure",
          "packing fraction phi",
          "-y3",
          false,
          true,
          "[0:0.6]",
          "",
          "bottom right",
          {}};
  nlohmann::json closures = nlohmann::json::array();
  std::string text;
  analysis::CohesionClosure recommended;
  bool have = false;
  const auto describe = [](const analysis::CohesionClosure& f, int degree) {
    std::string t = fmt::format("degree {}: c = [", degree);
    for (std::size_t k = 0; k < f.coefficients.size(); ++k)
      t += fmt::format("{}{:.4f} ± {:.4f}", k ? ", " : "", f.coefficients[k], f.fit.standard_errors[k]);
    return t + fmt::format("], beta = {:.3f} ± {:.3f}, chi2/dof = {:.3g} ({} dof); ", f.bound_fraction,
                           f.bound_fraction_error, f.fit.reduced_chi_squared, f.fit.degrees_of_freedom);
  };
  const auto points_of = [](const std::vector<CohesionRun>& runs) {
    std::vector<analysis::CohesionPoint> points;
    for (const auto& r : runs) points.push_back(r.point);
    return points;
  };
  const std::vector<CohesionRun> runs = fit_runs(c, kClosureSMax);
  if (runs.size() >= 5) {
    const auto points = points_of(runs);
    int chosen = -1;
    int best_degree = 0;
    double best = std::numeric_limits<double>::infinity();
    std::vector<analysis::CohesionClosure> fits;
    for (int degree = 0; degree <= 2; ++degree) {
      fits.push_back(analysis::fit_cohesion_closure(points, degree, runs.front().material));
      const double chi = fits.back().fit.reduced_chi_squared;
      if (chosen < 0 && chi <= 2.0) chosen = degree;
      if (chi < best) best = chi, best_degree = degree;
    }
    if (chosen < 0) chosen = best_degree;
    text += fmt::format("s <= {:.1f}, {} points: ", kClosureSMax, points.size());
    for (int degree = 0; degree <= 2; ++degree) {
      nlohmann::json j = analysis::to_json(fits[degree]);
      j["recommended"] = degree == chosen;
      j["source"] = fmt::format("enskog reproduce cohesion --{}: {} homogeneous elastic points, phi <= {}, s <= {:.1f}",
                                c.study.mode, points.size(), kFluidPhiMax, kClosureSMax);
      closures.push_back(j);
      text += describe(fits[degree], degree);
    }
    recommended = fits[chosen];
    have = true;
    text += fmt::format("recommended: degree {} (phi in [{:.2f}, {:.2f}], w <= {:.2g}, s <= {:.2f}); ", chosen,
                        recommended.phi_min, recommended.phi_max, recommended.w_max, recommended.s_max);
  }
  const std::vector<CohesionRun> wide = fit_runs(c, kWideSMax);
  if (wide.size() > runs.size() && wide.size() >= 5) {
    const auto f = analysis::fit_cohesion_closure(points_of(wide), 0, wide.front().material);
    nlohmann::json j = analysis::to_json(f);
    j["recommended"] = false;
    j["source"] = fmt::format("enskog reproduce cohesion --{}: {} homogeneous elastic points, phi <= {}, s <= {:.1f}",
                              c.study.mode, wide.size(), kFluidPhiMax, kWideSMax);
    closures.push_back(j);
    text += fmt::format("for comparison, s <= {:.1f} ({} points): ", kWideSMax, wide.size()) + describe(f, 0);
  }
  // The paper's eq 32 per A on the same kind of points, for comparison.
  std::string paper_text;
  for (const double a : c.study.map_hamaker) {
    std::vector<double> phi, y3, err;
    const std::string series = fmt::format("A={:.2g}", a);
    for (const double x : c.study.phis) {
      const CohesionRun& r = c.run(map_name(a, x));
      if (!r.ok) continue;
      table.add(r.homogeneous ? series : "inhomogeneous", {x, -r.point.y3, r.point.y3_err});
      if (!r.homogeneous || x > kFluidPhiMax + 1e-9) continue;
      phi.push_back(x);
      y3.push_back(r.point.y3);
      err.push_back(r.point.y3_err);
    }
    if (have) {
      for (int k = 0; k <= 24; ++k) {
        const double x = 0.03 + 0.02 * k;
        curves.add(series, {x, -recommended.y3(x, a, 1.0, c.study.stiffness, 8.0e-6)});
      }
    }
    p.curves.push_back(points_curve(file, series, series, static_cast<int>(p.curves.size() / 2) + 1));
    p.curves.push_back(line_curve(curve_file, series, "", static_cast<int>(p.curves.size() / 2) + 1));
    if (phi.size() < 3) continue;
    const auto fit = analysis::fit_powers(phi, y3, err);
    nlohmann::json j = analysis::to_json(fit, "y3", "phi");
    j["name"] = "paper_eq32";
    j["hamaker"] = a;
    j["recommended"] = false;
    closures.push_back(j);
    paper_text += fmt::format("A = {:.2g}: chi2/dof = {:.3g}; ", a, fit.reduced_chi_squared);
  }
  p.curves.push_back({file, "inhomogeneous", "inhomogeneous", "points", 2, 3, 4, 7});
  closure["closures"] = closures;
  table.write(c.dir / file);
  curves.write(c.dir / curve_file);
  FigureReport r = draw_report(c.dir, Figure{4, {p}}, "The cohesive part of the pressure and the closure",
                               "The map's points (T = 1, K = 7e4, e = 1); lines: the recommended closure.");
  const bool fits_its_data = have && recommended.fit.reduced_chi_squared <= 2.0;
  r.findings.push_back(
      {"the closure from contacts, (c0 + c1 phi + ...) y3_binary + beta y3_bound, fitted on the homogeneous elastic "
       "fluid points with s <= 0.5, describes its data (chi2/dof <= 2)",
       have ? text : "(too few points)", fits_its_data ? Verdict::reproduced : Verdict::not_reproduced});
  r.findings.push_back({"the paper's eq 32 (y3 = C3 phi^3 + C4 phi^4) on the same points", paper_text, Verdict::shown});
  // What cohesion does to the pressure: y(A) - y(weakest A) at each phi, against the
  // closure's p_s / (n T) - 1 at the same A and T less at the weakest, and against y3.
  std::string pressure_text;
  int pressure_points = 0;
  int pressure_agree = 0;
  if (have) {
    for (const double phi : c.study.phis) {
      const CohesionRun& base = c.run(map_name(c.study.map_hamaker.front(), phi));
      if (!base.ok || phi > kFluidPhiMax + 1e-9) continue;
      const auto y_closure = [&](const CohesionRun& run) {
        const auto& q = run.point;
        const double n = theory::number_density(phi, run.material.diameter);
        return recommended.solids_pressure(phi, q.temperature, q.restitution, q.hamaker, q.stiffness, q.z0) /
                   (n * q.temperature) -
               1.0;
      };
      for (std::size_t k = 1; k < c.study.map_hamaker.size(); ++k) {
        const CohesionRun& run = c.run(map_name(c.study.map_hamaker[k], phi));
        if (!run.ok || !run.homogeneous || run.s > kClosureSMax) continue;
        const double measured = run.y.mean - base.y.mean;
        const double sigma = std::hypot(run.y.err, base.y.err);
        const double closure_change = y_closure(run) - y_closure(base);
        ++pressure_points;
        pressure_agree += std::abs(measured - closure_change) <= 3.0 * sigma ? 1 : 0;
        pressure_text += fmt::format("phi {:.2f}, A = {:.2g}: {:+.3f} ± {:.3f} (closure {:+.4f}, y3 {:+.3f}); ", phi,
                                     run.point.hamaker, measured, sigma, closure_change, run.point.y3);
      }
    }
  }
  r.findings.push_back(
      {"cohesion changes y as the closure's solids pressure says, within 3 combined standard errors "
       "(homogeneous points with s <= 0.5, phi <= 0.45): the spring cancels y3's contact part, so "
       "y3 is not added to eq 30",
       fmt::format("{} of {}; ", pressure_agree, pressure_points) + pressure_text,
       pressure_points > 0 && pressure_agree == pressure_points ? Verdict::reproduced : Verdict::not_reproduced});
  return r;
}

}  // namespace enskog::reproduce::detail

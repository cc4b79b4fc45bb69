// The figures of `enskog reproduce cohesion`. Each writes data/figNN.csv, draws figNN.png
// and .svg and returns its findings; the closures go to closure.json. Internal to the
// cohesion reproduction.
//   Fig 1  measured y3 over the closure from contacts (no fitted coefficient) against s
//   Fig 2  the map of (phi, w): where the homogeneous state holds and where it fails
//   Fig 3  structure against w at one phi: S(k_min), clusters, local T, y3
//   Fig 4  y3 against phi for each A, with the recommended closure
//   Fig 5  inelastic spheres (e = 0.9): y3 over the closure and their structure
//   closure.json: the closure from contacts fitted (degree 0-2) on the homogeneous
//   elastic fluid points, one recommended; the paper's eq 32 per A for comparison; the map
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "enskog/analysis/cohesion_closure.hpp"
#include "enskog/reproduce/cohesion_study.hpp"
#include "enskog/reproduce/evidence.hpp"
#include "enskog/reproduce/report.hpp"

namespace enskog::reproduce::detail {

// A gas is a homogeneous steady state (the kinetic theory's premise) while
// - its density fluctuations at the box's smallest wave vector stay those of a fluid:
//   S(k_min) below kHomogeneityFactor times the Percus-Yevick S(k_min), and
// - it does not agglomerate: the number of contacts in the second half of the measured
//   run is that of the first within kSteadyTolerance plus 3 combined standard errors.
inline constexpr double kHomogeneityFactor = 2.0;
inline constexpr double kSteadyTolerance = 0.10;

// One finished point as the figures read it: the conditions from its summary (config and
// measured T), the cohesion numbers, the closure's parts and the structure.
struct CohesionRun {
  bool ok = false;
  analysis::CohesionPoint point;
  analysis::CohesionMaterial material;
  double w = 0.0, s = 0.0;
  double binary = 0.0, bound = 0.0;  // the closure's parts (no fitted coefficient)
  double predicted = 0.0;            // binary + bound: the equilibrium count of contacts
  Estimate ratio;                    // measured y3 / predicted
  Estimate y;
  Estimate y3_from_rdf;  // y3 from the finely binned g(r), the independent route
  Estimate s_kmin, largest_cluster, local_temperature;
  double s_kmin_fluid = 0.0;   // Percus-Yevick S at the box's k_min
  double contact_drift = 0.0;  // second half of the contacts over the first, less 1
  double contact_drift_err = 0.0;
  double q6 = 0.0;
  bool steady = false;
  bool homogeneous = false;
  [[nodiscard]] double s_kmin_over_fluid() const { return s_kmin.mean / s_kmin_fluid; }
  // The fraction of the equilibrium bound pairs the measured y3 implies.
  [[nodiscard]] double implied_bound_fraction() const { return (point.y3 - binary) / bound; }
};

struct CohesionContext {
  const CohesionStudy& study;
  const Results& results;
  std::filesystem::path dir;
  // read_cohesion_run of a point, read once (its summary and timeseries.csv) however many
  // figures ask.
  [[nodiscard]] const CohesionRun& run(const std::string& name) const;
  mutable std::map<std::string, CohesionRun> runs_read;
};

CohesionRun read_cohesion_run(const Results& results, const std::string& name);

FigureReport cohesion_against_closure(const CohesionContext& c);               // Fig 1
FigureReport cohesion_map(const CohesionContext& c, nlohmann::json& closure);  // Fig 2
FigureReport cohesion_structure(const CohesionContext& c);                     // Fig 3
FigureReport cohesion_inelastic(const CohesionContext& c);                     // Fig 5
// Fig 4 and the fitted closures of closure.json.
FigureReport cohesion_closure(const CohesionContext& c, nlohmann::json& closure);

}  // namespace enskog::reproduce::detail

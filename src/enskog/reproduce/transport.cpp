// `enskog reproduce transport`: the orchestration. The study is in transport_study.cpp,
// the figures in transport_figures_*.cpp.
#include "enskog/reproduce/transport.hpp"

#include <fmt/format.h>

#include "enskog/reproduce/evidence.hpp"
#include "enskog/reproduce/transport_figures.hpp"

namespace enskog::reproduce {

ReproduceResult reproduce_transport(const ReproduceOptions& options) {
  using namespace detail;
  const TransportStudy study = make_transport_study(options.full);
  StudyPlan plan;
  plan.sweep_name = "transport-" + study.mode;
  plan.mode = study.mode;
  plan.points = transport_points(study);
  plan.figures = [&](const Results& results, nlohmann::json& closure) {
    const TransportContext context{study, results, options.out_dir};
    closure["study"] = "enskog reproduce transport";
    std::vector<FigureReport> figures;
    figures.push_back(transport_viscosity(context));
    figures.push_back(transport_plateau(context));
    figures.push_back(transport_green_kubo(context));
    figures.push_back(transport_dissipation(context));
    figures.push_back(transport_cohesion(context));
    figures.push_back(transport_undriven(context));
    figures.push_back(transport_closure(context, closure));
    return figures;
  };
  plan.describe = [&](ReportHeader& header, const SweepResult& sweep) {
    header.title = "Transport closures of a granular gas, measured by enskog";
    header.citation =
        "The shear viscosity, the dissipation rate and the sheared steady state of smooth spheres against the kinetic "
        "theory of Enskog (Chapman & Cowling 1970), Lun et al. (1984) and Garzo & Dufty (1999); the open question "
        "of Ye, van der Hoef & Kuipers (2005), Chem. Eng. Res. Des. 83(A7):833-843.";
    header.closure = "the fitted viscosity closure";
    header.runs_summary = fmt::format(
        "sheared soft spheres {} + {} time units (dilute up to {}x), hard spheres {} (sheared and Green-Kubo, dilute "
        "up to 3x), undriven soft {} + {}; {} points finished before this invocation",
        study.equilibration, study.time, study.soft_dilute_cap, study.hard_time, study.undriven_equilibration,
        study.undriven_time, sweep.skipped);
  };
  return run_study(options, plan);
}

}  // namespace enskog::reproduce

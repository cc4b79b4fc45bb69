// `enskog reproduce cohesion`: the orchestration. The study is in cohesion_study.cpp, the
// figures in cohesion_figures_*.cpp.
#include "enskog/reproduce/cohesion.hpp"

#include <fmt/format.h>

#include "enskog/reproduce/cohesion_figures.hpp"
#include "enskog/reproduce/evidence.hpp"

namespace enskog::reproduce {

ReproduceResult reproduce_cohesion(const ReproduceOptions& options) {
  using namespace detail;
  const CohesionStudy study = make_cohesion_study(options.full);
  StudyPlan plan;
  plan.sweep_name = "cohesion-" + study.mode;
  plan.mode = study.mode;
  plan.points = cohesion_points(study);
  plan.figures = [&](const Results& results, nlohmann::json& closure) {
    const CohesionContext context{study, results, options.out_dir, {}};
    closure["study"] = "enskog reproduce cohesion";
    std::vector<FigureReport> figures;
    figures.push_back(cohesion_against_closure(context));
    figures.push_back(cohesion_map(context, closure));
    figures.push_back(cohesion_structure(context));
    figures.push_back(cohesion_closure(context, closure));
    figures.push_back(cohesion_inelastic(context));
    return figures;
  };
  plan.describe = [&](ReportHeader& header, const SweepResult& sweep) {
    header.title = "Cohesive granular gases: y3, structure and a closure, measured by enskog";
    header.citation =
        "Beyond Ye, van der Hoef & Kuipers (2005), Chem. Eng. Res. Des. 83(A7):833-843: their soft spheres with van "
        "der Waals cohesion (eqs 15-18) from the paper's w = 6e-8 to agglomeration, against a closure derived from eq "
        "28.";
    header.closure = "the fitted closure from contacts (export it with `enskog export closure`)";
    header.runs_summary = fmt::format(
        "soft spheres {} + {} time units (dilute up to {}x, random acceleration equilibrating twice as "
        "long); {} points finished before this invocation",
        study.equilibration, study.time, study.dilute_factor_cap, sweep.skipped);
  };
  return run_study(options, plan);
}

}  // namespace enskog::reproduce

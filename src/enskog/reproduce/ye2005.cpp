// `enskog reproduce ye2005`: the orchestration. The study's points run as one sweep
// (OUT/runs/, resumable: finished points are skipped), then the figures are drawn from
// their outcomes in order, closure.json and the report are written. The study is in
// ye2005_study.cpp, the figures in ye2005_figures_*.cpp, their shared helpers in
// evidence.cpp.
#include "enskog/reproduce/ye2005.hpp"

#include <fmt/format.h>

#include "enskog/core/error.hpp"
#include "enskog/reproduce/report.hpp"
#include "enskog/reproduce/ye2005_figures.hpp"

namespace enskog::reproduce {

ReproduceResult reproduce_ye2005(const ReproduceOptions& options) {
  using namespace detail;
  const Study study = make_study(options.full);
  StudyPlan plan;
  plan.sweep_name = "ye2005-" + study.mode;
  plan.mode = study.mode;
  plan.points = study_points(study);
  plan.figures = [&](const Results& results, nlohmann::json& closure) {
    const Context context{study, results, options.out_dir, options.fit_powers};
    std::vector<FigureReport> figures;
    nlohmann::json closures = nlohmann::json::array();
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
    for (auto& f : figures_cohesion(context, closures)) figures.push_back(std::move(f));
    closure["paper"] = "Ye, van der Hoef & Kuipers (2005), eq 32";
    closure["fit_powers"] = options.fit_powers;
    closure["closures"] = closures;
    return figures;
  };
  plan.describe = [&](ReportHeader& header, const SweepResult& sweep) {
    header.runs_summary = fmt::format(
        "soft spheres {} + {} time units (Figs 5, 7, 8: {}), hard spheres {} (Fig. 4: soft "
        "{}, hard {}); {} points finished before this invocation",
        study.equilibration, study.time, study.series_time, study.hard_time, study.fig4_soft_time, study.fig4_hard_time,
        sweep.skipped);
  };
  return run_study(options, plan);
}

}  // namespace enskog::reproduce

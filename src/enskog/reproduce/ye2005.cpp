// `enskog reproduce ye2005`: the orchestration. The study's points run as one sweep
// (OUT/runs/, resumable: finished points are skipped), then the figures are drawn from
// their outcomes in order, closure.json and the report are written. The study is in
// ye2005_study.cpp, the figures in ye2005_figures_*.cpp, their shared helpers in
// evidence.cpp.
#include "enskog/reproduce/ye2005.hpp"

#include <fmt/format.h>

#include <chrono>
#include <ctime>

#include "enskog/core/error.hpp"
#include "enskog/core/version.hpp"
#include "enskog/reproduce/plot.hpp"
#include "enskog/reproduce/report.hpp"
#include "enskog/reproduce/ye2005_figures.hpp"
#include "enskog/serial/atomic_file.hpp"
#include "enskog/sweep/sweep_runner.hpp"

namespace enskog::reproduce {

namespace {

namespace fs = std::filesystem;

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buffer;
}

}  // namespace

ReproduceResult reproduce_ye2005(const ReproduceOptions& options) {
  using namespace detail;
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

#include "enskog/reproduce/study_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <ctime>
#include <string>

#include "enskog/core/error.hpp"
#include "enskog/core/version.hpp"
#include "enskog/reproduce/plot.hpp"
#include "enskog/serial/atomic_file.hpp"

namespace enskog::reproduce {

namespace fs = std::filesystem;

SweepResult run_study_sweep(const SweepSpec& spec, const ReproduceOptions& options) {
  const fs::path& dir = options.out_dir;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec) && !fs::exists(dir / "runs" / "sweep.json") && !options.force) {
    throw Error("output directory '" + dir.string() +
                "' is not empty and holds no reproduction; use --force to write into it or --out elsewhere");
  }
  fs::create_directories(dir / "data", ec);
  if (ec) throw Error("cannot create '" + (dir / "data").string() + "': " + ec.message());
  SweepOptions sweep_options;
  sweep_options.out_dir = dir / "runs";
  sweep_options.parallel = options.parallel;
  sweep_options.progress = options.progress;
  sweep_options.log = options.log;
  return run_sweep(spec, sweep_options);
}

void count_verdicts(const std::vector<FigureReport>& figures, ReproduceResult& result) {
  for (const auto& f : figures) {
    for (const auto& x : f.findings) {
      result.reproduced += x.verdict == Verdict::reproduced ? 1 : 0;
      result.partly += x.verdict == Verdict::partly ? 1 : 0;
      result.not_reproduced += x.verdict == Verdict::not_reproduced ? 1 : 0;
    }
  }
}

void append_failed_points(const std::vector<std::string>& failed, std::vector<FigureReport>& figures) {
  if (failed.empty()) return;
  FigureReport f;
  f.number = 0;
  f.title = "Failed points";
  for (const auto& text : failed) f.findings.push_back({"a simulation point failed", text, Verdict::not_reproduced});
  figures.push_back(f);
}

ReportHeader study_header(const ReproduceOptions& options, const std::string& mode, const std::string& started,
                          double wall_seconds, std::size_t points, const SweepResult& sweep) {
  ReportHeader header;
  header.command = options.command;
  header.mode = mode;
  header.code_version = std::string(version) + " (" + git_version + ")";
  header.started = started;
  header.wall_seconds = wall_seconds;
  header.points = static_cast<int>(points);
  header.points_failed = sweep.failed;
  return header;
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buffer;
}

std::vector<NamedPoint> with_study_seed(std::vector<NamedPoint> points, std::uint64_t seed) {
  for (auto& point : points) {
    for (auto& [key, value] : point.values) {
      if (key == "run.seed") value = std::to_string(std::stoull(value) + seed - 1);
    }
  }
  return points;
}

ReproduceResult run_study(const ReproduceOptions& options, const StudyPlan& plan) {
  require_gnuplot();
  const auto start = std::chrono::steady_clock::now();
  const std::string started = now_text();
  if (options.seed < 1) throw Error("--seed", std::to_string(options.seed), "must be >= 1");
  const SweepSpec spec =
      make_sweep(plan.sweep_name, toml::table{}, with_study_seed(plan.points, options.seed), options.parallel);
  const SweepResult sweep = run_study_sweep(spec, options);
  const detail::Results results(sweep);

  if (options.log) fmt::print(stderr, "drawing the figures and writing the report\n");
  nlohmann::json closure = {
      {"code_version", git_version}, {"enskog_version", version}, {"mode", plan.mode}, {"seed", options.seed}};
  std::vector<FigureReport> figures = plan.figures(results, closure);
  write_file_atomically(options.out_dir / "closure.json", closure.dump(2) + "\n");

  ReproduceResult result;
  count_verdicts(figures, result);
  result.failed_points = sweep.failed;
  ReportHeader header = study_header(options, plan.mode, started,
                                     std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                                     plan.points.size(), sweep);
  plan.describe(header, sweep);
  append_failed_points(results.failed(), figures);
  write_report(options.out_dir, header, figures);
  result.report = options.out_dir / "report.md";
  return result;
}

}  // namespace enskog::reproduce

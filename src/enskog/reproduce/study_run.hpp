// What every `enskog reproduce` study shares: its options and result, the check of the
// output directory, and the sweep that runs its points (OUT/runs/, resumable).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "enskog/reproduce/evidence.hpp"
#include "enskog/reproduce/report.hpp"
#include "enskog/sweep/sweep_runner.hpp"
#include "enskog/sweep/sweep_spec.hpp"

namespace enskog::reproduce {

struct ReproduceOptions {
  std::filesystem::path out_dir;
  bool full = false;                         // the paper's run lengths and point density
  int parallel = 0;                          // points at once; 0: one per core
  bool progress = false;                     // status line on a terminal
  bool log = true;                           // a line per finished point
  bool force = false;                        // write into a non-empty directory that holds no reproduction
  std::vector<double> fit_powers{3.0, 4.0};  // ye2005: the closure y3 = sum C_i phi^i
  std::uint64_t seed = 1;                    // every point's run.seed moves by seed - 1
  std::string command;                       // as typed, for the report
};

struct ReproduceResult {
  int reproduced = 0;
  int partly = 0;
  int not_reproduced = 0;
  int failed_points = 0;
  std::filesystem::path report;
};

// Refuses (enskog::Error) a non-empty directory that holds no reproduction unless forced,
// creates OUT/data, and runs the sweep in OUT/runs. The result points into spec, which
// must outlive it.
SweepResult run_study_sweep(const SweepSpec& spec, const ReproduceOptions& options);

// The tally of a study's verdicts.
void count_verdicts(const std::vector<FigureReport>& figures, ReproduceResult& result);

// The report's section listing failed points ("name: error"), or nothing when none failed.
void append_failed_points(const std::vector<std::string>& failed, std::vector<FigureReport>& figures);

// The report header's common part: the command, mode, version, start, wall time and the
// point counts.
ReportHeader study_header(const ReproduceOptions& options, const std::string& mode, const std::string& started,
                          double wall_seconds, std::size_t points, const SweepResult& sweep);

// Now, as "YYYY-MM-DD HH:MM:SS UTC".
std::string now_text();

// A study as run_study takes it: its sweep's name and points, the figures drawn from the
// results (which fill closure.json's object), and its part of the report header.
struct StudyPlan {
  std::string sweep_name;  // e.g. "transport-quick"
  std::string mode;        // "quick" or "full"
  std::vector<NamedPoint> points;
  std::function<std::vector<FigureReport>(const detail::Results&, nlohmann::json& closure)> figures;
  std::function<void(ReportHeader&, const SweepResult&)> describe;
};

// The points with every run.seed moved by seed - 1: seed 1 leaves them as they are, and
// another seed gives the same study with independent random streams.
std::vector<NamedPoint> with_study_seed(std::vector<NamedPoint> points, std::uint64_t seed);

// What every study does: the sweep (OUT/runs, resumable), the figures, closure.json (the
// figures' object with the code version and the mode) and the report.
ReproduceResult run_study(const ReproduceOptions& options, const StudyPlan& plan);

}  // namespace enskog::reproduce

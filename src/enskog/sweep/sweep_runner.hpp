// Runs the points of a sweep in parallel, each in its own directory
// (OUT/points/<name>/, an ordinary `enskog run` output), and keeps OUT/results.csv, one
// row per finished point, rewritten atomically after every point. A point counts as
// finished when its summary.json exists (written last, atomically) and its config.toml
// is the point's config; rerunning a sweep skips finished points and redoes the rest.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "enskog/sweep/sweep_spec.hpp"

namespace enskog {

struct SweepOptions {
  std::filesystem::path out_dir;
  int parallel = 0;       // points at once; 0: the spec's, else one per core / run.threads
  bool progress = false;  // a redrawn status line (terminals)
  bool log = true;        // one line per finished point on stderr
  bool force = false;     // redo finished points whose stored config differs from the sweep's
};

struct PointOutcome {
  const SweepPoint* point = nullptr;
  std::filesystem::path dir;
  enum class Status { pending, skipped, finished, failed } status = Status::pending;
  std::string error;  // failed points: the message
  nlohmann::json summary;
};

struct SweepResult {
  std::vector<PointOutcome> points;  // in the spec's order
  int finished = 0;                  // run now
  int skipped = 0;                   // finished before
  int failed = 0;
};

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options);

// The directory of a point inside a sweep's output directory.
std::filesystem::path point_directory(const std::filesystem::path& out_dir, const SweepPoint& point);

// results.csv as text (header and one row per finished or failed point).
std::string results_table(const SweepSpec& spec, const std::vector<PointOutcome>& outcomes);

}  // namespace enskog

// Runs the points of a sweep in parallel, each in its own directory
// (OUT/points/<name>/, an ordinary `enskog run` output), and keeps OUT/results.csv, one
// row per finished point, rewritten atomically after every point. A point counts as
// finished when its summary.json exists (written last, atomically) and its config.toml
// is the point's config; rerunning a sweep skips finished points and redoes the rest.
//
// A sweep can be split into shards (`--shard i/n`, Slurm job arrays; MPI ranks): shard i
// runs the points whose index in the spec is i modulo n, and any number of shards may run
// at once in one output directory. Each point then runs under its own lock
// (OUT/.locks/<name>), and results.csv is rewritten under OUT/.results.lock from every
// point finished on disk, so the last shard to finish leaves the whole table.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "enskog/sweep/sweep_spec.hpp"

namespace enskog {

struct Shard {
  int index = 0;  // 0 <= index < count
  int count = 1;
  [[nodiscard]] bool owns(std::size_t point) const {
    return static_cast<int>(point % static_cast<std::size_t>(count)) == index;
  }
  [[nodiscard]] bool whole() const { return count == 1; }
};
// "i/n" (as given to --shard); throws enskog::Error naming --shard and the allowed range.
Shard parse_shard(const std::string& text);

struct SweepOptions {
  std::filesystem::path out_dir;
  int parallel = 0;       // points at once; 0: the spec's, else one per core / run.threads
  int cores = 0;          // cores this process may use (0: all; MPI ranks share a node's)
  bool progress = false;  // a redrawn status line (terminals)
  bool log = true;        // one line per finished point on stderr
  bool force = false;     // redo finished points whose stored config differs from the sweep's
  Shard shard;
};

struct PointOutcome {
  const SweepPoint* point = nullptr;
  std::filesystem::path dir;
  enum class Status { pending, skipped, finished, failed } status = Status::pending;
  std::string error;  // failed points: the message
  nlohmann::json summary;
};

struct SweepResult {
  std::vector<PointOutcome> points;  // in the spec's order; other shards' points as found on disk
  int owned = 0;                     // points of this shard (all, unsharded)
  int finished = 0;                  // of those: run now
  int skipped = 0;                   // finished before
  int failed = 0;
  int elsewhere = 0;  // running under another process's lock, left to it
};

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options);

// Creates (or checks) the sweep's output directory and writes OUT/sweep.json, as
// run_sweep does first; for MPI rank 0 to do once before the ranks start.
void prepare_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir, bool force);

// The directory of a point inside a sweep's output directory.
std::filesystem::path point_directory(const std::filesystem::path& out_dir, const SweepPoint& point);

// results.csv as text (header and one row per finished or failed point).
std::string results_table(const SweepSpec& spec, const std::vector<PointOutcome>& outcomes);

// Writes OUT/results.csv atomically under OUT/.results.lock, after adding the points that
// other shards finished on disk to outcomes (so that no shard overwrites another's rows).
void write_results(const SweepSpec& spec, const std::filesystem::path& out_dir, std::vector<PointOutcome>& outcomes);

}  // namespace enskog

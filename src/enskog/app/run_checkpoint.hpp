// The checkpoint of an `enskog run` (OUT/checkpoint.bin, serial/checkpoint.hpp's format).
// Its payload, in order:
//
//   "enskog_run"   enskog version, git version, the resolved config text
//   "system"       box, mass, diameter, time, every particle array (store order, ids,
//                  forces included)
//   "observers"    each observer's save_state, in construction order
//   the model's part, written by its run loop: its loop counters, the driver's
//                  save_state, the engine's save_state
//
// A checkpoint is written only between two advances of the engine (at a sample), from
// the state the run continues with, and writing it changes nothing: so the run after a
// resume is the uninterrupted one. The model loops write through RunCheckpointer.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "enskog/app/run_context.hpp"
#include "enskog/serial/checkpoint.hpp"

namespace enskog {

inline constexpr const char* checkpoint_file_name = "checkpoint.bin";

using ModelStateWriter = std::function<void(CheckpointWriter&)>;

// Writes the checkpoints of one run: at the end, and at safe points when one is due.
class RunCheckpointer {
 public:
  // every: progress (steps or simulated time) between checkpoints, 0: never by progress;
  // wall seconds from run.checkpoint_seconds; progress_now: where the run starts.
  RunCheckpointer(RunContext& context, double every, double progress_now);
  // A safe point: writes a checkpoint if one is due by progress, wall time or a signal;
  // after a signal it then throws RunInterrupted.
  void at_safe_point(double progress, const ModelStateWriter& model_state);
  void write(const ModelStateWriter& model_state);

 private:
  RunContext& context_;
  double every_;
  double seconds_;
  double last_progress_;
  std::chrono::steady_clock::time_point last_wall_;
};

// Opens the checkpoint of dir for resuming with config: refuses one of another enskog
// version, another config (run.checkpoint_* may differ) or a damaged file, with an
// Error that says which. The reader is left at the "system" part.
CheckpointReader open_run_checkpoint(const std::filesystem::path& dir, const RunConfig& config);
System restore_system(CheckpointReader& in);
void restore_observers(CheckpointReader& in, std::vector<std::unique_ptr<Observer>>& observers);

// The config a checkpoint in dir was written with (for `enskog run --resume DIR`).
RunConfig checkpoint_config(const std::filesystem::path& dir);
// Whether dir holds a checkpoint this enskog can resume (exists, intact, same version).
bool resume_possible(const std::filesystem::path& dir);

}  // namespace enskog

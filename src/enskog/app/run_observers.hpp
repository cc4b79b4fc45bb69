// The observers of one run, built from its config in one place, in the order that
// checkpoints store them: `enskog run` (run_simulation.cpp) and the checkpoint fuzz target
// build them alike, so a checkpoint always meets the observers that wrote it.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "enskog/config/run_config.hpp"
#include "enskog/measure/observer.hpp"
#include "enskog/measure/thermo_observer.hpp"

namespace enskog {

struct RunObservers {
  std::vector<std::unique_ptr<Observer>> all;  // checkpoint order
  ThermoObserver* thermo = nullptr;            // the first of them, which the summary reads
};

// system: the run's System (the snapshot observer reads it in finish()). resuming: the
// observers continue the files in out_dir instead of starting them afresh.
RunObservers make_run_observers(const RunConfig& config, const System& system, const std::filesystem::path& out_dir,
                                bool resuming);

}  // namespace enskog

// What a model's run loop gets from `enskog run`: the validated config, the System built
// from it, the observers, and the summary to add its own results to. The loops
// themselves live in run_soft.cpp and run_hard.cpp and are selected by name through
// model_registry.hpp. A resumed run also gets the checkpoint, read up to the model's
// own part (see run_checkpoint.hpp).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/system.hpp"
#include "enskog/measure/observer.hpp"
#include "enskog/measure/thermo_observer.hpp"
#include "enskog/serial/checkpoint.hpp"

namespace enskog {

struct RunContext {
  const RunConfig& config;
  const RunOptions& options;
  System& system;
  std::vector<std::unique_ptr<Observer>>& observers;
  ThermoObserver& thermo;
  nlohmann::json& summary;
  CheckpointReader* resume = nullptr;  // set when continuing from a checkpoint

  void observe(const Sample& sample) const {
    for (auto& o : observers) o->observe(sample);
  }
};

// Energy input of random kicks of amplitude a every `interval` (m a^2 interval / 6 per
// particle and unit time) balanced against the Enskog collisional loss
// (1 - e^2) omega T / 2 with the Carnahan-Starling g0: a first guess for tuning.
double random_acceleration_guess(const RunConfig& config, const System& system, double interval);

}  // namespace enskog

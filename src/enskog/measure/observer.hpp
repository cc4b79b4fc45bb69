// Measurements are observers: the run loop hands each of them a Sample every
// sample_every steps (soft) or sample_interval (hard), and at the end each writes its files and its part of
// summary.json. A new measurement is a new Observer subclass constructed in
// make_run_observers (app/run_observers.cpp); it saves what it has accumulated into checkpoints.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "enskog/core/system.hpp"
#include "enskog/hard/collision_sums.hpp"
#include "enskog/serial/checkpoint.hpp"
#include "enskog/soft/pair_sums.hpp"

namespace enskog {

struct Sample {
  std::uint64_t step = 0;
  double time = 0.0;
  bool measuring = false;  // false during equilibration
  const System* system = nullptr;
  const PairSums* pairs = nullptr;            // soft model: the pair loop of this step
  const CollisionSums* collisions = nullptr;  // hard model: the collisions since the last sample
  double temperature = 0.0;                   // instantaneous T of the velocities now
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void observe(const Sample& sample) = 0;
  // Writes the observer's files into dir and its results into summary.
  virtual void finish(const std::filesystem::path& dir, nlohmann::json& summary) = 0;
  // Everything accumulated so far, for checkpoints: restore_state, on an observer built
  // with the same settings, reads back what save_state wrote, so that the resumed run's
  // output is that of an uninterrupted one.
  virtual void save_state(CheckpointWriter& out) = 0;
  virtual void restore_state(CheckpointReader& in) = 0;
};

}  // namespace enskog

// One `enskog run`: builds the system, engine, driver and observers from a validated
// RunConfig, runs equilibration and measurement, and writes the output directory
// (config.toml, timeseries.csv, summary.json, histograms, rdf.csv).
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "enskog/config/run_config.hpp"
#include "enskog/contact/normal_contact_law.hpp"
#include "enskog/core/system.hpp"

namespace enskog {

struct RunOptions {
  std::filesystem::path out_dir = "out";
  bool force = false;     // allow a non-empty output directory
  bool progress = false;  // print a progress line to stderr
  bool resume = false;    // continue from out_dir's checkpoint (see run_checkpoint.hpp)
};

// The state a new run of config starts from (positions of system.init with run.seed,
// velocities from the init file or Maxwellian at drive.temperature), before the
// engine's first force evaluation; `enskog export lammps` writes the same state.
System initial_system(const RunConfig& config);

// Where a soft run's loop stops next from step: the next sample (a multiple of every) or
// the end of equilibration, whichever comes first, and at most total. The engine's
// advance() ends each piece with the velocities at full steps, so these pieces are part
// of the trajectory's bits.
[[nodiscard]] inline std::uint64_t next_soft_stop(std::uint64_t step, std::uint64_t every, std::uint64_t equilibration,
                                                  std::uint64_t total) {
  std::uint64_t next = std::min(total, (step / every + 1) * every);
  if (step < equilibration) next = std::min(next, equilibration);
  return next;
}

// Returns the summary that was written to out_dir/summary.json. With options.resume the
// run continues from out_dir/checkpoint.bin, which must have been written with config.
nlohmann::json run_simulation(const RunConfig& config, const RunOptions& options);

// A TOML table as JSON (the summary's "parameters").
nlohmann::json toml_to_json(const toml::table& table);

// The config.toml a run writes: every setting, defaults filled in.
std::string resolved_config_text(const RunConfig& config);

// The contact law of the settings for spheres of the given mass and diameter.
NormalContactLaw make_contact_law(const ContactSettings& contact, double mass, double diameter);

// Checks that dir is empty (or absent) unless force, and writable; creates it.
void prepare_output_directory(const std::filesystem::path& dir, bool force);

}  // namespace enskog

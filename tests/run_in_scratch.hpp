// Runs a config text through run_simulation in a scratch directory of its own
// (enskog_<name> under the test process's scratch root), lets `inspect` look at the
// files, removes the directory and returns summary.json.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "enskog/app/run_simulation.hpp"
#include "test_support.hpp"

namespace enskog::testing {

inline nlohmann::json run_in_scratch(const std::string& name, const std::string& toml_text,
                                     const std::function<void(const std::filesystem::path&)>& inspect = {}) {
  RunOptions options;
  options.out_dir = scratch_root() / ("enskog_" + name);
  options.force = true;
  nlohmann::json summary = run_simulation(parse_run_config(toml::parse(toml_text)), options);
  if (inspect) inspect(options.out_dir);
  std::filesystem::remove_all(options.out_dir);
  return summary;
}

}  // namespace enskog::testing

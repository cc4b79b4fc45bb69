// A parameter sweep: one base run config and the points that vary it, each point a set
// of `section.key = value` overrides (short names such as phi, e, A, K, T are accepted
// for the common ones). Every point is validated as a full RunConfig when the sweep is
// read, so a bad point fails before anything runs.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "enskog/config/run_config.hpp"

namespace enskog {

struct SweepPoint {
  std::string name;                                         // directory name, from the overrides
  std::vector<std::pair<std::string, std::string>> values;  // dotted key -> value as TOML text
  RunConfig config;
};

struct SweepSpec {
  std::string name;
  std::vector<SweepPoint> points;
  std::vector<std::string> varied_keys;  // dotted keys that some point sets, in first-seen order
  int parallel = 0;                      // points run at once; 0 = one per core (divided by run.threads)
};

// The dotted config key a sweep parameter name stands for: "phi" -> "system.phi", "e" ->
// "contact.restitution", ...; a dotted key is returned unchanged; anything else throws.
std::string sweep_key(const std::string& name);

// Reads SWEEP.toml:
//   [sweep]  name = "...", parallel = 2, base = "base.toml" (relative to this file)
//   [base]   inline base config ([base.system], [base.contact], ...), instead of or on top of a base file
//   [vary]   phi = [0.1, 0.2], e = [1.0, 0.9]      -> the product of the lists
//   [[point]] phi = 0.5, driver = "random_acceleration"   -> explicit points (added after the product)
SweepSpec load_sweep(const std::filesystem::path& path);
SweepSpec parse_sweep(const toml::table& table, const std::filesystem::path& base_dir = {});

// Builds a sweep in code (enskog reproduce): the base config table and, per point, the
// overrides as (key, TOML value text) pairs.
SweepSpec make_sweep(const std::string& name, const toml::table& base,
                     const std::vector<std::vector<std::pair<std::string, std::string>>>& points, int parallel = 0);

// The same with a name per point (it may contain '/', which makes a subdirectory).
struct NamedPoint {
  std::string name;
  std::vector<std::pair<std::string, std::string>> values;
};
SweepSpec make_sweep(const std::string& name, const toml::table& base, const std::vector<NamedPoint>& points,
                     int parallel = 0);

}  // namespace enskog

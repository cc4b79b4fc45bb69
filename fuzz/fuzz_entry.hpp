// The entry points of the fuzz targets (fuzz_*.cpp) and of their corpus regression test
// (tests/unit/test_fuzz_corpus.cpp): each takes arbitrary bytes and feeds them to one
// reader of enskog's input. A bad input must end in enskog::Error (or toml::parse_error,
// which the readers' callers turn into one); anything else escaping, a crash or a
// sanitizer report is a bug.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "enskog/app/run_checkpoint.hpp"
#include "enskog/app/run_observers.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/version.hpp"
#include "enskog/drive/registry.hpp"
#include "enskog/serial/checkpoint.hpp"
#include "enskog/sweep/sweep_spec.hpp"

namespace enskog::fuzz {

// The config loader. A config that is accepted must also read back from the
// config.toml a run writes of it (a checkpoint stores that text and refuses to resume
// when it does not read back the same): a failure there is a bug, not a bad input.
inline void config_entry(std::string_view text) {
  RunConfig config;
  try {
    config = parse_run_config(toml::parse(text));
  } catch (const toml::parse_error&) {
    return;
  } catch (const Error&) {
    return;
  }
  const std::string resolved = resolved_config_text(config);
  RunConfig again;
  try {
    again = parse_run_config(toml::parse(resolved));
  } catch (const std::exception& e) {
    throw std::logic_error(std::string("an accepted config does not read back: ") + e.what() + "\n" + resolved);
  }
  if (resolved_config_text(again) != resolved) {
    throw std::logic_error("an accepted config reads back as another:\n" + resolved);
  }
}

// The sweep file parser; base files are looked up in base_dir.
inline void sweep_entry(std::string_view text, const std::filesystem::path& base_dir) {
  try {
    (void)parse_sweep(toml::parse(text), base_dir);
  } catch (const toml::parse_error&) {
  } catch (const Error&) {
  }
}

namespace detail {

inline void append_string(std::string& out, std::string_view s) {
  const std::uint64_t n = s.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof(n));
  out.append(s);
}

// A checkpoint file around payload with a correct header (magic, version, size, checksum).
inline std::string wrap_payload(std::string_view payload) {
  std::string file("ENSKOGCK", 8);
  const std::uint32_t format = checkpoint_format_version;
  const std::uint32_t reserved = 0;
  const std::uint64_t size = payload.size();
  const std::uint64_t checksum = fnv1a64(payload);
  file.append(reinterpret_cast<const char*>(&format), 4);
  file.append(reinterpret_cast<const char*>(&reserved), 4);
  file.append(reinterpret_cast<const char*>(&size), 8);
  file.append(reinterpret_cast<const char*>(&checksum), 8);
  file.append(payload);
  return file;
}

// What `enskog run --resume` reads of a checkpoint before it builds the engine: the
// header and config, the system, the observers, the loop counters and the driver.
inline void read_run_checkpoint(const std::filesystem::path& dir) {
  const RunConfig config = checkpoint_config(dir);
  CheckpointReader in = open_run_checkpoint(dir, config);
  const System system = restore_system(in);
  RunObservers observers = make_run_observers(config, system, dir, true);
  restore_observers(in, observers.all);
  if (config.hard()) {
    in.expect_tag("hard_run");
    for (int i = 0; i < 6; ++i) (void)in.get<std::uint64_t>();
  } else {
    in.expect_tag("soft_run");
    (void)in.get<std::uint64_t>();
  }
  (void)in.get<double>();
  DriverContext context;
  context.seed = static_cast<std::uint64_t>(config.run.seed);
  make_driver(config.drive, context)->restore_state(in);
}

}  // namespace detail

// The checkpoint reader. The first byte picks what the rest is:
//   0: the whole checkpoint file (header checks, checksum);
//   1: a payload, given a correct header (so the payload's parts are reached);
//   2: a payload after its "enskog_run" tag and this build's versions (so the config,
//      system and observer parts are reached whatever version wrote the corpus).
// dir is a scratch directory: the file is written to dir/checkpoint.bin.
inline void checkpoint_entry(std::string_view data, const std::filesystem::path& dir) {
  const int mode = data.empty() ? 0 : static_cast<unsigned char>(data.front()) % 3;
  const std::string_view rest = data.empty() ? data : data.substr(1);
  std::string file;
  if (mode == 0) {
    file = rest;
  } else if (mode == 1) {
    file = detail::wrap_payload(rest);
  } else {
    std::string payload;
    detail::append_string(payload, "enskog_run");
    detail::append_string(payload, version);
    detail::append_string(payload, git_version);
    payload.append(rest);
    file = detail::wrap_payload(payload);
  }
  std::filesystem::create_directories(dir);
  {
    std::ofstream out(dir / checkpoint_file_name, std::ios::binary | std::ios::trunc);
    out.write(file.data(), static_cast<std::streamsize>(file.size()));
    if (!out) throw std::runtime_error("cannot write the scratch checkpoint in " + dir.string());
  }
  // The time series a resumed run truncates back to the checkpoint's length.
  { std::ofstream(dir / "timeseries.csv", std::ios::trunc); }
  std::filesystem::resize_file(dir / "timeseries.csv", 1 << 16);
  try {
    detail::read_run_checkpoint(dir);
  } catch (const Error&) {
  }
}

}  // namespace enskog::fuzz

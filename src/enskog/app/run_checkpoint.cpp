#include "enskog/app/run_checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "enskog/app/interrupt.hpp"
#include "enskog/core/version.hpp"

namespace enskog {

namespace {

// The config as compared on resume: the checkpoint keys may change between sessions.
std::string comparable_config_text(const RunConfig& config) {
  toml::table table = config.to_toml();
  if (auto* run = table["run"].as_table()) {
    for (const char* key : {"checkpoint_every", "checkpoint_interval", "checkpoint_seconds"}) run->erase(key);
  }
  std::ostringstream s;
  s << table;
  return s.str();
}

// "section.key" -> "value" of a TOML text as to_toml writes it (one key per line).
std::map<std::string, std::string> keys_of(const std::string& text) {
  std::map<std::string, std::string> keys;
  std::istringstream s(text);
  std::string section;
  for (std::string line; std::getline(s, line);) {
    if (!line.empty() && line.front() == '[') {
      section = line.substr(1, line.find(']') - 1) + ".";
    } else if (const auto eq = line.find(" = "); eq != std::string::npos) {
      keys[section + line.substr(0, eq)] = line.substr(eq + 3);
    }
  }
  return keys;
}

// The keys where the checkpoint's config and this run's differ, for the message.
std::string differences(const std::string& theirs, const std::string& ours) {
  const auto a = keys_of(theirs);
  const auto b = keys_of(ours);
  std::vector<std::string> found;
  for (const auto& [key, value] : a) {
    const auto other = b.find(key);
    if (other == b.end()) {
      found.push_back(fmt::format("{} = {} there, absent here", key, value));
    } else if (other->second != value) {
      found.push_back(fmt::format("{} = {} there, {} here", key, value, other->second));
    }
  }
  for (const auto& [key, value] : b) {
    if (!a.contains(key)) found.push_back(fmt::format("{} absent there, {} here", key, value));
  }
  if (found.empty()) return "they differ";
  if (found.size() > 4) {
    found.resize(4);
    found.back() = "...";
  }
  std::string out;
  for (const auto& f : found) out += (out.empty() ? "" : "; ") + f;
  return out;
}

// Reads the "enskog_run" part and checks the version; returns the config text.
std::string read_header(CheckpointReader& in) {
  in.expect_tag("enskog_run");
  const std::string their_version = in.get_string();
  const std::string their_git = in.get_string();
  if (their_version != version || their_git != git_version) {
    throw Error(fmt::format("checkpoint '{}' was written by another enskog version ({}, {}); this is {}, {}",
                            in.where(), their_version, their_git, version, git_version));
  }
  return in.get_string();
}

RunConfig parse_config_text(const std::string& text, const CheckpointReader& in) {
  try {
    return parse_run_config(toml::parse(text));
  } catch (const toml::parse_error& e) {
    in.fail(std::string("its config does not parse: ") + std::string(e.description()));
  } catch (const Error& e) {
    in.fail(std::string("its config is invalid: ") + e.what());
  }
}

}  // namespace

RunCheckpointer::RunCheckpointer(RunContext& context, double every, double progress_now)
    : context_(context),
      every_(every),
      seconds_(context.config.run.checkpoint_seconds),
      last_progress_(progress_now),
      last_wall_(std::chrono::steady_clock::now()) {}

void RunCheckpointer::at_safe_point(double progress, const ModelStateWriter& model_state) {
  const int signal = pending_interrupt();
  bool due = signal != 0 || (every_ > 0.0 && progress >= last_progress_ + every_ * (1.0 - 1e-12));
  if (!due && seconds_ > 0.0) {
    due = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_wall_).count() >= seconds_;
  }
  if (!due) return;
  write(model_state);
  last_progress_ = progress;
  if (signal != 0) throw RunInterrupted(signal, context_.options.out_dir);
}

void RunCheckpointer::write(const ModelStateWriter& model_state) {
  const RunContext& c = context_;
  CheckpointWriter out;
  out.tag("enskog_run");
  out.put(version);
  out.put(git_version);
  out.put(resolved_config_text(c.config));
  out.tag("system");
  out.put(c.system.box);
  out.put(c.system.mass);
  out.put(c.system.diameter);
  out.put(c.system.time);
  const Particles& p = c.system.particles;
  for (const auto* a : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz}) out.put(*a);
  out.put(p.id);
  out.tag("observers");
  out.put(static_cast<std::uint64_t>(c.observers.size()));
  for (const auto& o : c.observers) o->save_state(out);
  model_state(out);
  write_checkpoint(c.options.out_dir / checkpoint_file_name, out);
  last_wall_ = std::chrono::steady_clock::now();
}

CheckpointReader open_run_checkpoint(const std::filesystem::path& dir, const RunConfig& config) {
  const auto path = dir / checkpoint_file_name;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw Error("cannot resume: no checkpoint " + path.string() + " (the run stopped before writing one?)");
  }
  CheckpointReader in = read_checkpoint(path);
  const std::string text = read_header(in);
  const std::string theirs = comparable_config_text(parse_config_text(text, in));
  const std::string ours = comparable_config_text(config);
  if (theirs != ours) {
    throw Error(
        fmt::format("checkpoint '{}' was written with another config: {}", path.string(), differences(theirs, ours)));
  }
  return in;
}

System restore_system(CheckpointReader& in) {
  in.expect_tag("system");
  System s;
  in.get(s.box);
  in.get(s.mass);
  in.get(s.diameter);
  in.get(s.time);
  Particles& p = s.particles;
  in.get(p.x);
  const std::size_t n = p.x.size();
  for (auto* a : {&p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz}) in.get_sized(*a, n, "a particle array");
  in.get_sized(p.id, n, "the particle ids");
  return s;
}

void restore_observers(CheckpointReader& in, std::vector<std::unique_ptr<Observer>>& observers) {
  in.expect_tag("observers");
  if (in.get<std::uint64_t>() != observers.size()) in.fail("another number of observers");
  for (auto& o : observers) o->restore_state(in);
}

RunConfig checkpoint_config(const std::filesystem::path& dir) {
  const auto path = dir / checkpoint_file_name;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("cannot resume: no checkpoint " + path.string());
  CheckpointReader in = read_checkpoint(path);
  const std::string text = read_header(in);
  RunConfig config = parse_config_text(text, in);
  if (resolved_config_text(config) != text) in.fail("its config does not read back to the same text");
  return config;
}

bool resume_possible(const std::filesystem::path& dir) {
  try {
    (void)checkpoint_config(dir);
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace enskog

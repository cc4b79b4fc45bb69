// `enskog run CONFIG.toml [--set key=value ...] [--out DIR] [--force]`
// `enskog run [CONFIG.toml] --resume DIR`: continue DIR's run from its checkpoint
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "enskog/app/interrupt.hpp"
#include "enskog/app/run_checkpoint.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/error.hpp"

namespace enskog::cli {

namespace {

struct RunArgs {
  std::string config;
  std::vector<std::string> overrides;
  std::string out;
  std::string resume;
  bool force = false;
  bool quiet = false;
};

// A run killed before its first checkpoint (written after run.checkpoint_seconds of wall
// time) left its config.toml and partial files but nothing to resume from: it starts
// again from that config, and says so. Returns true where DIR holds a checkpoint (resume
// as usual). The caller has refused a DIR with neither a checkpoint nor a config.toml. A
// finished run (summary.json) without a checkpoint is refused, since a new run would
// overwrite its results.
bool restart_without_checkpoint(const std::filesystem::path& dir, const RunConfig& config, bool config_given) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir / checkpoint_file_name, ec)) return true;
  const fs::path dir_config = dir / "config.toml";
  if (fs::exists(dir / "summary.json", ec)) {
    throw Error("cannot resume: no checkpoint " + (dir / checkpoint_file_name).string() + ", and the run in '" +
                dir.string() + "' has finished (summary.json); start a new run with --out elsewhere");
  }
  if (config_given && resolved_config_text(load_run_config(dir_config)) != resolved_config_text(config)) {
    throw Error("cannot resume: no checkpoint in '" + dir.string() + "', and CONFIG differs from its config.toml");
  }
  fmt::print(stderr,
             "enskog: no checkpoint in '{}' (the run stopped before its first one); starting it again from {}\n",
             dir.string(), dir_config.string());
  return false;
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run one simulation (soft or hard spheres) from a TOML config");
  cmd->add_option("config", args->config, "Config file (TOML), see examples/; with --resume optional");
  cmd->add_option("--set", args->overrides, "Override a key: --set system.phi=0.3 (repeatable)");
  cmd->add_option("--out", args->out, "Output directory (default: out/<config name>)");
  cmd->add_flag("--force", args->force, "Write into a non-empty output directory");
  cmd->add_option("--resume", args->resume,
                  "Continue the run in DIR from its checkpoint (its config, or CONFIG which must match)");
  cmd->add_flag("--quiet", args->quiet, "No progress line");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    const bool resuming = !args->resume.empty();
    if (!resuming && args->config.empty()) throw Error("enskog run needs a config file (or --resume DIR)");
    if (resuming && args->force) throw Error("--force does not apply to --resume (the directory is continued)");
    if (resuming && !args->out.empty() && std::filesystem::path(args->out) != std::filesystem::path(args->resume)) {
      throw Error("--out '" + args->out + "' differs from --resume '" + args->resume + "' (a run resumes in place)");
    }
    if (resuming && args->config.empty() && !args->overrides.empty()) {
      throw Error("--set with --resume needs the config file as well (and must match the checkpoint)");
    }
    if (resuming && !std::filesystem::exists(std::filesystem::path(args->resume) / checkpoint_file_name) &&
        !std::filesystem::exists(std::filesystem::path(args->resume) / "config.toml")) {
      throw Error("cannot resume: no checkpoint and no config.toml in '" + args->resume +
                  "' (is it a run's output directory?)");
    }
    // Resuming without CONFIG: the directory's config.toml (else the checkpoint's own);
    // either way it must match the checkpoint's.
    const auto dir_config = std::filesystem::path(args->resume) / "config.toml";
    const RunConfig config = !resuming || !args->config.empty()    ? load_run_config(args->config, args->overrides)
                             : std::filesystem::exists(dir_config) ? load_run_config(dir_config)
                                                                   : checkpoint_config(args->resume);
    RunOptions options;
    if (resuming) {
      options.out_dir = args->resume;
      options.resume = true;
      if (!restart_without_checkpoint(options.out_dir, config, !args->config.empty())) {
        options.resume = false;
        options.force = true;
      }
    } else {
      options.out_dir = args->out.empty() ? std::filesystem::path("out") / std::filesystem::path(args->config).stem()
                                          : std::filesystem::path(args->out);
    }
    if (!resuming) options.force = args->force;
    options.progress = !args->quiet && ::isatty(STDERR_FILENO) != 0;
    install_interrupt_handlers();
    nlohmann::json summary;
    try {
      summary = run_simulation(config, options);
    } catch (const RunInterrupted& e) {
      std::fflush(stdout);
      fmt::print(stderr, "enskog: {}\n", e.what());
      return e.exit_status();
    }
    const auto& y = summary["y"];
    const auto& t = summary["T"];
    if (config.hard()) {
      fmt::print("hard spheres: N = {}, phi = {}, e = {}, drive = {}\n", config.system.n_particles, config.system.phi,
                 config.contact.restitution, config.drive.kind);
    } else {
      fmt::print("N = {}, phi = {}, e = {}, K = {}, A = {}, drive = {}\n", config.system.n_particles, config.system.phi,
                 config.contact.restitution, config.contact.stiffness, config.contact.hamaker, config.drive.kind);
    }
    fmt::print("y  = {:.5f} +- {:.5f}   (block {} samples)\n", y["mean"].get<double>(), y["stderr"].get<double>(),
               y["block_length_samples"].get<std::size_t>());
    if (!config.hard()) {
      const auto& yc = summary["y_cohesive"];
      fmt::print("y3 = {:.3e} +- {:.1e}   (cohesive part)\n", yc["mean"].get<double>(), yc["stderr"].get<double>());
    }
    fmt::print("T  = {:.5f} +- {:.5f}\n", t["mean"].get<double>(), t["stderr"].get<double>());
    if (config.hard()) {
      fmt::print("mean free time {:.5g} (Enskog-CS {:.5g}); {:.3g} collisions/s; output in {}\n",
                 summary["collision_statistics"]["mean_free_time"].get<double>(),
                 summary["collision_statistics"]["mean_free_time_enskog_cs"].get<double>(),
                 summary["performance"]["collisions_per_second"].get<double>(), options.out_dir.string());
    } else {
      fmt::print("{:.3g} particle-steps/s; output in {}\n",
                 summary["performance"]["particle_steps_per_second"].get<double>(), options.out_dir.string());
    }
    return 0;
  };
}

}  // namespace enskog::cli

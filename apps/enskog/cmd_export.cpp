// `enskog export lammps CONFIG.toml [--set key=value ...] [--out DIR] [--force]`:
// writes a LAMMPS input for the same system as `enskog run` (export/lammps_export.hpp).
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/error.hpp"
#include "enskog/export/lammps_export.hpp"

namespace enskog::cli {

namespace {

struct ExportArgs {
  std::string format;
  std::string config;
  std::vector<std::string> overrides;
  std::string out;
  bool force = false;
};

}  // namespace

Action add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand("export", "Write the input of another code for the same system (lammps)");
  cmd->add_option("format", args->format, "Target code: lammps")->required()->check(CLI::IsMember({"lammps"}));
  cmd->add_option("config", args->config, "Config file (TOML), as for enskog run")->required();
  cmd->add_option("--set", args->overrides, "Override a key: --set system.phi=0.3 (repeatable)");
  cmd->add_option("--out", args->out, "Output directory (default: out/<config name>-lammps)");
  cmd->add_flag("--force", args->force, "Write into a non-empty output directory");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    const RunConfig config = load_run_config(args->config, args->overrides);
    require_lammps_exportable(config);  // before any work or file
    const std::filesystem::path out =
        args->out.empty()
            ? std::filesystem::path("out") / (std::filesystem::path(args->config).stem().string() + "-lammps")
            : std::filesystem::path(args->out);
    std::string source = args->config;
    for (const auto& o : args->overrides) source += " --set " + o;
    // Everything is built in memory first, so a refused start writes nothing.
    const LammpsInput input = make_lammps_input(config, initial_system(config), source);
    prepare_output_directory(out, args->force);
    write_lammps_input(input, out);
    const LammpsMapping& m = input.mapping;
    fmt::print("wrote {}: {}, {} ({} atoms, L = {:.6g}){}\n", out.string(), lammps_deck_file, lammps_data_file,
               config.system.n_particles, m.box_length,
               m.cohesion ? fmt::format(", {} ({} points)", lammps_table_file, m.table_points) : std::string());
    fmt::print("gran/hooke kn = {:.6g}, gamma_n = {:.6g}; {} + {} steps, y sampled every {} ({} samples)\n", m.kn,
               m.gamma_n, m.equilibration_steps, m.total_steps - m.equilibration_steps, m.sample_every, m.samples);
    fmt::print("run it: cd {} && lmp -in {}   (y per sample in {})\n", out.string(), lammps_deck_file,
               lammps_timeseries_file);
    return 0;
  };
}

}  // namespace enskog::cli

// `enskog export lammps CONFIG.toml [--set key=value ...] [--out DIR] [--force]`:
// writes a LAMMPS input for the same system as `enskog run` (export/lammps_export.hpp).
// `enskog export closure CLOSURE.json --format c|python|fortran|openfoam [--out DIR]
// [--force]`: the recommended cohesion closure as code (export/closure_export.hpp).
#include <fmt/format.h>

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/error.hpp"
#include "enskog/export/closure_export.hpp"
#include "enskog/export/lammps_export.hpp"

namespace enskog::cli {

namespace {

struct ExportArgs {
  std::string config;
  std::vector<std::string> overrides;
  std::string out;
  bool force = false;
};

struct ClosureExportArgs {
  std::string file;
  std::string format;
  std::string out;
  bool force = false;
};

Action add_closure_export(CLI::App& export_cmd) {
  auto args = std::make_shared<ClosureExportArgs>();
  auto* cmd = export_cmd.add_subcommand(
      "closure", "The recommended cohesion closure of a closure.json as code (c, python, fortran, openfoam)");
  cmd->add_option("file", args->file, "closure.json of enskog reproduce")->required();
  cmd->add_option("--format", args->format, "c | python | fortran | openfoam")->required();
  cmd->add_option("--out", args->out, "Output directory (default: out/closure-<format>)");
  cmd->add_flag("--force", args->force, "Write into a non-empty output directory");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    std::ifstream in(args->file);
    if (!in) throw Error("file", args->file, "must be a readable closure.json");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw Error("file", args->file, std::string("must be JSON: ") + e.what());
    }
    const analysis::CohesionClosure closure = recommended_closure(j);
    const ClosureCode code = make_closure_code(closure, args->format, args->file);  // before any file
    const std::filesystem::path out = args->out.empty() ? std::filesystem::path("out") / ("closure-" + args->format)
                                                        : std::filesystem::path(args->out);
    prepare_output_directory(out, args->force);
    write_closure_code(code, out);
    for (const auto& [name, text] : code.files) fmt::print("wrote {}\n", (out / name).string());
    fmt::print("closure: {} coefficient(s), phi in [{:.3g}, {:.3g}], reduced chi^2 = {:.3g}\n",
               closure.coefficients.size(), closure.phi_min, closure.phi_max, closure.fit.reduced_chi_squared);
    return 0;
  };
}

}  // namespace

Action add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  auto* export_cmd =
      app.add_subcommand("export", "Write another code's input for the same system (lammps) or a closure as code");
  export_cmd->require_subcommand(1);
  auto* cmd = export_cmd->add_subcommand("lammps", "The LAMMPS input of a config's system");
  cmd->add_option("config", args->config, "Config file (TOML), as for enskog run")->required();
  cmd->add_option("--set", args->overrides, "Override a key: --set system.phi=0.3 (repeatable)");
  cmd->add_option("--out", args->out, "Output directory (default: out/<config name>-lammps)");
  cmd->add_flag("--force", args->force, "Write into a non-empty output directory");
  Action closure_action = add_closure_export(*export_cmd);
  return [cmd, args, closure_action]() -> int {
    if (!cmd->parsed()) return closure_action();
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

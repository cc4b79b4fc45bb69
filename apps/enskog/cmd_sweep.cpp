// `enskog sweep SWEEP.toml [--out DIR] [--parallel P] [--force] [--quiet]`
#include <fmt/format.h>
#include <unistd.h>

#include <memory>

#include "commands.hpp"
#include "enskog/sweep/sweep_runner.hpp"
#include "enskog/sweep/sweep_spec.hpp"

namespace enskog::cli {

namespace {

struct SweepArgs {
  std::string file;
  std::string out;
  int parallel = 0;
  bool force = false;
  bool quiet = false;
};

}  // namespace

Action add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run the points of a parameter sweep in parallel; results.csv gathers them");
  cmd->add_option("sweep", args->file, "Sweep file (TOML): [sweep], [base], [vary], [[point]]; see examples/")
      ->required();
  cmd->add_option("--out", args->out, "Output directory (default: out/<sweep file name>)");
  cmd->add_option("--parallel", args->parallel, "Points run at once (default: one per core / run.threads)")
      ->check(CLI::Range(0, 4096));
  cmd->add_flag("--force", args->force, "Write into a non-sweep directory; redo points whose config changed");
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    const SweepSpec spec = load_sweep(args->file);
    SweepOptions options;
    options.out_dir = args->out.empty() ? std::filesystem::path("out") / std::filesystem::path(args->file).stem()
                                        : std::filesystem::path(args->out);
    options.parallel = args->parallel;
    options.force = args->force;
    options.log = !args->quiet;
    options.progress = !args->quiet && ::isatty(STDERR_FILENO) != 0;
    const SweepResult result = run_sweep(spec, options);
    fmt::print("sweep {}: {} points: {} run now, {} finished before, {} failed; results in {}\n", spec.name,
               spec.points.size(), result.finished, result.skipped, result.failed,
               (options.out_dir / "results.csv").string());
    return result.failed > 0 ? 1 : 0;
  };
}

}  // namespace enskog::cli

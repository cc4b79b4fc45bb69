// `enskog sweep SWEEP.toml [--out DIR] [--parallel P] [--shard i/n] [--force] [--quiet]`,
// also as `mpirun -np R enskog sweep ...` (mpi_sweep.hpp).
#include <fmt/format.h>
#include <unistd.h>

#include <memory>

#include "commands.hpp"
#include "enskog/core/error.hpp"
#include "enskog/sweep/sweep_runner.hpp"
#include "enskog/sweep/sweep_spec.hpp"
#include "mpi_sweep.hpp"

namespace enskog::cli {

namespace {

struct SweepArgs {
  std::string file;
  std::string out;
  int parallel = 0;
  std::string shard;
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
  cmd->add_option("--shard", args->shard,
                  "Run only shard i of n (0 <= i < n): the points whose index is i modulo n; shards may run at "
                  "once in one --out, and the last to finish leaves the whole results.csv (Slurm job arrays)");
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
    if (launched_by_mpi()) {
      if (!args->shard.empty())
        throw Error("--shard = '" + args->shard + "': not with MPI, where each rank is a shard");
      return run_mpi_sweep(spec, options);
    }
    if (!args->shard.empty()) options.shard = parse_shard(args->shard);
    const SweepResult result = run_sweep(spec, options);
    const std::string of = options.shard.whole() ? std::string()
                                                 : fmt::format(" shard {}/{} ({} of {} points)", options.shard.index,
                                                               options.shard.count, result.owned, spec.points.size());
    const std::string elsewhere =
        result.elsewhere > 0 ? fmt::format(", {} left to the processes running them", result.elsewhere) : "";
    fmt::print("sweep {}{}: {} points: {} run now, {} finished before, {} failed{}; results in {}\n", spec.name, of,
               result.owned, result.finished, result.skipped, result.failed, elsewhere,
               (options.out_dir / "results.csv").string());
    return result.failed > 0 ? 1 : 0;
  };
}

}  // namespace enskog::cli

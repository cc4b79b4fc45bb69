// `enskog reproduce ye2005 | transport | cohesion [--quick | --full] [--out DIR] [--parallel P] [--fit-powers 3,4]
// [--force]`
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "enskog/reproduce/cohesion.hpp"
#include "enskog/reproduce/transport.hpp"
#include "enskog/reproduce/ye2005.hpp"

namespace enskog::cli {

namespace {

struct ReproduceArgs {
  std::string paper;
  bool quick = false;
  bool full = false;
  std::string out;
  int parallel = 0;
  std::int64_t seed = 1;
  std::vector<double> powers{3.0, 4.0};
  bool force = false;
  bool quiet = false;
};

// The studies by name: what each reproduces, its entry point and its figures.
struct Study {
  const char* name;
  reproduce::ReproduceResult (*run)(const reproduce::ReproduceOptions&);
  const char* figures;
};

const std::vector<Study>& studies() {
  static const std::vector<Study> table = {
      {"ye2005", reproduce::reproduce_ye2005, "fig01..fig13"},
      {"transport", reproduce::reproduce_transport, "fig01..fig07"},
      {"cohesion", reproduce::reproduce_cohesion, "fig01..fig05"},
  };
  return table;
}

}  // namespace

Action add_reproduce_command(CLI::App& app, int argc, char** argv) {
  auto args = std::make_shared<ReproduceArgs>();
  auto* cmd = app.add_subcommand("reproduce", "Run the simulations behind a paper's figures and write its report");
  cmd->add_option("study", args->paper,
                  "ye2005 (the figures of Ye, van der Hoef & Kuipers 2005), transport (the measured viscosity, "
                  "dissipation and sheared steady state against kinetic theory, and a viscosity closure) or cohesion "
                  "(y3 and the structure from the paper's cohesion to agglomeration, and a y3 closure)")
      ->required()
      ->check(CLI::IsMember([] {
        std::vector<std::string> names;
        for (const Study& st : studies()) names.emplace_back(st.name);
        return names;
      }()));
  auto* quick =
      cmd->add_flag("--quick", args->quick, "Shorter runs and fewer points (default; its time: docs/performance.md)");
  cmd->add_flag("--full", args->full, "Longer runs and phi every 0.05 (hours; docs/reproduction.md)")->excludes(quick);
  cmd->add_option("--out", args->out, "Output directory (default: out/STUDY-quick or out/STUDY-full)");
  cmd->add_option("--parallel", args->parallel, "Simulations at once (default: one per core)")
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--fit-powers", args->powers, "ye2005: powers of phi in the cohesion closure y3 = sum C_i phi^i")
      ->delimiter(',')
      ->expected(1, 8);
  cmd->add_option("--seed", args->seed,
                  "Random seed of the study (default 1, the documented results): every point's seed moves by "
                  "SEED - 1, so another SEED gives an independent replica")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  cmd->add_flag("--force", args->force, "Write into a non-empty directory that holds no reproduction");
  cmd->add_flag("--quiet", args->quiet, "No progress output");
  std::string typed = "enskog";
  for (int k = 1; k < argc; ++k) typed += std::string(" ") + argv[k];
  return [cmd, args, typed]() -> int {
    if (!cmd->parsed()) return -1;
    reproduce::ReproduceOptions options;
    options.full = args->full;
    const std::string mode = args->full ? "full" : "quick";
    options.out_dir = args->out.empty() ? std::filesystem::path("out") / (args->paper + "-" + mode)
                                        : std::filesystem::path(args->out);
    options.parallel = args->parallel;
    options.fit_powers = args->powers;
    options.seed = static_cast<std::uint64_t>(args->seed);
    options.force = args->force;
    options.log = !args->quiet;
    options.progress = !args->quiet && ::isatty(STDERR_FILENO) != 0;
    options.command = typed;
    const auto study =
        std::find_if(studies().begin(), studies().end(), [&](const Study& st) { return args->paper == st.name; });
    const auto result = study->run(options);
    fmt::print(
        "{} ({}): {} findings reproduced, {} partly, {} not reproduced; {} failed points\nreport: {} "
        "(and report.html, {} .png/.svg, data/, closure.json)\n",
        args->paper, mode, result.reproduced, result.partly, result.not_reproduced, result.failed_points,
        result.report.string(), study->figures);
    return result.failed_points > 0 ? 1 : 0;
  };
}

}  // namespace enskog::cli

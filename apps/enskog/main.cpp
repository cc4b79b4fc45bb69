// enskog: the command-line front end. Each subcommand lives in its own file
// (cmd_*.cpp) and registers itself here; this file only dispatches and reports errors.
#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/vector_kernels.hpp"
#include "enskog/core/version.hpp"

int main(int argc, char** argv) {
  // Named, so that --help says "enskog" however the program was started (docs/cli.md's copy).
  CLI::App app{"enskog: granular-gas particle simulations turned into kinetic-theory closures", "enskog"};
  app.set_version_flag("--version", std::string(enskog::version) + " (" + enskog::git_version + ")");
  app.require_subcommand(1);
  const std::vector<enskog::cli::Action> actions = {
      enskog::cli::add_run_command(app),    enskog::cli::add_theory_command(app),
      enskog::cli::add_sweep_command(app),  enskog::cli::add_reproduce_command(app, argc, argv),
      enskog::cli::add_export_command(app), enskog::cli::add_units_command(app)};
  // CLI11 reports an unknown command only as "A subcommand is required": name it.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      fmt::print(stderr, "enskog: error: unknown command '{}' (commands: {})\n", argv[1], names);
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    enskog::vector_kernels();  // ENSKOG_SIMD is read, and refused if bad, before any work
    for (const auto& action : actions) {
      if (const int status = action(); status >= 0) return status;
    }
    return 1;
  } catch (const enskog::Error& e) {
    fmt::print(stderr, "enskog: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "enskog: internal error: {}\n", e.what());
    return 3;
  }
}

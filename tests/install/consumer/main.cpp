// Uses the installed enskog library: a kinetic-theory closure, checked against its
// closed form, and a short simulation built from TOML text; exits non-zero on a mismatch.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/version.hpp"
#include "enskog/theory/radial_distribution.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer OUT_DIR\n");
    return 2;
  }
  const double phi = 0.3;
  const double g0 = enskog::theory::contact_value("carnahan_starling", phi).value;
  const double expected = (1.0 - phi / 2.0) / std::pow(1.0 - phi, 3);
  if (std::abs(g0 - expected) > 1e-12 * expected) {
    std::fprintf(stderr, "g0 = %.15g, expected %.15g\n", g0, expected);
    return 1;
  }
  const auto config = enskog::parse_run_config(toml::parse(R"(
[system]
n_particles = 108
phi = 0.2
[run]
equilibration_steps = 1000
steps = 5000
)"));
  enskog::RunOptions options;
  options.out_dir = argv[1];
  options.force = true;
  const auto summary = enskog::run_simulation(config, options);
  const double y = summary["y"]["mean"].get<double>();
  if (!std::isfinite(y) || y <= 0.0 || !std::filesystem::exists(options.out_dir / "summary.json")) return 1;
  std::printf("enskog %s (%s) from %s: g0_CS(0.3) = %.6f, y(phi = 0.2) = %.4f\n", enskog::version, enskog::git_version,
              ENSKOG_EXECUTABLE, g0, y);
  return 0;
}

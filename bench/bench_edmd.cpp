// Collisions per second of the event-driven hard-sphere engine on one core: elastic
// spheres from an FCC start at T = 1, timed after they have melted (or settled, in the
// solid); with SHEAR = G > 0 in a Lees-Edwards box sheared at G from the streaming profile
// (its viscous heating taken out every 5 time units, in both boxes alike).
// usage: enskog_edmd_bench N PHI [COLLISIONS] [SKIN] [CELL_REACH] [SHEAR] [SHEAR_MARGIN]
// SKIN "default" (or left out): the skin `enskog run` takes at this phi (hard_default_skin).
// Prints: N phi skin collisions seconds collisions_per_second neighbours
//         list_rebuilds_per_collision stale_events_per_collision
// bench/edmd_speed.sh runs the four benchmark points with it.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>

#include "enskog/config/run_config.hpp"
#include "enskog/hard/hard_sphere_engine.hpp"
#include "enskog/init/initial_state.hpp"

int main(int argc, char** argv) {
  using namespace enskog;
  if (argc < 3) {
    fmt::print(stderr, "usage: {} N PHI [COLLISIONS] [SKIN] [CELL_REACH] [SHEAR] [SHEAR_MARGIN]\n", argv[0]);
    return 2;
  }
  const auto n = static_cast<std::size_t>(std::atol(argv[1]));
  const double phi = std::atof(argv[2]);
  const double target = argc > 3 ? std::atof(argv[3]) : 2.0e7;
  HardEngineSettings settings;
  settings.skin = argc > 4 && std::string(argv[4]) != "default" ? std::atof(argv[4]) : hard_default_skin(phi);
  if (argc > 5) settings.cell_reach = std::atoi(argv[5]);
  if (argc > 7) settings.shear_margin = std::atof(argv[7]);
  System system = make_positions("fcc", n, phi, 2.0, 1);
  assign_maxwell_velocities(system, 1.0, 1);
  if (argc > 6 && std::atof(argv[6]) > 0.0) {
    system.box.set_shear_rate(std::atof(argv[6]));
    add_streaming_velocity(system, 1.0);
  }
  HardSphereEngine engine(system, settings);
  // Melt: 20 collisions per particle; then estimate the collision rate for the timing.
  double t = 0.0;
  while (engine.collisions() < 20 * n) engine.advance_to(t += 0.1);
  const std::uint64_t c0 = engine.collisions();
  const std::uint64_t r0 = engine.list_rebuilds();
  const auto start = std::chrono::steady_clock::now();
  // A sheared gas heats up: every 5 time units the peculiar velocities go back to T = 1
  // (sheared or not, so that both pay the same N predictions for it).
  const std::uint64_t limit = c0 + static_cast<std::uint64_t>(target);
  while (engine.collisions() < limit) {
    engine.advance_to(t += 5.0, limit);
    const double s = std::sqrt(1.0 / temperature(system));  // of the peculiar velocities
    add_streaming_velocity(system, -1.0);
    for (std::size_t i = 0; i < system.size(); ++i) system.particles.set_velocity(i, system.particles.velocity(i) * s);
    add_streaming_velocity(system, 1.0);
    engine.reload_velocities();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto done = static_cast<double>(engine.collisions() - c0);
  fmt::print("{} {} {} {:.0f} {:.3f} {:.4g} {:.2f} {:.3f} {:.3f}\n", n, phi, settings.skin, done, wall, done / wall,
             engine.mean_neighbors(), static_cast<double>(engine.list_rebuilds() - r0) / done,
             static_cast<double>(engine.stale_events()) / static_cast<double>(engine.collisions()));
  return 0;
}

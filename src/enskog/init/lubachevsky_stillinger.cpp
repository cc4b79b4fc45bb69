#include "enskog/init/lubachevsky_stillinger.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "enskog/core/error.hpp"
#include "enskog/core/rng.hpp"
#include "enskog/hard/hard_sphere_engine.hpp"

namespace enskog {

std::uint64_t compress_lubachevsky_stillinger(System& system, std::uint64_t seed, const CompressionSettings& settings) {
  const double target = system.diameter;
  const double length = system.box.length();
  const std::size_t n = system.size();
  auto rng = make_rng(seed, RngStream::positions);
  auto& p = system.particles;
  for (std::size_t i = 0; i < n; ++i) {
    p.set_position(i, {length * uniform01(rng), length * uniform01(rng), length * uniform01(rng)});
  }
  // Maxwellian velocities at T = 1 from the same stream, zero total momentum.
  std::normal_distribution<double> gauss(0.0, std::sqrt(1.0 / system.mass));
  for (std::size_t i = 0; i < n; ++i) p.set_velocity(i, {gauss(rng), gauss(rng), gauss(rng)});
  const Vec3 drift = total_momentum(system) * (1.0 / (system.mass * static_cast<double>(n)));
  for (std::size_t i = 0; i < n; ++i) p.set_velocity(i, p.velocity(i) - drift);

  // Points first (diameter 0: nothing overlaps), growing to the target and a hair beyond.
  const double final_diameter = target * (1.0 + settings.final_margin);
  const double growth = settings.growth_over_thermal_speed * std::sqrt(1.0 / system.mass);
  system.diameter = 0.0;
  system.time = 0.0;
  HardEngineSettings engine_settings;
  engine_settings.growth_rate = growth;
  engine_settings.list_diameter = final_diameter;
  engine_settings.skin = 0.25 * target;
  HardSphereEngine engine(system, engine_settings);
  const double t_final = final_diameter / growth;
  const std::uint64_t budget = settings.collisions_per_particle * static_cast<std::uint64_t>(n);
  for (double t = 0.0; t < t_final;) {
    t = std::min(t + settings.rescale_interval, t_final);
    const bool reached = engine.advance_to(t, budget);
    // Collisions of growing spheres heat the gas; keep it at T = 1 so that the growth
    // stays slow compared with the motion.
    engine.scale_velocities(std::sqrt(1.5 * static_cast<double>(n) / engine.kinetic_energy()));
    if (!reached) {
      const double phi_reached = system.packing_fraction();
      system.diameter = target;
      throw Error(
          fmt::format("random packing (Lubachevsky-Stillinger) jammed at phi = {:.4f} before the target "
                      "phi = {:.4f}: choose a lower system.phi",
                      phi_reached, system.packing_fraction()));
    }
  }
  system.diameter = target;
  system.time = 0.0;
  return engine.collisions();
}

}  // namespace enskog

// The hard-sphere run loop: the event-driven engine runs from one sample, driver action
// or phase end to the next; the observers see the System at each sample time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "enskog/app/model_registry.hpp"
#include "enskog/app/progress.hpp"
#include "enskog/drive/registry.hpp"
#include "enskog/hard/hard_sphere_engine.hpp"

namespace enskog {

namespace {

// Enskog's mean free time 1 / (4 n d^2 g0 sqrt(pi T / m)) with the Carnahan-Starling g0,
// for the summary (the measured one is beside it).
double enskog_mean_free_time(const System& s, double temperature) {
  const double phi = s.packing_fraction();
  const double g0 = (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3);
  const double n = static_cast<double>(s.size()) / s.box.volume();
  return 1.0 / (4.0 * n * s.diameter * s.diameter * g0 * std::sqrt(std::numbers::pi * temperature / s.mass));
}

}  // namespace

void run_hard_model(RunContext& ctx) {
  const RunConfig& config = ctx.config;
  System& system = ctx.system;
  const double interval = config.drive.interval;

  DriverContext driver_context;
  driver_context.seed = static_cast<std::uint64_t>(config.run.seed);
  driver_context.initial_amplitude = random_acceleration_guess(config, system, interval);
  driver_context.equilibration_steps = static_cast<std::uint64_t>(config.run.equilibration_time / interval);
  driver_context.min_tune_window = 20;
  const auto driver = make_driver(config.drive, driver_context);

  HardEngineSettings settings;
  settings.restitution = config.contact.restitution;
  settings.skin = config.run.skin;
  settings.elastic_below = config.contact.elastic_below;
  HardSphereEngine engine(system, settings);

  std::uint64_t actions = 0;
  const auto next_action = [&] { return static_cast<double>(actions + 1) * interval; };
  const auto act = [&] {
    const double kinetic = engine.kinetic_energy();
    if (const auto scale = driver->velocity_scale(system.size(), kinetic)) {
      if (*scale != 1.0) engine.scale_velocities(*scale);
    } else {
      driver->apply(system, interval, kinetic);
      engine.reload_velocities();
    }
    ++actions;
  };

  const double t_eq = config.run.equilibration_time;
  const double t_end = t_eq + config.run.time;
  const double every = config.run.sample_interval;
  const auto samples_in = [&](double span) { return static_cast<std::uint64_t>(std::ceil(span / every - 1e-9)); };
  const std::uint64_t total_samples = samples_in(t_eq) + samples_in(config.run.time);
  std::uint64_t sample_count = 0;
  const auto observe = [&](bool measuring) {
    Sample sample;
    sample.step = sample_count;
    sample.time = system.time;
    sample.measuring = measuring;
    sample.system = &system;
    sample.collisions = &engine.sums();
    sample.temperature = temperature(system);
    ctx.observe(sample);
    engine.reset_sums();
  };

  Progress progress(ctx.options.progress, total_samples);
  // Samples at start + k * every within each phase, and at its end.
  const auto run_phase = [&](double start, double end, bool measuring) {
    for (std::uint64_t k = 1;; ++k) {
      const double t_sample = std::min(start + static_cast<double>(k) * every, end);
      while (next_action() <= t_sample) {
        engine.advance_to(next_action());
        act();
      }
      engine.advance_to(t_sample);
      observe(measuring);
      progress.update(++sample_count, system.time, ctx.thermo.last().y);
      if (t_sample >= end) break;
    }
  };
  observe(false);
  if (t_eq > 0.0) run_phase(0.0, t_eq, false);
  driver->end_equilibration();
  engine.reset_sums();
  const std::uint64_t collisions_before = engine.collisions();
  const std::uint64_t rebuilds_before = engine.list_rebuilds();
  const auto measure_start = std::chrono::steady_clock::now();
  run_phase(t_eq, t_end, true);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - measure_start).count();
  progress.finish();

  auto& summary = ctx.summary;
  const auto measured = static_cast<double>(engine.collisions() - collisions_before);
  const double n = static_cast<double>(system.size());
  const double t_mean = ctx.thermo.measured().empty() ? config.drive.temperature : [&] {
    double sum = 0.0;
    for (const auto& r : ctx.thermo.measured()) sum += r.temperature_mean;
    return sum / static_cast<double>(ctx.thermo.measured().size());
  }();
  summary["derived"]["restitution"] = config.contact.restitution;
  summary["driver"] = driver->describe();
  summary["driver"]["interval_time"] = interval;
  summary["driver"]["actions"] = actions;
  summary["collision_statistics"] = {
      {"collisions", measured},
      // Each collision ends the free flights of two particles.
      {"mean_free_time", measured > 0.0 ? n * config.run.time / (2.0 * measured) : 0.0},
      {"mean_free_time_enskog_cs", enskog_mean_free_time(system, t_mean)},
      {"collisions_per_particle_and_time", 2.0 * measured / (n * config.run.time)},
      {"inelastic_below_speed", config.contact.elastic_below},
  };
  summary["neighbor_list"] = {
      {"skin", config.run.skin},
      {"rebuilds_per_collision",
       measured > 0.0 ? static_cast<double>(engine.list_rebuilds() - rebuilds_before) / measured : 0.0},
      {"neighbors_per_particle", engine.mean_neighbors()},
  };
  summary["performance"] = {
      {"wall_seconds", wall},
      {"measured_time", config.run.time},
      {"measured_collisions", measured},
      {"collisions_per_second", wall > 0.0 ? measured / wall : 0.0},
      {"threads_used", 1},
  };
}

}  // namespace enskog

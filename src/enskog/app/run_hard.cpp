// The hard-sphere run loop: the event-driven engine runs from one sample, driver action
// or phase end to the next; the observers see the System at each sample time.
// Checkpoints are written after a sample within a phase (and at the end) and hold the
// engine's whole state, so no event is predicted anew on resume.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "enskog/app/model_registry.hpp"
#include "enskog/app/progress.hpp"
#include "enskog/app/run_checkpoint.hpp"
#include "enskog/core/vector_kernels.hpp"
#include "enskog/drive/registry.hpp"
#include "enskog/hard/hard_sphere_engine.hpp"
#include "enskog/theory/collision_rate.hpp"
#include "enskog/theory/radial_distribution.hpp"

namespace enskog {

namespace {

// Enskog's mean free time 1 / (4 n d^2 g0 sqrt(pi T / m)) with the Carnahan-Starling g0,
// for the summary (the measured one is beside it).
double enskog_mean_free_time(const System& s, double temperature) {
  const double g0 = theory::carnahan_starling_g0(s.packing_fraction());
  const double n = static_cast<double>(s.size()) / s.box.volume();
  return theory::enskog_mean_free_time(n, s.diameter, s.mass, temperature, g0);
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
  // The engine's constructor sorts the store and predicts every event; a resumed run then
  // puts back the checkpoint's store and the engine's state.
  std::optional<Particles> restored;
  if (ctx.resume != nullptr) restored = system.particles;
  HardSphereEngine engine(system, settings);

  std::uint64_t actions = 0;
  const bool sheared = system.box.sheared();
  const bool undriven = config.drive.kind == "none";
  // An undriven gas is not stopped for actions: each stop is a pass over every particle,
  // moved to its time and into the System, for a driver that does nothing.
  const auto next_action = [&] {
    return undriven ? std::numeric_limits<double>::infinity() : static_cast<double>(actions + 1) * interval;
  };
  const auto act = [&] {
    const double kinetic = engine.kinetic_energy();
    if (sheared) {
      // Drivers act on the peculiar velocities v - u(y), which do not scale as flights do:
      // every event is predicted again (an undriven sheared gas skips it).
      if (!undriven) {
        add_streaming_velocity(system, -1.0);
        driver->apply(system, interval, kinetic);
        add_streaming_velocity(system, 1.0);
        engine.reload_velocities();
      }
    } else if (const auto scale = driver->velocity_scale(system.size(), kinetic)) {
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

  // Where the loop stands: phase 0 equilibrates, 1 measures, 2 is done; the next sample
  // of the phase is its k-th.
  std::uint64_t phase = 0;
  std::uint64_t next_k = 1;
  std::uint64_t collisions_before = 0;
  std::uint64_t rebuilds_before = 0;
  double wall_before = 0.0;  // measured wall seconds of earlier sessions of a resumed run
  if (ctx.resume != nullptr) {
    CheckpointReader& in = *ctx.resume;
    system.particles = std::move(*restored);
    in.expect_tag("hard_run");
    in.get(phase);
    in.get(next_k);
    in.get(actions);
    in.get(sample_count);
    in.get(collisions_before);
    in.get(rebuilds_before);
    in.get(wall_before);
    if (phase > 2 || next_k == 0) in.fail("bad loop position");
    driver->restore_state(in);
    engine.restore_state(in);
    if (!in.at_end()) in.fail("unexpected bytes after the engine state");
  }
  auto measure_start = std::chrono::steady_clock::now();
  const auto measured_wall = [&] {
    if (phase == 0) return 0.0;
    return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - measure_start).count();
  };
  const ModelStateWriter save_state = [&](CheckpointWriter& out) {
    out.tag("hard_run");
    out.put(phase);
    out.put(next_k);
    out.put(actions);
    out.put(sample_count);
    out.put(collisions_before);
    out.put(rebuilds_before);
    out.put(measured_wall());
    driver->save_state(out);
    engine.save_state(out);
  };
  RunCheckpointer checkpoints(ctx, config.run.checkpoint_interval, system.time);

  Progress progress(ctx.options.progress, total_samples);
  // Samples at start + k * every within each phase, and at its end.
  const auto run_phase = [&](double start, double end, bool measuring) {
    while (true) {
      const double t_sample = std::min(start + static_cast<double>(next_k) * every, end);
      while (next_action() <= t_sample) {
        engine.advance_to(next_action());
        act();
      }
      engine.advance_to(t_sample);
      observe(measuring);
      progress.update(++sample_count, system.time, ctx.thermo.last().y);
      if (t_sample >= end) break;
      ++next_k;
      checkpoints.at_safe_point(system.time, save_state);
    }
    next_k = 1;
    ++phase;
  };
  if (phase == 0) {
    if (ctx.resume == nullptr) observe(false);
    if (t_eq > 0.0) {
      run_phase(0.0, t_eq, false);
    } else {
      phase = 1;
    }
    driver->end_equilibration();
    engine.reset_sums();
    collisions_before = engine.collisions();
    rebuilds_before = engine.list_rebuilds();
    measure_start = std::chrono::steady_clock::now();
  }
  if (phase == 1) run_phase(t_eq, t_end, true);
  const double wall = measured_wall();
  checkpoints.write(save_state);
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
      {"vector_kernels", name(vector_kernels())},
  };
}

}  // namespace enskog

// The soft-sphere run loop: equilibration and measurement in steps of dt. Checkpoints
// are written after a sample or the end of equilibration (the engine is then
// synchronised), from the state the loop continues with.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "enskog/app/model_registry.hpp"
#include "enskog/app/progress.hpp"
#include "enskog/app/run_checkpoint.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/app/thread_count.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/vector_kernels.hpp"
#include "enskog/drive/registry.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {

namespace {

// A granular temperature this many times the target means energy is being created: the
// time step too large for the spring (the integrator gains energy in each contact) or a
// random-acceleration amplitude far too large.
constexpr double temperature_explosion_factor = 100.0;

// An overlap beyond run.max_overlap, found at a sample or by the engine's per-step check.
[[noreturn]] void throw_overlap(double time, double overlap_over_d, double max_overlap) {
  throw Error(
      fmt::format("run unstable at t = {:.4f}: overlap {:.3g} d exceeds run.max_overlap = {:.3g} d; "
                  "contact.stiffness too low for the temperature, or cohesion too strong",
                  time, overlap_over_d, max_overlap));
}

void check_stability(const Sample& sample, const ThermoRow& row, double max_overlap, double target_temperature) {
  if (!std::isfinite(row.temperature) || !std::isfinite(row.y)) {
    throw Error(
        fmt::format("run unstable at t = {:.4f}: non-finite temperature or pressure; "
                    "likely run.dt too large for contact.stiffness",
                    sample.time));
  }
  if (row.max_overlap_over_d > max_overlap) throw_overlap(sample.time, row.max_overlap_over_d, max_overlap);
  if (row.temperature > temperature_explosion_factor * target_temperature) {
    throw Error(
        fmt::format("run unstable at t = {:.4f}: temperature {:.3g} exceeds {:g} times the target {:g}; "
                    "run.dt too large for contact.stiffness, or drive.amplitude too large",
                    sample.time, row.temperature, temperature_explosion_factor, target_temperature));
  }
}

// The engine stopped at the step where it went unstable (checked at every step).
[[noreturn]] void throw_instability(const SoftInstability& bad, double diameter, const RunConfig& config) {
  if (bad.non_finite)
    throw Error(
        fmt::format("run unstable at t = {:.4f}: non-finite kinetic energy; likely run.dt too large for "
                    "contact.stiffness",
                    bad.time));
  throw_overlap(bad.time, bad.overlap / diameter, config.run.max_overlap);
}

}  // namespace

void run_soft_model(RunContext& ctx) {
  const RunConfig& config = ctx.config;
  System& system = ctx.system;
  const NormalContactLaw law = make_contact_law(config.contact, system.mass, system.diameter);

  DriverContext driver_context;
  driver_context.seed = static_cast<std::uint64_t>(config.run.seed);
  driver_context.initial_amplitude = random_acceleration_guess(config, system, config.run.dt);
  driver_context.equilibration_steps = static_cast<std::uint64_t>(config.run.equilibration_steps);
  const auto driver = make_driver(config.drive, driver_context);

  SoftEngineSettings engine_settings;
  engine_settings.dt = config.run.dt;
  engine_settings.skin = config.run.skin;
  engine_settings.threads = soft_threads_to_use(config.run.threads, system.size());
  engine_settings.max_overlap = config.run.max_overlap * system.diameter;
  // The engine's constructor builds the list (reordering the store and folding a sheared
  // box's offset) and computes forces; a resumed run then puts back the checkpoint's
  // store, box and engine state. (The offset grows between builds: folded at once, one
  // that had passed L/2 since the last build would come back less L and force a rebuild
  // the uninterrupted run did not make.)
  std::optional<Particles> restored;
  std::optional<Box> restored_box;
  if (ctx.resume != nullptr) {
    restored = system.particles;
    restored_box = system.box;
  }
  SoftSphereEngine engine(system, law, engine_settings, *driver);

  const auto equilibration = static_cast<std::uint64_t>(config.run.equilibration_steps);
  const auto total = equilibration + static_cast<std::uint64_t>(config.run.steps);
  const auto every = static_cast<std::uint64_t>(config.run.sample_every);
  const auto observe = [&](std::uint64_t step) {
    Sample sample;
    sample.step = step;
    sample.time = system.time;
    sample.measuring = step > equilibration;
    sample.system = &system;
    sample.pairs = &engine.pair_sums();
    sample.temperature = temperature(system);
    ctx.observe(sample);
    check_stability(sample, ctx.thermo.last(), config.run.max_overlap, config.drive.temperature);
  };

  std::uint64_t step = 0;
  double wall_before = 0.0;  // measured wall seconds of earlier sessions of a resumed run
  if (ctx.resume != nullptr) {
    CheckpointReader& in = *ctx.resume;
    system.particles = std::move(*restored);
    system.box = *restored_box;
    in.expect_tag("soft_run");
    in.get(step);
    in.get(wall_before);
    if (step > total) in.fail("its step is beyond the run's end");
    driver->restore_state(in);
    engine.restore_state(in);
    if (!in.at_end()) in.fail("unexpected bytes after the engine state");
  }
  Progress progress(ctx.options.progress, total);
  if (ctx.resume == nullptr) {
    observe(0);
    if (equilibration == 0) driver->end_equilibration();
  }
  std::chrono::steady_clock::time_point measure_start = std::chrono::steady_clock::now();
  const auto measured_wall = [&] {
    if (step < equilibration) return 0.0;
    return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - measure_start).count();
  };
  const ModelStateWriter save_state = [&](CheckpointWriter& out) {
    out.tag("soft_run");
    out.put(step);
    out.put(measured_wall());
    driver->save_state(out);
    engine.save_state(out);
  };
  RunCheckpointer checkpoints(ctx, static_cast<double>(config.run.checkpoint_every), static_cast<double>(step));
  while (step < total) {
    const std::uint64_t next = next_soft_stop(step, every, equilibration, total);
    engine.advance(next - step);
    if (const SoftInstability& bad = engine.instability(); bad.found) throw_instability(bad, system.diameter, config);
    step = next;
    if (step % every == 0) {
      observe(step);
      progress.update(step, system.time, ctx.thermo.last().y);
    }
    if (step == equilibration) {
      driver->end_equilibration();
      measure_start = std::chrono::steady_clock::now();
    }
    if (step < total) checkpoints.at_safe_point(static_cast<double>(step), save_state);
  }
  const double wall = measured_wall();
  checkpoints.write(save_state);
  progress.finish();

  auto& summary = ctx.summary;
  const double reduced_mass = 0.5 * system.mass;
  const double ad12 = law.cohesion.ad12();
  auto& derived = summary["derived"];
  derived["damping_eta"] = law.spring.damping;
  derived["collision_time"] = law.spring.collision_time(reduced_mass);
  derived["steps_per_collision"] = law.spring.collision_time(reduced_mass) / config.run.dt;
  derived["cohesion_outer_range"] = law.cohesion.active() ? config.contact.cohesion_range : 0.0;
  // eq 21: w = |U_min| / k_B T, and eq 23: F_vdW(Z0) / F_contact at an overlap of 0.005 d.
  derived["cohesion_w"] = ad12 / (config.contact.z0 * config.drive.temperature);
  derived["cohesion_force_ratio"] =
      ad12 / (config.contact.z0 * config.contact.z0) / (0.005 * config.contact.stiffness * system.diameter);
  summary["driver"] = driver->describe();
  summary["neighbor_list"] = {{"skin", config.run.skin},
                              {"builds", engine.neighbors().builds()},
                              {"pairs_per_particle", static_cast<double>(engine.neighbors().pair_count()) /
                                                         static_cast<double>(system.size())}};
  summary["performance"] = {
      {"wall_seconds", wall},
      {"measured_steps", config.run.steps},
      {"threads", config.run.threads},
      {"threads_used", engine_settings.threads},
      {"vector_kernels", name(vector_kernels())},
      {"particle_steps_per_second",
       wall > 0.0 ? static_cast<double>(config.run.steps) * static_cast<double>(system.size()) / wall : 0.0},
  };
}

}  // namespace enskog

#include "enskog/app/run_simulation.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <vector>

#include "enskog/app/progress.hpp"
#include "enskog/contact/normal_contact_law.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/version.hpp"
#include "enskog/drive/registry.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/io/atomic_file.hpp"
#include "enskog/measure/rdf_observer.hpp"
#include "enskog/measure/thermo_observer.hpp"
#include "enskog/measure/velocity_histogram_observer.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {

namespace {

// Energy input of the kicks (m a^2 dt / 6 per particle and unit time) balanced against
// the Enskog collisional loss (1 - e^2) omega T / 2 with the Carnahan-Starling g0.
double random_acceleration_guess(const RunConfig& c, const System& s) {
  const double phi = c.system.phi;
  const double g0 = (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3);
  const double n = static_cast<double>(s.size()) / s.box.volume();
  const double t = c.drive.temperature;
  const double omega = 4.0 * n * s.diameter * s.diameter * g0 * std::sqrt(std::numbers::pi * t / s.mass);
  const double e = c.contact.restitution;
  return std::sqrt(3.0 * (1.0 - e * e) * omega * t / (s.mass * c.run.dt));
}

// Below about 8000 particles per thread the threads' start-up and barriers cost more
// than they save (measured at N = 500: 2 threads run at a quarter of 1 thread's speed).
int threads_to_use(std::int64_t requested, std::size_t particles) {
  const auto useful = static_cast<std::int64_t>(std::max<std::size_t>(1, particles / 8000));
  return static_cast<int>(std::min(requested, useful));
}

nlohmann::json toml_to_json(const toml::table& table) {
  std::ostringstream s;
  s << toml::json_formatter{table};
  return nlohmann::json::parse(s.str());
}

void check_stability(const Sample& sample, const ThermoRow& row) {
  if (!std::isfinite(row.temperature) || !std::isfinite(row.y)) {
    throw Error(
        fmt::format("run unstable at t = {:.4f}: non-finite temperature or pressure; "
                    "likely run.dt too large for contact.stiffness",
                    sample.time));
  }
  if (row.max_overlap_over_d > 0.05) {
    throw Error(
        fmt::format("run unstable at t = {:.4f}: overlap {:.3g} d exceeds 0.05 d; "
                    "contact.stiffness too low for the temperature, or cohesion too strong",
                    sample.time, row.max_overlap_over_d));
  }
}

}  // namespace

NormalContactLaw make_contact_law(const ContactSettings& c, double mass, double diameter) {
  NormalContactLaw law;
  law.diameter = diameter;
  law.spring = SpringDashpot::from_restitution(c.stiffness, c.restitution, 0.5 * mass, c.clamp_tensile);
  law.cohesion = HamakerCohesion{c.hamaker, diameter, c.z0, c.cohesion_range};
  return law;
}

void prepare_output_directory(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw Error("output '" + dir.string() + "' exists and is not a directory");
    if (!fs::is_empty(dir, ec) && !force) {
      throw Error("output directory '" + dir.string() + "' is not empty; use --force to overwrite or --out elsewhere");
    }
  } else if (!fs::create_directories(dir, ec) || ec) {
    throw Error("cannot create output directory '" + dir.string() + "': " + ec.message());
  }
  if (::access(dir.c_str(), W_OK) != 0) throw Error("output directory '" + dir.string() + "' is not writable");
}

nlohmann::json run_simulation(const RunConfig& config, const RunOptions& options) {
  prepare_output_directory(options.out_dir, options.force);
  const auto seed = static_cast<std::uint64_t>(config.run.seed);

  System system = make_positions(config.system.init, static_cast<std::size_t>(config.system.n_particles),
                                 config.system.phi, units::diameter, seed);
  assign_maxwell_velocities(system, config.drive.temperature, seed);
  const NormalContactLaw law = make_contact_law(config.contact, system.mass, system.diameter);

  DriverContext context;
  context.seed = seed;
  context.initial_amplitude = random_acceleration_guess(config, system);
  context.equilibration_steps = static_cast<std::uint64_t>(config.run.equilibration_steps);
  const auto driver = make_driver(config.drive, context);

  SoftEngineSettings engine_settings;
  engine_settings.dt = config.run.dt;
  engine_settings.skin = config.run.skin;
  engine_settings.threads = threads_to_use(config.run.threads, system.size());
  SoftSphereEngine engine(system, law, engine_settings, *driver);

  write_file_atomically(options.out_dir / "config.toml", [&] {
    std::ostringstream s;
    s << "# resolved configuration of this run (every key, defaults filled in)\n" << config.to_toml() << "\n";
    return s.str();
  }());

  auto thermo = std::make_unique<ThermoObserver>(options.out_dir / "timeseries.csv");
  ThermoObserver& thermo_ref = *thermo;
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::move(thermo));
  observers.push_back(std::make_unique<VelocityHistogramObserver>(
      config.measure.histogram_times, static_cast<int>(config.measure.histogram_bins), system.mass));
  const double rdf_max = config.measure.rdf_max > 0.0 ? config.measure.rdf_max
                                                      : std::min(3.0 * system.diameter, 0.5 * system.box.length());
  if (config.measure.rdf_every > 0) {
    observers.push_back(std::make_unique<RdfObserver>(rdf_max, static_cast<int>(config.measure.rdf_bins),
                                                      static_cast<int>(config.measure.rdf_every)));
  }

  const auto equilibration = static_cast<std::uint64_t>(config.run.equilibration_steps);
  const auto total = equilibration + static_cast<std::uint64_t>(config.run.steps);
  const auto every = static_cast<std::uint64_t>(config.run.sample_every);
  const auto observe = [&](std::uint64_t step) {
    Sample sample{step, system.time, step > equilibration, &system, &engine.pair_sums(), temperature(system)};
    for (auto& o : observers) o->observe(sample);
    check_stability(sample, thermo_ref.last());
  };

  Progress progress(options.progress, total);
  observe(0);
  if (equilibration == 0) driver->end_equilibration();
  std::chrono::steady_clock::time_point measure_start = std::chrono::steady_clock::now();
  // Advance to the next sample or to the end of equilibration, whichever comes first.
  for (std::uint64_t step = 0; step < total;) {
    std::uint64_t next = std::min(total, (step / every + 1) * every);
    if (step < equilibration) next = std::min(next, equilibration);
    engine.advance(next - step);
    step = next;
    if (step % every == 0) {
      observe(step);
      progress.update(step, system.time, thermo_ref.last().y);
    }
    if (step == equilibration) {
      driver->end_equilibration();
      measure_start = std::chrono::steady_clock::now();
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - measure_start).count();
  progress.finish();

  nlohmann::json summary;
  summary["enskog_version"] = version;
  summary["code_version"] = git_version;
  summary["seed"] = seed;
  const double reduced_mass = 0.5 * system.mass;
  const double ad12 = config.contact.hamaker * system.diameter / 12.0;
  summary["parameters"] = toml_to_json(config.to_toml());
  summary["derived"] = {
      {"mass", system.mass},
      {"diameter", system.diameter},
      {"box_length", system.box.length()},
      {"packing_fraction", system.packing_fraction()},
      {"damping_eta", law.spring.damping},
      {"collision_time", law.spring.collision_time(reduced_mass)},
      {"steps_per_collision", law.spring.collision_time(reduced_mass) / config.run.dt},
      {"cohesion_outer_range", law.cohesion.active() ? config.contact.cohesion_range : 0.0},
      // eq 21: w = |U_min| / k_B T, and eq 23: F_vdW(Z0) / F_contact at an overlap of 0.005 d.
      {"cohesion_w", ad12 / (config.contact.z0 * config.drive.temperature)},
      {"cohesion_force_ratio",
       ad12 / (config.contact.z0 * config.contact.z0) / (0.005 * config.contact.stiffness * system.diameter)},
  };
  summary["driver"] = driver->describe();
  summary["neighbor_list"] = {{"skin", config.run.skin},
                              {"builds", engine.neighbors().builds()},
                              {"pairs_per_particle", static_cast<double>(engine.neighbors().pair_count()) /
                                                         static_cast<double>(system.size())}};
  for (auto& o : observers) o->finish(options.out_dir, summary);
  summary["performance"] = {
      {"wall_seconds", wall},
      {"measured_steps", config.run.steps},
      {"threads", config.run.threads},
      {"threads_used", engine_settings.threads},
      {"particle_steps_per_second",
       wall > 0.0 ? static_cast<double>(config.run.steps) * static_cast<double>(system.size()) / wall : 0.0},
  };
  write_file_atomically(options.out_dir / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace enskog

// The settings of one `enskog run`, read from TOML and validated where they enter:
// every key is known, of the right type and in range, or an enskog::Error names it.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "enskog/drive/registry.hpp"

namespace enskog {

// The two models of enskog: the soft-sphere DEM of the paper (time-driven) and hard
// spheres (event-driven), both selected by [system] model.
inline constexpr const char* soft_model = "soft";
inline constexpr const char* hard_model = "hard";
std::vector<std::string> model_names();

struct SystemSettings {
  std::string model = soft_model;
  std::int64_t n_particles = 500;
  double phi = 0.3;
  std::string init = "fcc";
  // init = "file": the extended XYZ file whose last frame is the start (a relative path
  // is resolved against the config file's directory by load_run_config), and where the
  // velocities come from: "auto" (the file's if it has a velo column, else Maxwellian),
  // "file" (the file must have them) or "maxwell".
  std::string init_file;
  std::string init_velocities = "auto";
};

struct ContactSettings {
  double stiffness = 7.0e4;  // K
  double restitution = 1.0;  // e
  double hamaker = 0.0;      // A
  // eq 16's length: "paper" (A d / (12 Z^2)) or "derjaguin" (A R / (12 Z^2), half of it)
  std::string hamaker_convention = "paper";
  double z0 = 8.0e-6;           // inner vdW cut-off of the surface distance
  double cohesion_range = 0.2;  // outer vdW cut-off of the surface distance (0.1 d)
  bool clamp_tensile = false;   // clamp the dashpot so the contact force is never attractive
  double elastic_below = 0.0;   // hard spheres: normal speed below which collisions are elastic
};

// Run length: the soft model counts steps (or takes times, converted to steps); the
// hard model counts simulated time. Both kinds of keys are resolved so that each model's
// own ones are always filled in.
struct RunSettings {
  double dt = 1.0e-4;
  std::int64_t equilibration_steps = 20000;
  std::int64_t steps = 100000;
  std::int64_t sample_every = 100;
  double equilibration_time = 20.0;  // hard model defaults
  double time = 200.0;
  double sample_interval = 0.2;
  std::int64_t seed = 1;
  double skin = 0.1;  // left out: soft_default_skin or hard_default_skin at system.phi
  std::int64_t threads = 1;
  double max_overlap = 0.05;  // soft: a larger overlap (in units of d) stops the run as unstable
  // Checkpoints (besides the one at the end): every checkpoint_every steps (soft) or
  // checkpoint_interval of simulated time (hard), and every checkpoint_seconds of wall
  // time; 0 turns each off.
  std::int64_t checkpoint_every = 0;
  double checkpoint_interval = 0.0;
  double checkpoint_seconds = 60.0;
};
// The soft model's Verlet skin: 0.015 d / phi, held in [0.035 d, 0.15 d]. A dilute gas's
// rows are short, so the builds dominate and a thick skin saves them; a dense gas's rows
// are long and a thin one saves pairs. At N = 32 000 (bench/skin_scan.sh) the fastest of
// the skins tried was 0.3-0.4 at phi = 0.05, 0.25-0.3 at 0.1, 0.16 at 0.2, 0.1-0.13 at
// 0.3, 0.07-0.085 at 0.45 and 0.07 at 0.54 (in length units, d = 2).
double soft_default_skin(double phi);
// The hard model's neighbour shell, fastest measured at phi = 0.3 (2.0) and 0.45 (1.4)
// with bench/edmd_speed.sh, interpolated linearly in phi and held in [0.8, 2.4].
double hard_default_skin(double phi);

struct MeasureSettings {
  std::vector<double> histogram_times;  // simulated times for velocity histograms
  std::int64_t histogram_bins = 60;
  std::int64_t rdf_bins = 200;
  double rdf_max = 0.0;         // 0: min(3 d, L/2)
  std::int64_t rdf_every = 10;  // in samples
  // y3 from the finely binned g(r) (measure/cohesive_rdf_observer.hpp), in soft runs with
  // cohesion, every cohesive_rdf_every measured samples; 0: none.
  std::int64_t cohesive_rdf_every = 10;
  // Snapshots (measure/snapshot_observer.hpp): every snapshot_interval of simulated time
  // (0: none during the run), and of the final state if snapshot_final.
  double snapshot_interval = 0.0;
  std::string snapshot_format = "xyz";  // "xyz", "vtp" or "both"
  bool snapshot_final = true;
  // Bond-orientational order (Q6, crystal-like fraction: measure/bond_order_observer.hpp)
  // every bond_order_interval of simulated time; 0: none.
  double bond_order_interval = 0.0;
  // The structure of a cohesive gas (bonded clusters within d + contact.cohesion_range,
  // S(k_min), local over global T: measure/structure_observer.hpp) every
  // structure_interval of measured time; 0: none.
  double structure_interval = 0.0;
  // The Green-Kubo shear viscosity from the pressure tensor's samples
  // (measure/pressure_tensor_observer.hpp), integrated over green_kubo_time (0: ten
  // Enskog mean free times at the measured T).
  bool viscosity_green_kubo = false;
  double green_kubo_time = 0.0;
};
std::vector<std::string> init_velocity_names();
std::vector<std::string> snapshot_format_names();

// Uniform shear by Lees-Edwards boundaries (soft model): u_x = rate (y - L/2).
struct ShearSettings {
  double rate = 0.0;  // G; 0: no shear
};

struct RunConfig {
  SystemSettings system;
  [[nodiscard]] bool hard() const { return system.model == hard_model; }
  ContactSettings contact;
  DriveSettings drive;
  RunSettings run;
  MeasureSettings measure;
  ShearSettings shear;

  // Every setting, defaults filled in, as TOML (written to the output directory).
  [[nodiscard]] toml::table to_toml() const;
};

// Reads a config file, applies `--set section.key=value` overrides, validates.
RunConfig load_run_config(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});
// The same from an already parsed table (tests, sweeps).
RunConfig parse_run_config(toml::table table, const std::vector<std::string>& overrides = {});

// The collision time of the configured contact (for the dt check and reports).
double collision_time(const ContactSettings& contact);

}  // namespace enskog

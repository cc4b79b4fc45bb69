// `enskog units --diameter D --density RHO --granular-temperature THETA (--stiffness K |
//  --max-overlap F [--overlap-speed V]) [--restitution E] [--hamaker A] [--z0 Z0]
//  [--hamaker-convention paper|derjaguin] [--out FILE] [--summary SUMMARY.json]`:
// SI powder properties in, the reduced config (TOML) out, with the scales, w, the force
// ratio and the contact time; with --summary, a run's results in SI (JSON).
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "enskog/config/si_units.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/units.hpp"
#include "enskog/serial/atomic_file.hpp"

namespace enskog::cli {

namespace {

struct UnitsArgs {
  PowderSi powder;
  std::string out;
  std::string summary;
};

std::string config_text(const PowderSi& p, const ReducedPowder& r) {
  const auto& s = r.scales;
  std::string t = fmt::format(
      "# enskog units: reduced config of a powder (radius 1, particle density 1, k_B = 1, T = 1)\n"
      "# SI in: d = {:g} m, rho_p = {:g} kg/m^3, theta = {:g} m^2/s^2, K = {:.6g} N/m, e = {:g}, A = {:g} J, "
      "Z0 = {:g} m ({} convention)\n"
      "# scales: length {:.6g} m (the radius), mass {:.6g} kg, velocity {:.6g} m/s, time {:.6g} s, energy {:.6g} J,\n"
      "#         pressure {:.6g} Pa, viscosity {:.6g} Pa s, dissipation rate {:.6g} W/m^3\n"
      "# cohesion: w = |U(Z0)| / (m theta) = {:.6g} (eq 21); F_vdW(Z0) / F_contact(0.005 d) = {:.6g} (eq 23)\n"
      "# contact time t_c = {:.6g} s = {:.6g} reduced: run.dt of t_c / 50 = {:.3g}\n"
      "[contact]\nstiffness = {:.10g}\nrestitution = {:.10g}\nhamaker = {:.10g}\nz0 = {:.10g}\n"
      "hamaker_convention = \"{}\"\n\n[drive]\ntemperature = 1.0\n\n[run]\ndt = {:.3g}\n",
      p.diameter, p.particle_density, p.granular_temperature, r.stiffness_si, p.restitution, p.hamaker, p.z0,
      p.hamaker_convention, s.length, s.mass, s.velocity, s.time, s.energy, s.pressure(), s.viscosity(),
      s.dissipation_rate(), r.cohesion_w, r.force_ratio, r.collision_time_si, r.collision_time, r.collision_time / 50.0,
      r.stiffness, r.restitution, r.hamaker, r.z0, p.hamaker_convention, r.collision_time / 50.0);
  return t;
}

// A run's results in SI: the scales times each {mean, stderr}.
nlohmann::json summary_in_si(const std::string& path, const ReducedPowder& r) {
  std::ifstream in(path);
  if (!in) throw Error("--summary", "\"" + path + "\"", "cannot be read");
  nlohmann::json summary;
  try {
    in >> summary;
  } catch (const std::exception& e) {
    throw Error("--summary", "\"" + path + "\"", std::string("is not JSON: ") + e.what());
  }
  const auto& s = r.scales;
  // theta = T / m in reduced units, times V^2.
  const double theta = s.velocity * s.velocity / units::mass;
  const std::vector<std::pair<std::string, std::pair<double, const char*>>> quantities = {
      {"T", {theta, "granular temperature theta, m^2/s^2"}},
      {"pressure", {s.pressure(), "Pa"}},
      {"viscosity", {s.viscosity(), "Pa s"}},
      {"viscosity_green_kubo", {s.viscosity(), "Pa s"}},
      {"dissipation_rate", {s.dissipation_rate(), "W/m^3"}}};
  nlohmann::json out{{"source", path}};
  // A number of the summary at key.name, or `fallback` where it has none.
  const auto number = [&](const nlohmann::json& at, const std::string& key, const char* name, double fallback) {
    if (!at.is_object() || !at.contains(name)) return fallback;
    if (!at.at(name).is_number()) throw Error("--summary " + key + "." + name, at.at(name).dump(), "must be a number");
    return at.at(name).get<double>();
  };
  if (!summary.is_object()) throw Error("--summary", "\"" + path + "\"", "must hold a JSON object (a summary.json)");
  for (const auto& [key, scale] : quantities) {
    if (!summary.contains(key) || !summary[key].is_object() || !summary[key].contains("mean")) continue;
    out[key] = {{"mean", number(summary[key], key, "mean", 0.0) * scale.first},
                {"stderr", number(summary[key], key, "stderr", 0.0) * scale.first},
                {"unit", scale.second}};
  }
  if (summary.contains("parameters") && summary["parameters"].is_object() &&
      summary["parameters"].contains("contact")) {
    const double k = number(summary["parameters"]["contact"], "parameters.contact", "stiffness", r.stiffness);
    if (std::abs(k / r.stiffness - 1.0) > 1e-6) {
      out["warning"] = fmt::format("the run's contact.stiffness {} is not this powder's {:.10g}", k, r.stiffness);
    }
  }
  return out;
}

}  // namespace

Action add_units_command(CLI::App& app) {
  auto args = std::make_shared<UnitsArgs>();
  auto* cmd = app.add_subcommand("units", "SI powder properties to the reduced config, and results back to SI");
  PowderSi& p = args->powder;
  cmd->add_option("--diameter", p.diameter, "particle diameter d, m")->required();
  cmd->add_option("--density", p.particle_density, "particle density rho_p, kg/m^3")->required();
  cmd->add_option("--granular-temperature", p.granular_temperature, "granular temperature theta = <v'^2>/3, m^2/s^2")
      ->required();
  cmd->add_option("--stiffness", p.stiffness, "spring stiffness K, N/m (or --max-overlap)");
  cmd->add_option("--max-overlap", p.max_overlap,
                  "the overlap / d a head-on collision at --overlap-speed may reach; sets K (or --stiffness)");
  cmd->add_option("--overlap-speed", p.overlap_speed,
                  "normal speed of that collision, m/s (default 3 sqrt(2 theta), three deviations)");
  cmd->add_option("--restitution", p.restitution, "restitution coefficient e")->capture_default_str();
  cmd->add_option("--hamaker", p.hamaker, "Hamaker constant A, J")->capture_default_str();
  cmd->add_option("--z0", p.z0, "inner cut-off of the surface distance Z0, m")->capture_default_str();
  cmd->add_option("--hamaker-convention", p.hamaker_convention,
                  "paper (F = A d / (12 Z^2), eq 16) or derjaguin (A R / (12 Z^2))")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "write the config here instead of standard output");
  cmd->add_option("--summary", args->summary, "a run's summary.json: print its results in SI (JSON) instead");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    const ReducedPowder r = to_reduced(args->powder);
    if (!args->summary.empty()) {
      std::puts(summary_in_si(args->summary, r).dump(2).c_str());
      return 0;
    }
    const std::string text = config_text(args->powder, r);
    if (args->out.empty()) {
      std::fputs(text.c_str(), stdout);
    } else {
      write_file_atomically(args->out, text);
    }
    return 0;
  };
}

}  // namespace enskog::cli

#include "enskog/config/run_config.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "enskog/analysis/bond_order.hpp"
#include "enskog/contact/hamaker.hpp"
#include "enskog/contact/spring_dashpot.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/names.hpp"
#include "enskog/core/system.hpp"
#include "enskog/core/units.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/init/random_packing.hpp"
#include "enskog/neighbor/verlet_list.hpp"

namespace enskog {

namespace {

std::string render(const toml::node& node) {
  std::ostringstream s;
  if (const auto* str = node.as_string()) {
    s << '"' << str->get() << '"';
  } else {
    node.visit([&](const auto& v) { s << v; });
  }
  return s.str();
}

std::string render(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Reads typed keys from the config tables and remembers which it knows, so that
// anything left over is reported as unknown.
class KeyReader {
 public:
  explicit KeyReader(const toml::table& root) : root_(root) {}

  void read(const std::string& key, double& out) {
    if (const auto* node = find(key)) {
      if (const auto v = node->value<double>(); v && (node->is_floating_point() || node->is_integer())) {
        out = *v;
      } else {
        throw Error(key, render(*node), "must be a number");
      }
    }
  }
  void read(const std::string& key, std::optional<double>& out) {
    if (find(key) != nullptr) {
      double v = 0.0;
      read(key, v);
      out = v;
    }
  }
  void read(const std::string& key, std::int64_t& out) {
    if (const auto* node = find(key)) {
      if (node->is_integer()) {
        out = node->as_integer()->get();
      } else if (const auto* f = node->as_floating_point(); f != nullptr && std::isfinite(f->get()) &&
                                                            std::trunc(f->get()) == f->get() &&
                                                            std::fabs(f->get()) < 9.0e15) {
        out = static_cast<std::int64_t>(f->get());  // 1e5 is an integer too
      } else {
        throw Error(key, render(*node), "must be an integer");
      }
    }
  }
  void read(const std::string& key, std::uint64_t& out) {
    std::int64_t v = static_cast<std::int64_t>(out);
    read(key, v);
    if (v < 0) throw Error(key, std::to_string(v), "must be >= 0");
    out = static_cast<std::uint64_t>(v);
  }
  void read(const std::string& key, std::string& out) {
    if (const auto* node = find(key)) {
      if (!node->is_string()) throw Error(key, render(*node), "must be a string");
      out = node->as_string()->get();
    }
  }
  void read(const std::string& key, bool& out) {
    if (const auto* node = find(key)) {
      if (!node->is_boolean()) throw Error(key, render(*node), "must be true or false");
      out = node->as_boolean()->get();
    }
  }
  void read(const std::string& key, std::vector<double>& out) {
    if (const auto* node = find(key)) {
      const auto* arr = node->as_array();
      if (arr == nullptr) throw Error(key, render(*node), "must be an array of numbers");
      out.clear();
      for (const auto& item : *arr) {
        const auto v = item.value<double>();
        if (!v || !(item.is_floating_point() || item.is_integer()))
          throw Error(key, render(*node), "must be an array of numbers");
        out.push_back(*v);
      }
    }
  }

  [[nodiscard]] bool has(const std::string& key) const { return root_.at_path(key).node() != nullptr; }

  void reject_unknown() const {
    for (const auto& [section, node] : root_) {
      const std::string s(section.str());
      if (!sections_.contains(s)) {
        std::string allowed;
        for (const auto& known : sections_) allowed += (allowed.empty() ? "[" : ", [") + known + "]";
        throw Error("unknown section [" + s + "] (allowed: " + allowed + ")");
      }
      const auto* table = node.as_table();
      if (table == nullptr) throw Error(s, render(node), "must be a table [" + s + "]");
      for (const auto& [key, value] : *table) {
        const std::string full = s + "." + std::string(key.str());
        if (!known_.contains(full)) {
          std::string allowed;
          for (const auto& k : known_) {
            if (k.rfind(s + ".", 0) == 0) allowed += (allowed.empty() ? "" : ", ") + k.substr(s.size() + 1);
          }
          throw Error("unknown key '" + full + "' (allowed in [" + s + "]: " + allowed + ")");
        }
      }
    }
  }

 private:
  const toml::node* find(const std::string& key) {
    known_.insert(key);
    sections_.insert(key.substr(0, key.find('.')));
    return root_.at_path(key).node();
  }

  const toml::table& root_;
  std::set<std::string> known_;
  std::set<std::string> sections_;
};

void apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
    throw Error("--set '" + assignment + "': expected section.key=value, e.g. --set system.phi=0.3");
  }
  const std::string section = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string text = assignment.substr(eq + 1);
  if (!root.contains(section)) root.insert(section, toml::table{});
  auto* table = root[section].as_table();
  if (table == nullptr) throw Error("--set '" + assignment + "': [" + section + "] is not a table");
  // A value that is valid TOML keeps its type (0.3, 100, true, [1, 2]); else it is a string.
  try {
    toml::table parsed = toml::parse("v = " + text);
    table->insert_or_assign(key, *parsed.get("v"));
  } catch (const toml::parse_error&) {
    table->insert_or_assign(key, text);
  }
}

void require(bool ok, const std::string& key, const std::string& value, const std::string& allowed) {
  if (!ok) throw Error(key, value, allowed);
}

template <class T>
bool one_of(const std::string& v, const T& names) {
  return std::find(names.begin(), names.end(), v) != names.end();
}

// Keys that belong to one model only; giving one for the other model is an error.
const std::vector<std::string>& soft_only_keys() {
  static const std::vector<std::string> keys = {
      "contact.stiffness",     "contact.hamaker", "contact.hamaker_convention", "contact.z0", "contact.cohesion_range",
      "contact.clamp_tensile", "run.dt",          "run.equilibration_steps",    "run.steps",  "run.sample_every",
      "run.threads",           "run.max_overlap", "run.checkpoint_every"};
  return keys;
}
const std::vector<std::string>& hard_only_keys() {
  static const std::vector<std::string> keys = {"contact.elastic_below", "drive.interval", "run.checkpoint_interval"};
  return keys;
}

// Checks the model, refuses the other model's keys, fills in the model's defaults and
// converts times to steps for the soft model.
void resolve_model_keys(RunConfig& c, const KeyReader& keys) {
  require(one_of(c.system.model, model_names()), "system.model", "\"" + c.system.model + "\"",
          "must be one of " + quoted_list(model_names()));
  const bool hard = c.hard();
  for (const auto& key : hard ? soft_only_keys() : hard_only_keys()) {
    if (keys.has(key)) {
      throw Error("key '" + key + "' does not apply to system.model = \"" + c.system.model + "\" (it is for the " +
                  (hard ? "soft" : "hard") + " model)");
    }
  }
  if (!keys.has("run.skin")) c.run.skin = hard ? hard_default_skin(c.system.phi) : soft_default_skin(c.system.phi);
  if (c.shear.rate != 0.0 && !keys.has("measure.rdf_every")) c.measure.rdf_every = 0;  // see validate_shear
  if (hard) return;
  // Soft model: times are an alternative to step counts, not an addition.
  const auto to_steps = [&](const char* time_key, const char* steps_key, double value, std::int64_t& steps) {
    if (!keys.has(time_key)) return;
    require(!keys.has(steps_key), time_key, render(value),
            std::string("cannot be given together with ") + steps_key + " (one sets the other)");
    require(std::isfinite(value) && value >= 0.0 && value / c.run.dt < 9.0e15, time_key, render(value), "must be >= 0");
    steps = std::llround(value / c.run.dt);
  };
  to_steps("run.equilibration_time", "run.equilibration_steps", c.run.equilibration_time, c.run.equilibration_steps);
  to_steps("run.time", "run.steps", c.run.time, c.run.steps);
  to_steps("run.sample_interval", "run.sample_every", c.run.sample_interval, c.run.sample_every);
  c.run.equilibration_time = static_cast<double>(c.run.equilibration_steps) * c.run.dt;
  c.run.time = static_cast<double>(c.run.steps) * c.run.dt;
  c.run.sample_interval = static_cast<double>(c.run.sample_every) * c.run.dt;
}

void validate_hard_run(const RunConfig& c) {
  const auto& run = c.run;
  require(std::isfinite(run.equilibration_time) && run.equilibration_time >= 0.0, "run.equilibration_time",
          render(run.equilibration_time), "must be >= 0");
  require(std::isfinite(run.time) && run.time > 0.0, "run.time", render(run.time), "must be > 0");
  require(std::isfinite(run.sample_interval) && run.sample_interval > 0.0 && run.sample_interval <= run.time,
          "run.sample_interval", render(run.sample_interval), "must be in (0, run.time = " + render(run.time) + "]");
  require(run.time / run.sample_interval < 1.0e9, "run.sample_interval", render(run.sample_interval),
          "gives more than 1e9 samples; make it larger");
  require(std::isfinite(c.drive.interval) && c.drive.interval > 0.0 &&
              (run.equilibration_time + run.time) / c.drive.interval < 1.0e10,
          "drive.interval", render(c.drive.interval), "must be > 0 (and give fewer than 1e10 actions)");
  require(std::isfinite(c.contact.elastic_below) && c.contact.elastic_below >= 0.0, "contact.elastic_below",
          render(c.contact.elastic_below), "must be >= 0 (0: every collision inelastic)");
}

void validate_soft_run(const RunConfig& c) {
  const auto& con = c.contact;
  const auto& run = c.run;
  const double tc = collision_time(con);
  require(run.dt > 0.0 && run.dt <= tc / 20.0, "run.dt", render(run.dt),
          "must be in (0, t_c/20 = " + render(tc / 20.0) + "] for contact.stiffness = " + render(con.stiffness) +
              " and contact.restitution = " + render(con.restitution) + " (t_c = " + render(tc) + ")");
  require(run.equilibration_steps >= 0, "run.equilibration_steps", std::to_string(run.equilibration_steps),
          "must be >= 0");
  require(run.steps >= 1, "run.steps", std::to_string(run.steps), "must be >= 1");
  require(run.sample_every >= 1 && run.sample_every <= run.steps, "run.sample_every", std::to_string(run.sample_every),
          "must be in [1, run.steps = " + std::to_string(run.steps) + "]");
  require(run.threads >= 1 && run.threads <= 1024, "run.threads", std::to_string(run.threads), "must be in [1, 1024]");
}

// Lees-Edwards shear (both models); the measurements that assume an isotropic, unsheared
// periodic box are refused with it.
void validate_shear(const RunConfig& c, const KeyReader& keys) {
  const double g = c.shear.rate;
  require(std::isfinite(g) && g >= 0.0, "shear.rate", render(g), "must be >= 0 (0: no shear)");
  if (g == 0.0) return;
  const double length = box_length_for(static_cast<std::size_t>(c.system.n_particles), c.system.phi, units::diameter);
  const double thermal_speed = std::sqrt(c.drive.temperature / units::mass);
  // The jump G L between the box and its image is the largest streaming speed difference;
  // beyond a few thermal speeds the gas is not near the Navier-Stokes regime and the
  // contacts across the boundary are violent.
  require(g * length <= 3.0 * thermal_speed, "shear.rate", render(g),
          "gives a velocity jump G L = " + render(g * length) + " across the box, more than 3 thermal speeds (" +
              render(3.0 * thermal_speed) + " at drive.temperature = " + render(c.drive.temperature) + "): at most " +
              render(3.0 * thermal_speed / length));
  require(!c.measure.viscosity_green_kubo, "measure.viscosity_green_kubo", "true",
          "is the equilibrium route for unsheared runs; with shear.rate > 0 the viscosity is measured directly");
  require(!keys.has("measure.rdf_every") || c.measure.rdf_every == 0, "measure.rdf_every",
          std::to_string(c.measure.rdf_every), "must be 0 with shear.rate > 0 (g(r) assumes an unsheared box)");
  require(c.measure.bond_order_interval == 0.0, "measure.bond_order_interval", render(c.measure.bond_order_interval),
          "must be 0 with shear.rate > 0 (the bond order assumes an unsheared box)");
  require(c.measure.structure_interval == 0.0, "measure.structure_interval", render(c.measure.structure_interval),
          "must be 0 with shear.rate > 0 (the local temperature assumes an unsheared box)");
}

void validate(const RunConfig& c, const KeyReader& keys) {
  const auto& sys = c.system;
  const auto& con = c.contact;
  const auto& drv = c.drive;
  const auto& run = c.run;
  const auto& mea = c.measure;
  constexpr std::int64_t max_particles = std::int64_t{1} << (32 - VerletList::shift_bits);
  require(sys.n_particles >= 2 && sys.n_particles <= max_particles, "system.n_particles",
          std::to_string(sys.n_particles),
          "must be in [2, " + std::to_string(max_particles) + "] (the neighbour lists number particles in " +
              std::to_string(32 - VerletList::shift_bits) + " bits; " + std::to_string(max_particles) +
              " spheres already take tens of GB)");
  require(sys.phi > 0.0 && sys.phi < 0.74, "system.phi", render(sys.phi),
          "must be in (0, 0.74) (FCC close packing is 0.7405)");
  require(one_of(sys.init, init_names()), "system.init", "\"" + sys.init + "\"",
          "must be one of " + quoted_list(init_names()));
  if (sys.init == "fcc") {
    require(is_fcc_count(static_cast<std::size_t>(sys.n_particles)), "system.n_particles",
            std::to_string(sys.n_particles),
            "an FCC start needs N = 4 c^3 (32, 108, 256, 500, 864, 2048, 4000, 32000, ...)");
  }
  if (sys.init == "file") {
    require(!sys.init_file.empty(), "system.init_file", "\"\"",
            "must name an extended XYZ file (e.g. an enskog snapshots.xyz) when system.init = \"file\"");
    require(one_of(sys.init_velocities, init_velocity_names()), "system.init_velocities",
            "\"" + sys.init_velocities + "\"", "must be one of " + quoted_list(init_velocity_names()));
  } else {
    for (const char* key : {"system.init_file", "system.init_velocities"}) {
      if (keys.has(key)) {
        throw Error("key '" + std::string(key) + "' only applies to system.init = \"file\" (system.init = \"" +
                    sys.init + "\")");
      }
    }
  }
  if (sys.init != "fcc" && sys.init != "file") {
    require(sys.phi <= max_random_packing_fraction, "system.phi", render(sys.phi),
            "a random start allows phi in (0, 0.60]");
  }
  require(std::isfinite(con.stiffness) && con.stiffness > 0.0, "contact.stiffness", render(con.stiffness),
          "must be > 0");
  require(con.restitution > 0.0 && con.restitution <= 1.0, "contact.restitution", render(con.restitution),
          "must be in (0, 1]");
  require(std::isfinite(con.hamaker) && con.hamaker >= 0.0, "contact.hamaker", render(con.hamaker), "must be >= 0");
  (void)hamaker_length_factor(con.hamaker_convention);  // throws naming the key and the names
  require(std::isfinite(con.z0) && con.z0 > 0.0 && con.z0 < 0.01 * units::diameter, "contact.z0", render(con.z0),
          "must be in (0, 0.02) (0.01 d)");
  require(std::isfinite(con.cohesion_range) && con.cohesion_range > con.z0 && con.cohesion_range <= units::diameter,
          "contact.cohesion_range", render(con.cohesion_range), "must be in (contact.z0, 2] (at most d)");
  require(one_of(drv.kind, driver_names()), "drive.kind", "\"" + drv.kind + "\"",
          "must be one of " + quoted_list(driver_names()));
  require(std::isfinite(drv.temperature) && drv.temperature > 0.0, "drive.temperature", render(drv.temperature),
          "must be > 0");
  if (keys.has("drive.amplitude")) {
    require(drv.kind == "random_acceleration", "drive.amplitude", render(*drv.amplitude),
            "only applies to drive.kind = \"random_acceleration\"");
    require(std::isfinite(*drv.amplitude) && *drv.amplitude > 0.0, "drive.amplitude", render(*drv.amplitude),
            "must be > 0");
  }
  if (keys.has("drive.tune_window")) {
    require(drv.kind == "random_acceleration" && !drv.amplitude, "drive.tune_window", std::to_string(drv.tune_window),
            "only applies to drive.kind = \"random_acceleration\" without a fixed drive.amplitude");
  }
  if (drv.kind == "random_acceleration" && !drv.amplitude) {
    require(con.restitution < 1.0, "drive.kind", "\"random_acceleration\"",
            "needs contact.restitution < 1 to tune its amplitude (elastic spheres never dissipate the kicks); "
            "use \"rescale\" or give drive.amplitude");
  }
  if (c.hard()) {
    validate_hard_run(c);
  } else {
    validate_soft_run(c);
  }
  require(run.checkpoint_every >= 0, "run.checkpoint_every", std::to_string(run.checkpoint_every),
          "must be >= 0 (steps; 0: off)");
  require(std::isfinite(run.checkpoint_interval) && run.checkpoint_interval >= 0.0, "run.checkpoint_interval",
          render(run.checkpoint_interval), "must be >= 0 (simulated time; 0: off)");
  require(std::isfinite(run.checkpoint_seconds) && run.checkpoint_seconds >= 0.0, "run.checkpoint_seconds",
          render(run.checkpoint_seconds), "must be >= 0 (wall seconds; 0: off)");
  require(std::isfinite(run.max_overlap) && run.max_overlap > 0.0 && run.max_overlap <= 0.5, "run.max_overlap",
          render(run.max_overlap), "must be in (0, 0.5] (a fraction of d)");
  require(run.seed >= 0, "run.seed", std::to_string(run.seed), "must be >= 0");
  require(run.skin > 0.0 && run.skin <= units::diameter * (c.hard() ? 2.0 : 1.0), "run.skin", render(run.skin),
          c.hard() ? "must be in (0, 4] (at most 2 d)" : "must be in (0, 2] (at most d)");
  for (const double t : mea.histogram_times) {
    require(std::isfinite(t) && t >= 0.0, "measure.histogram_times", render(t), "times must be >= 0");
  }
  require(mea.histogram_bins >= 2 && mea.histogram_bins <= 100000, "measure.histogram_bins",
          std::to_string(mea.histogram_bins), "must be in [2, 100000]");
  require(mea.rdf_bins >= 1 && mea.rdf_bins <= 100000, "measure.rdf_bins", std::to_string(mea.rdf_bins),
          "must be in [1, 100000]");
  require(mea.rdf_every >= 0, "measure.rdf_every", std::to_string(mea.rdf_every), "must be >= 0 (0: no g(r))");
  require(mea.cohesive_rdf_every >= 0, "measure.cohesive_rdf_every", std::to_string(mea.cohesive_rdf_every),
          "must be >= 0 (in samples; 0: no y3 from g(r))");
  require(std::isfinite(mea.snapshot_interval) && mea.snapshot_interval >= 0.0, "measure.snapshot_interval",
          render(mea.snapshot_interval), "must be >= 0 (simulated time; 0: only the final snapshot)");
  require(mea.snapshot_interval == 0.0 || (run.equilibration_time + run.time) / mea.snapshot_interval <= 1.0e6,
          "measure.snapshot_interval", render(mea.snapshot_interval),
          "gives more than 1e6 snapshots over the run (" + render(run.equilibration_time + run.time) +
              " time units); make it larger");
  require(std::isfinite(mea.bond_order_interval) && mea.bond_order_interval >= 0.0, "measure.bond_order_interval",
          render(mea.bond_order_interval), "must be >= 0 (simulated time; 0: no bond order)");
  require(mea.bond_order_interval == 0.0 || (run.equilibration_time + run.time) / mea.bond_order_interval <= 1.0e5,
          "measure.bond_order_interval", render(mea.bond_order_interval),
          "gives more than 1e5 bond-order samples over the run; make it larger");
  require(std::isfinite(mea.structure_interval) && mea.structure_interval >= 0.0, "measure.structure_interval",
          render(mea.structure_interval), "must be >= 0 (simulated time; 0: no structure)");
  require(mea.structure_interval == 0.0 || (run.equilibration_time + run.time) / mea.structure_interval <= 1.0e5,
          "measure.structure_interval", render(mea.structure_interval),
          "gives more than 1e5 structure samples over the run; make it larger");
  validate_shear(c, keys);
  require(std::isfinite(mea.green_kubo_time) && mea.green_kubo_time >= 0.0, "measure.green_kubo_time",
          render(mea.green_kubo_time), "must be >= 0 (simulated time; 0: ten mean free times)");
  require(mea.green_kubo_time == 0.0 || mea.viscosity_green_kubo, "measure.green_kubo_time",
          render(mea.green_kubo_time), "only applies with measure.viscosity_green_kubo = true");
  // Eight blocks of at least four correlation times each give the error bar.
  const double measured_time = c.hard() ? run.time : static_cast<double>(run.steps) * run.dt;
  require(mea.green_kubo_time == 0.0 || measured_time >= 32.0 * mea.green_kubo_time, "measure.green_kubo_time",
          render(mea.green_kubo_time),
          "must be at most the measured time / 32 = " + render(measured_time / 32.0) +
              " (eight blocks of four correlation times give its error)");
  require(one_of(mea.snapshot_format, snapshot_format_names()), "measure.snapshot_format",
          "\"" + mea.snapshot_format + "\"", "must be one of " + quoted_list(snapshot_format_names()));
  // The box must hold the neighbour search: L/2 >= interaction range + skin.
  const double length = box_length_for(static_cast<std::size_t>(sys.n_particles), sys.phi, units::diameter);
  const double range = units::diameter + (!c.hard() && con.hamaker > 0.0 ? con.cohesion_range : 0.0) + run.skin;
  require(length >= 2.0 * range, "system.n_particles", std::to_string(sys.n_particles),
          "too few particles: the box (L = " + render(length) +
              ") must be at least twice the interaction range + skin (" + render(range) + ")");
  require(std::isfinite(mea.rdf_max) && mea.rdf_max >= 0.0 && mea.rdf_max <= 0.5 * length, "measure.rdf_max",
          render(mea.rdf_max), "must be in [0, L/2 = " + render(0.5 * length) + "] (0: min(3 d, L/2))");
  const double bond_cutoff = BondOrderSettings{}.cutoff_over_diameter * units::diameter;
  require(mea.bond_order_interval == 0.0 || length >= 2.0 * bond_cutoff, "measure.bond_order_interval",
          render(mea.bond_order_interval),
          "needs a box (L = " + render(length) + ") at least twice the bond cutoff (" + render(bond_cutoff) +
              "): more particles, or 0");
  const double bond_distance = units::diameter + con.cohesion_range;
  require(mea.structure_interval == 0.0 || length >= 2.0 * bond_distance, "measure.structure_interval",
          render(mea.structure_interval),
          "needs a box (L = " + render(length) + ") at least twice the cluster bond distance d + cohesion_range (" +
              render(bond_distance) + "): more particles, or 0");
}

}  // namespace

double collision_time(const ContactSettings& contact) {
  const double reduced_mass = 0.5 * units::mass;
  return SpringDashpot::from_restitution(contact.stiffness, contact.restitution, reduced_mass)
      .collision_time(reduced_mass);
}

RunConfig parse_run_config(toml::table table, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) apply_override(table, o);
  RunConfig c;
  KeyReader keys(table);
  keys.read("system.model", c.system.model);
  keys.read("system.n_particles", c.system.n_particles);
  keys.read("system.phi", c.system.phi);
  keys.read("system.init", c.system.init);
  keys.read("system.init_file", c.system.init_file);
  keys.read("system.init_velocities", c.system.init_velocities);
  keys.read("contact.stiffness", c.contact.stiffness);
  keys.read("contact.restitution", c.contact.restitution);
  keys.read("contact.hamaker", c.contact.hamaker);
  keys.read("contact.hamaker_convention", c.contact.hamaker_convention);
  keys.read("contact.z0", c.contact.z0);
  keys.read("contact.cohesion_range", c.contact.cohesion_range);
  keys.read("contact.clamp_tensile", c.contact.clamp_tensile);
  keys.read("contact.elastic_below", c.contact.elastic_below);
  keys.read("shear.rate", c.shear.rate);
  keys.read("drive.kind", c.drive.kind);
  keys.read("drive.temperature", c.drive.temperature);
  keys.read("drive.amplitude", c.drive.amplitude);
  keys.read("drive.tune_window", c.drive.tune_window);
  keys.read("drive.interval", c.drive.interval);
  keys.read("run.dt", c.run.dt);
  keys.read("run.equilibration_steps", c.run.equilibration_steps);
  keys.read("run.steps", c.run.steps);
  keys.read("run.sample_every", c.run.sample_every);
  keys.read("run.equilibration_time", c.run.equilibration_time);
  keys.read("run.time", c.run.time);
  keys.read("run.sample_interval", c.run.sample_interval);
  keys.read("run.seed", c.run.seed);
  keys.read("run.skin", c.run.skin);
  keys.read("run.max_overlap", c.run.max_overlap);
  keys.read("run.threads", c.run.threads);
  keys.read("run.checkpoint_every", c.run.checkpoint_every);
  keys.read("run.checkpoint_interval", c.run.checkpoint_interval);
  keys.read("run.checkpoint_seconds", c.run.checkpoint_seconds);
  keys.read("measure.histogram_times", c.measure.histogram_times);
  keys.read("measure.histogram_bins", c.measure.histogram_bins);
  keys.read("measure.rdf_bins", c.measure.rdf_bins);
  keys.read("measure.rdf_max", c.measure.rdf_max);
  keys.read("measure.rdf_every", c.measure.rdf_every);
  keys.read("measure.cohesive_rdf_every", c.measure.cohesive_rdf_every);
  keys.read("measure.snapshot_interval", c.measure.snapshot_interval);
  keys.read("measure.snapshot_format", c.measure.snapshot_format);
  keys.read("measure.snapshot_final", c.measure.snapshot_final);
  keys.read("measure.bond_order_interval", c.measure.bond_order_interval);
  keys.read("measure.structure_interval", c.measure.structure_interval);
  keys.read("measure.viscosity_green_kubo", c.measure.viscosity_green_kubo);
  keys.read("measure.green_kubo_time", c.measure.green_kubo_time);
  keys.reject_unknown();
  resolve_model_keys(c, keys);
  validate(c, keys);
  return c;
}

RunConfig load_run_config(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("config file '" + path.string() + "' does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw Error("config file '" + path.string() + "' is a directory, not a file");
  try {
    RunConfig config = parse_run_config(toml::parse_file(path.string()), overrides);
    // An init file is relative to the config file's directory; made absolute, so that the
    // resolved config.toml (read again on --resume) names the same file.
    if (config.system.init == "file" && std::filesystem::path(config.system.init_file).is_relative()) {
      config.system.init_file =
          std::filesystem::absolute(path.parent_path() / config.system.init_file).lexically_normal().string();
    }
    return config;
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << "config file '" << path.string() << "': " << e.description() << " (line " << e.source().begin.line << ")";
    throw Error(s.str());
  }
}

std::vector<std::string> model_names() { return {hard_model, soft_model}; }
std::vector<std::string> init_velocity_names() { return {"auto", "file", "maxwell"}; }
std::vector<std::string> snapshot_format_names() { return {"both", "vtp", "xyz"}; }

double hard_default_skin(double phi) { return std::clamp(2.0 - 4.0 * (phi - 0.3), 0.8, 2.4); }

double soft_default_skin(double phi) {
  const double d = units::diameter;
  return std::clamp(0.015 * d / phi, 0.035 * d, 0.15 * d);
}

toml::table RunConfig::to_toml() const {
  toml::array times;
  for (const double t : measure.histogram_times) times.push_back(t);
  toml::table drive_table{{"kind", drive.kind}, {"temperature", drive.temperature}};
  if (drive.amplitude) drive_table.insert("amplitude", *drive.amplitude);
  if (drive.kind == "random_acceleration" && !drive.amplitude) {
    drive_table.insert("tune_window", static_cast<std::int64_t>(drive.tune_window));
  }
  toml::table contact_table{{"restitution", contact.restitution}};
  toml::table run_table;
  if (hard()) {
    contact_table.insert("elastic_below", contact.elastic_below);
    drive_table.insert("interval", drive.interval);
    run_table = toml::table{{"equilibration_time", run.equilibration_time},
                            {"time", run.time},
                            {"sample_interval", run.sample_interval},
                            {"checkpoint_interval", run.checkpoint_interval}};
  } else {
    contact_table.insert("stiffness", contact.stiffness);
    contact_table.insert("hamaker", contact.hamaker);
    contact_table.insert("hamaker_convention", contact.hamaker_convention);
    contact_table.insert("z0", contact.z0);
    contact_table.insert("cohesion_range", contact.cohesion_range);
    contact_table.insert("clamp_tensile", contact.clamp_tensile);
    run_table = toml::table{{"dt", run.dt},
                            {"equilibration_steps", run.equilibration_steps},
                            {"steps", run.steps},
                            {"sample_every", run.sample_every},
                            {"threads", run.threads},
                            {"checkpoint_every", run.checkpoint_every},
                            {"max_overlap", run.max_overlap}};
  }
  run_table.insert("seed", run.seed);
  run_table.insert("skin", run.skin);
  run_table.insert("checkpoint_seconds", run.checkpoint_seconds);
  toml::table system_table{
      {"model", system.model}, {"n_particles", system.n_particles}, {"phi", system.phi}, {"init", system.init}};
  if (system.init == "file") {
    system_table.insert("init_file", system.init_file);
    system_table.insert("init_velocities", system.init_velocities);
  }
  return toml::table{
      {"system", system_table},
      {"contact", contact_table},
      {"drive", drive_table},
      {"run", run_table},
      {"shear", toml::table{{"rate", shear.rate}}},
      {"measure", toml::table{{"histogram_times", times},
                              {"histogram_bins", measure.histogram_bins},
                              {"rdf_bins", measure.rdf_bins},
                              {"rdf_max", measure.rdf_max},
                              {"rdf_every", measure.rdf_every},
                              {"cohesive_rdf_every", measure.cohesive_rdf_every},
                              {"snapshot_interval", measure.snapshot_interval},
                              {"snapshot_format", measure.snapshot_format},
                              {"snapshot_final", measure.snapshot_final},
                              {"bond_order_interval", measure.bond_order_interval},
                              {"structure_interval", measure.structure_interval},
                              {"viscosity_green_kubo", measure.viscosity_green_kubo},
                              {"green_kubo_time", measure.green_kubo_time}}},
  };
}

}  // namespace enskog

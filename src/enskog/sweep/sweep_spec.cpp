#include "enskog/sweep/sweep_spec.hpp"

#include <fmt/format.h>

#include <map>
#include <set>
#include <sstream>

#include "enskog/core/error.hpp"

namespace enskog {

namespace {

// Short names for the parameters a sweep usually varies.
const std::map<std::string, std::string>& aliases() {
  static const std::map<std::string, std::string> table = {
      {"A", "contact.hamaker"},
      {"K", "contact.stiffness"},
      {"N", "system.n_particles"},
      {"T", "drive.temperature"},
      {"driver", "drive.kind"},
      {"e", "contact.restitution"},
      {"equilibration_steps", "run.equilibration_steps"},
      {"equilibration_time", "run.equilibration_time"},
      {"init", "system.init"},
      {"model", "system.model"},
      {"phi", "system.phi"},
      {"seed", "run.seed"},
      {"steps", "run.steps"},
      {"time", "run.time"},
  };
  return table;
}

std::string alias_list() {
  std::string s;
  for (const auto& [name, key] : aliases()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

// The short name of a dotted key, for point names and result columns.
std::string short_name(const std::string& key) {
  for (const auto& [name, k] : aliases()) {
    if (k == key) return name;
  }
  return key;
}

// A scalar TOML value as TOML text (strings quoted), as `--set` takes it.
std::string toml_text(const toml::node& node, const std::string& where) {
  if (node.is_table() || node.is_array()) throw Error(where + ": must be a single value, not a table or array");
  std::ostringstream s;
  if (const auto* str = node.as_string()) {
    s << '"' << str->get() << '"';
  } else if (const auto* real = node.as_floating_point()) {
    // The shortest text that reads back as the same double (0.3, not 0.29999999999999999).
    std::string text = fmt::format("{}", real->get());
    if (text.find_first_of(".eEni") == std::string::npos) text += ".0";
    s << text;
  } else {
    node.visit([&](const auto& v) { s << v; });
  }
  return s.str();
}

std::string point_name(const std::vector<std::pair<std::string, std::string>>& values) {
  if (values.empty()) return "base";
  std::string name;
  for (const auto& [key, text] : values) {
    if (!name.empty()) name += "_";
    name += short_name(key) + "=";
    for (const char c : text) {
      if (c == '"') continue;
      const bool plain = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' || c == '+';
      name += plain ? c : '-';
    }
  }
  return name;
}

// Copies every section of `from` into `into`, key by key (a section present in both is merged).
void merge_config(toml::table& into, const toml::table& from) {
  for (const auto& [section, node] : from) {
    const auto* table = node.as_table();
    if (table == nullptr) throw Error("sweep [base]: '" + std::string(section.str()) + "' must be a table");
    if (!into.contains(section)) into.insert(section, toml::table{});
    auto* target = into[section].as_table();
    if (target == nullptr) throw Error("sweep [base]: '" + std::string(section.str()) + "' must be a table");
    for (const auto& [key, value] : *table) target->insert_or_assign(key, value);
  }
}

// The most points a sweep may have: a few hundred bytes of [vary] lists would otherwise
// multiply out to more points than memory holds.
constexpr std::size_t max_sweep_points = 10000;

std::vector<std::vector<std::pair<std::string, std::string>>> product_points(const toml::table& vary) {
  std::size_t count = 1;
  for (const auto& [name, node] : vary) {
    (void)sweep_key(std::string(name.str()));
    const auto* list = node.as_array();
    if (list == nullptr || list->empty()) {
      throw Error("sweep [vary] " + std::string(name.str()) + ": must be a non-empty list of values, e.g. [0.1, 0.2]");
    }
    if (list->size() > max_sweep_points / count) {
      throw Error(fmt::format("sweep [vary]: the lists multiply out to more than {} points (at '{}'); split the sweep",
                              max_sweep_points, name.str()));
    }
    count *= list->size();
  }
  std::vector<std::vector<std::pair<std::string, std::string>>> points{{}};
  for (const auto& [name, node] : vary) {
    const std::string key = sweep_key(std::string(name.str()));
    const auto* list = node.as_array();
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& point : points) {
      for (const auto& item : *list) {
        auto extended = point;
        extended.emplace_back(key, toml_text(item, "sweep [vary] " + std::string(name.str())));
        next.push_back(std::move(extended));
      }
    }
    points = std::move(next);
  }
  return points;
}

}  // namespace

std::string sweep_key(const std::string& name) {
  if (const auto it = aliases().find(name); it != aliases().end()) return it->second;
  const auto dot = name.find('.');
  if (dot != std::string::npos && dot > 0 && dot + 1 < name.size()) return name;
  throw Error("sweep parameter '" + name + "': not a config key (section.key) or one of " + alias_list());
}

SweepSpec make_sweep(const std::string& name, const toml::table& base,
                     const std::vector<std::vector<std::pair<std::string, std::string>>>& points, int parallel) {
  std::vector<NamedPoint> named;
  named.reserve(points.size());
  for (const auto& values : points) named.push_back({point_name(values), values});
  return make_sweep(name, base, named, parallel);
}

SweepSpec make_sweep(const std::string& name, const toml::table& base, const std::vector<NamedPoint>& points,
                     int parallel) {
  if (parallel < 0) throw Error("sweep.parallel", std::to_string(parallel), "must be >= 0 (0: one point per core)");
  SweepSpec spec;
  spec.name = name;
  spec.parallel = parallel;
  std::set<std::string> names;
  for (const auto& [given_name, values] : points) {
    SweepPoint point;
    point.name = given_name;
    point.values = values;
    if (!names.insert(point.name).second) throw Error("sweep '" + name + "': point '" + point.name + "' appears twice");
    std::vector<std::string> overrides;
    for (const auto& [key, text] : values) {
      overrides.push_back(key + "=" + text);
      if (std::find(spec.varied_keys.begin(), spec.varied_keys.end(), key) == spec.varied_keys.end()) {
        spec.varied_keys.push_back(key);
      }
    }
    try {
      point.config = parse_run_config(base, overrides);
    } catch (const Error& e) {
      throw Error("sweep '" + name + "', point '" + point.name + "': " + e.what());
    }
    spec.points.push_back(std::move(point));
  }
  return spec;
}

SweepSpec parse_sweep(const toml::table& table, const std::filesystem::path& base_dir) {
  std::string name = "sweep";
  int parallel = 0;
  toml::table base;
  for (const auto& [section, node] : table) {
    const std::string s(section.str());
    if (s != "sweep" && s != "base" && s != "vary" && s != "point") {
      throw Error("unknown section [" + s + "] in a sweep file (allowed: [sweep], [base], [vary], [[point]])");
    }
  }
  if (const auto* sweep = table["sweep"].as_table()) {
    for (const auto& [key, node] : *sweep) {
      const std::string k(key.str());
      if (k == "name") {
        if (!node.is_string()) throw Error("sweep.name", toml_text(node, "sweep.name"), "must be a string");
        name = node.as_string()->get();
      } else if (k == "parallel") {
        if (!node.is_integer() || node.as_integer()->get() < 0 || node.as_integer()->get() > 4096) {
          throw Error("sweep.parallel", toml_text(node, "sweep.parallel"),
                      "must be an integer in [0, 4096] (0: one point per core)");
        }
        parallel = static_cast<int>(node.as_integer()->get());
      } else if (k == "base") {
        if (!node.is_string()) throw Error("sweep.base", toml_text(node, "sweep.base"), "must be a file name");
        const std::filesystem::path file = base_dir / node.as_string()->get();
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec)) {
          throw Error("sweep.base", "\"" + file.string() + "\"", "must be an existing config file");
        }
        try {
          base = toml::parse_file(file.string());
        } catch (const toml::parse_error& e) {
          throw Error("sweep.base '" + file.string() + "': " + std::string(e.description()));
        }
      } else {
        throw Error("unknown key 'sweep." + k + "' (allowed in [sweep]: name, parallel, base)");
      }
    }
  } else if (table.contains("sweep")) {
    throw Error("sweep: [sweep] must be a table");
  }
  if (table.contains("base")) {
    const auto* inline_base = table["base"].as_table();
    if (inline_base == nullptr) throw Error("sweep: [base] must be a table of config sections");
    merge_config(base, *inline_base);
  }

  std::vector<std::vector<std::pair<std::string, std::string>>> points;
  if (table.contains("vary")) {
    const auto* vary = table["vary"].as_table();
    if (vary == nullptr) throw Error("sweep: [vary] must be a table of lists");
    if (!vary->empty()) points = product_points(*vary);
  }
  if (table.contains("point")) {
    const auto* list = table["point"].as_array();
    if (list == nullptr || !list->is_array_of_tables()) {
      throw Error("sweep: 'point' must be an array of tables ([[point]] blocks)");
    }
    for (const auto& item : *list) {
      std::vector<std::pair<std::string, std::string>> values;
      for (const auto& [key, node] : *item.as_table()) {
        values.emplace_back(sweep_key(std::string(key.str())),
                            toml_text(node, "sweep [[point]] " + std::string(key.str())));
      }
      points.push_back(std::move(values));
    }
  }
  if (points.empty()) points.emplace_back();
  return make_sweep(name, base, points, parallel);
}

SweepSpec load_sweep(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("sweep file '" + path.string() + "' does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw Error("sweep file '" + path.string() + "' is a directory, not a file");
  toml::table table;
  try {
    table = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << "sweep file '" << path.string() << "': " << e.description() << " (line " << e.source().begin.line << ")";
    throw Error(s.str());
  }
  SweepSpec spec = parse_sweep(table, path.parent_path());
  if (!table["sweep"]["name"]) spec.name = path.stem().string();
  return spec;
}

}  // namespace enskog

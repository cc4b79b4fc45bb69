#include "enskog/export/closure_export.hpp"

#include <fmt/format.h>

#include <functional>
#include <map>

#include "enskog/core/error.hpp"
#include "enskog/export/closure_templates.hpp"
#include "enskog/serial/atomic_file.hpp"

namespace enskog {

namespace {

using Generator = std::function<ClosureCode(const ClosureTemplateValues&)>;

const std::map<std::string, Generator>& generators() {
  static const std::map<std::string, Generator> table = {
      {"c", closure_code_c},
      {"python", closure_code_python},
      {"fortran", closure_code_fortran},
      {"openfoam", closure_code_openfoam},
  };
  return table;
}

std::string number(double x) { return fmt::format("{:.17g}", x); }

}  // namespace

const std::vector<std::string>& closure_export_formats() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, generator] : generators()) n.push_back(name);
    return n;
  }();
  return names;
}

analysis::CohesionClosure recommended_closure(const nlohmann::json& closure_file) {
  if (!closure_file.is_object() || !closure_file.contains("closures") || !closure_file.at("closures").is_array())
    throw Error("closure.json", "no \"closures\" array", "must be a closure.json of enskog reproduce");
  const nlohmann::json* chosen = nullptr;
  int count = 0;
  for (const auto& entry : closure_file.at("closures")) {
    if (!entry.is_object() || !entry.contains("recommended")) continue;
    if (!entry.at("recommended").is_boolean())
      throw Error("closure.recommended", entry.at("recommended").dump(), "must be true or false");
    if (entry.at("recommended").get<bool>()) {
      chosen = &entry;
      ++count;
    }
  }
  if (count != 1)
    throw Error("closure.json", fmt::format("{} closures with \"recommended\": true", count), "must hold exactly one");
  return analysis::cohesion_closure_from_json(*chosen);
}

ClosureCode make_closure_code(const analysis::CohesionClosure& closure, const std::string& format,
                              const std::string& source) {
  const auto it = generators().find(format);
  if (it == generators().end())
    throw Error("--format", format, "must be one of: " + fmt::format("{}", fmt::join(closure_export_formats(), ", ")));
  ClosureTemplateValues v;
  v.source = source;
  v.formula = analysis::cohesion_closure_formula();
  for (const double c : closure.coefficients) v.coefficients.push_back(number(c));
  v.diameter = number(closure.material.diameter);
  v.density = number(closure.material.density);
  v.cohesion_range = number(closure.material.cohesion_range);
  v.length_factor = number(closure.material.length_factor);
  v.bound_fraction = number(closure.bound_fraction);
  v.validity =
      fmt::format("fitted on phi in [{:.3g}, {:.3g}], w <= {:.3g}, s <= {:.3g}; reduced chi^2 = {:.3g}",
                  closure.phi_min, closure.phi_max, closure.w_max, closure.s_max, closure.fit.reduced_chi_squared);
  return it->second(v);
}

void write_closure_code(const ClosureCode& code, const std::filesystem::path& dir) {
  for (const auto& [relative, text] : code.files) {
    const std::filesystem::path path = dir / relative;
    std::filesystem::create_directories(path.parent_path());
    write_file_atomically(path, text);
  }
}

}  // namespace enskog

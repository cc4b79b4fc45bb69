// `enskog theory QUANTITY --closure NAME --phi FROM:TO:STEP [--e E] [--phi-max P]
//  [--mfix-ma-ahmadi] [--out FILE]`: a CSV table of a kinetic-theory quantity.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "enskog/core/error.hpp"
#include "enskog/io/atomic_file.hpp"
#include "enskog/theory/radial_distribution.hpp"

namespace enskog::cli {

namespace {

struct TheoryArgs {
  std::string quantity;
  std::string closure = "carnahan_starling";
  std::string phi = "0.05:0.6:0.05";
  double restitution = 1.0;
  double phi_max = 0.0;
  bool mfix = false;
  std::string out;
};

// "a:b:step" -> a, a + step, ..., b (inclusive within round-off); or a single value.
std::vector<double> parse_range(const std::string& text) {
  std::vector<double> parts;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ':');) {
    try {
      std::size_t used = 0;
      parts.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw Error("--phi", "\"" + text + "\"", "must be a number or FROM:TO:STEP, e.g. 0.05:0.6:0.01");
    }
  }
  if (parts.size() == 1) return parts;
  if (parts.size() != 3 || !(parts[2] > 0.0) || !(parts[1] >= parts[0]) || (parts[1] - parts[0]) / parts[2] > 1e6) {
    throw Error("--phi", "\"" + text + "\"", "must be FROM:TO:STEP with STEP > 0, TO >= FROM, at most 1e6 points");
  }
  std::vector<double> values;
  const auto count = static_cast<std::size_t>(std::floor((parts[1] - parts[0]) / parts[2] + 1e-9)) + 1;
  for (std::size_t k = 0; k < count; ++k) values.push_back(parts[0] + static_cast<double>(k) * parts[2]);
  return values;
}

}  // namespace

Action add_theory_command(CLI::App& app) {
  auto args = std::make_shared<TheoryArgs>();
  auto* cmd = app.add_subcommand("theory", "Tabulate a kinetic-theory quantity against phi (CSV)");
  cmd->add_option("quantity", args->quantity,
                  "g0 (contact value and dg0/dphi), y (= 2 (1 + e) phi g0, eqs 7-8 and 30), "
                  "y_carnahan_starling (eq 29), y_hansen_goos (the accurate hard-sphere EOS)")
      ->required()
      ->check(CLI::IsMember({"g0", "y", "y_carnahan_starling", "y_hansen_goos"}));
  cmd->add_option(
         "--closure", args->closure,
         "g0 closure: " +
             [] {
               std::string names;
               for (const auto& n : theory::closure_names()) names += (names.empty() ? "" : ", ") + n;
               return names;
             }())
      ->capture_default_str();
  cmd->add_option("--phi", args->phi, "packing fractions: FROM:TO:STEP or one value")->capture_default_str();
  cmd->add_option("--e", args->restitution, "restitution coefficient for y")->capture_default_str();
  cmd->add_option("--phi-max", args->phi_max, "phi_max of the closure (default: the closure's own)");
  cmd->add_flag("--mfix-ma-ahmadi", args->mfix, "Ma-Ahmadi with the 4.5094 coefficient MFiX codes (paper: 4.5904)");
  cmd->add_option("--out", args->out, "write the CSV here instead of standard output");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    if (!(args->restitution > 0.0 && args->restitution <= 1.0)) {
      throw Error("--e", fmt::format("{}", args->restitution), "must be in (0, 1]");
    }
    theory::ClosureParameters p;
    p.phi_max = args->phi_max;
    p.ma_ahmadi_mfix_coefficient = args->mfix;
    const auto phis = parse_range(args->phi);
    std::string csv;
    if (args->quantity == "g0") {
      csv = "phi,g0,dg0_dphi\n";
      for (const double phi : phis) {
        const auto g = theory::contact_value(args->closure, phi, p);
        csv += fmt::format("{:.6f},{:.10g},{:.10g}\n", phi, g.value, g.derivative);
      }
    } else if (args->quantity == "y") {
      csv = "phi,e,g0,y\n";
      for (const double phi : phis) {
        const double g = theory::contact_value(args->closure, phi, p).value;
        csv += fmt::format("{:.6f},{},{:.10g},{:.10g}\n", phi, args->restitution, g,
                           theory::inelastic_y(phi, g, args->restitution));
      }
    } else {
      const bool cs = args->quantity == "y_carnahan_starling";
      csv = cs ? "phi,y_carnahan_starling\n" : "phi,y_hansen_goos\n";
      for (const double phi : phis) {
        if (!(phi > 0.0 && phi < 1.0)) throw Error("--phi", fmt::format("{}", phi), "must be in (0, 1)");
        csv += fmt::format("{:.6f},{:.10g}\n", phi,
                           cs ? theory::carnahan_starling_y(phi) : theory::hansen_goos_z(phi) - 1.0);
      }
    }
    if (args->out.empty()) {
      std::fputs(csv.c_str(), stdout);
    } else {
      write_file_atomically(args->out, csv);
    }
    return 0;
  };
}

}  // namespace enskog::cli

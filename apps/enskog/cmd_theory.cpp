// `enskog theory QUANTITY --closure NAME --phi FROM:TO:STEP [--e E] [--phi-max P]
//  [--mfix-ma-ahmadi] [--temperature T] [--diameter D] [--mass M] [--out FILE]`: a CSV
//  table of a kinetic-theory quantity.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "enskog/core/error.hpp"
#include "enskog/serial/atomic_file.hpp"
#include "enskog/theory/collision_rate.hpp"
#include "enskog/theory/garzo_dufty.hpp"
#include "enskog/theory/radial_distribution.hpp"
#include "enskog/theory/simple_shear.hpp"
#include "enskog/theory/transport.hpp"

namespace enskog::cli {

namespace {

struct TheoryArgs {
  std::string quantity;
  std::string closure = "carnahan_starling";
  std::string phi = "0.05:0.6:0.05";
  double restitution = 1.0;
  double phi_max = 0.0;
  bool mfix = false;
  // The paper's reduced units: d = 2, m = 4 pi / 3 = 4.18879, k_B = 1.
  double temperature = 1.0;
  double diameter = theory::paper_diameter;
  double mass = theory::paper_mass;
  double shear_rate = 0.0;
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

// What `enskog theory` tabulates: each quantity's name, its help, its CSV header, a check
// of the arguments it needs beyond the common ones, and its row at one phi. One entry a
// quantity; the help, the allowed names and the dispatch are all read from this table.
struct TheoryQuantity {
  const char* name;
  const char* help;
  const char* header;
  void (*check)(const TheoryArgs&);
  std::string (*row)(const TheoryArgs&, double phi, const theory::ClosureParameters&);
};

void no_check(const TheoryArgs& /*args*/) {}

// The chosen closure's contact value at phi.
double g0_at(const TheoryArgs& args, double phi, const theory::ClosureParameters& p) {
  return theory::contact_value(args.closure, phi, p).value;
}

void check_shear(const TheoryArgs& args) {
  if (!(args.shear_rate > 0.0 && std::isfinite(args.shear_rate))) {
    throw Error("--shear-rate", fmt::format("{}", args.shear_rate), "must be > 0 and finite");
  }
  if (!(args.restitution < 1.0)) {
    throw Error("--e", fmt::format("{}", args.restitution), "must be in (0, 1): elastic spheres heat up forever");
  }
}

void check_phi_in_the_unit_interval(double phi) {
  if (!(phi > 0.0 && phi < 1.0)) throw Error("--phi", fmt::format("{}", phi), "must be in (0, 1)");
}

const std::vector<TheoryQuantity>& theory_quantities() {
  static const std::vector<TheoryQuantity> table = {
      {"g0", "contact value and dg0/dphi", "phi,g0,dg0_dphi", no_check,
       [](const TheoryArgs& a, double phi, const theory::ClosureParameters& p) {
         const auto g = theory::contact_value(a.closure, phi, p);
         return fmt::format("{:.6f},{:.10g},{:.10g}\n", phi, g.value, g.derivative);
       }},
      {"y", "= 2 (1 + e) phi g0, eqs 7-8 and 30", "phi,e,g0,y", no_check,
       [](const TheoryArgs& a, double phi, const theory::ClosureParameters& p) {
         const double g = g0_at(a, phi, p);
         return fmt::format("{:.6f},{},{:.10g},{:.10g}\n", phi, a.restitution, g,
                            theory::inelastic_y(phi, g, a.restitution));
       }},
      {"y_carnahan_starling", "eq 29", "phi,y_carnahan_starling", no_check,
       [](const TheoryArgs& /*a*/, double phi, const theory::ClosureParameters& /*p*/) {
         check_phi_in_the_unit_interval(phi);
         return fmt::format("{:.6f},{:.10g}\n", phi, theory::carnahan_starling_y(phi));
       }},
      {"y_hansen_goos", "the accurate hard-sphere EOS", "phi,y_hansen_goos", no_check,
       [](const TheoryArgs& /*a*/, double phi, const theory::ClosureParameters& /*p*/) {
         check_phi_in_the_unit_interval(phi);
         return fmt::format("{:.6f},{:.10g}\n", phi, theory::hansen_goos_z(phi) - 1.0);
       }},
      // Dilute value (eq 1), the paper's Enskog form (eq 5 or 6), the inelastic one (eq 9
      // or 10) at --e, and the exact first-Sonine Enskog ratio to the dilute value.
      {"viscosity", "eqs 1, 5, 9, exact Enskog and Garzo-Dufty at --e",
       "phi,e,g0,mu0,mu1_eq5,mu2_eq9,eta_over_eta0_enskog,eta_over_eta0_garzo_dufty", no_check,
       [](const TheoryArgs& a, double phi, const theory::ClosureParameters& p) {
         const double g = g0_at(a, phi, p);
         const double d = a.diameter, m = a.mass, t = a.temperature, e = a.restitution;
         return fmt::format("{:.6f},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", phi, e, g,
                            theory::dilute_viscosity(d, m, t), theory::enskog_viscosity_paper(phi, g, d, m, t),
                            theory::inelastic_viscosity(phi, g, e, d, m, t), theory::enskog_viscosity_ratio(phi, g),
                            theory::garzo_dufty_viscosity(phi, g, e).ratio);
       }},
      {"conductivity", "eqs 1, 6, 10 and exact Enskog",
       "phi,e,g0,lambda0,lambda1_eq6,lambda2_eq10,lambda_over_lambda0_enskog", no_check,
       [](const TheoryArgs& a, double phi, const theory::ClosureParameters& p) {
         const double g = g0_at(a, phi, p);
         const double d = a.diameter, m = a.mass, t = a.temperature, e = a.restitution;
         return fmt::format("{:.6f},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", phi, e, g,
                            theory::dilute_conductivity(d, m, t), theory::enskog_conductivity_paper(phi, g, d, m, t),
                            theory::inelastic_conductivity(phi, g, e, d, m, t),
                            theory::enskog_conductivity_ratio(phi, g));
       }},
      // Energy dissipated per unit volume and time by the collisions of a homogeneous gas.
      {"dissipation", "Enskog's collision frequency and the collisional dissipation rate at --e",
       "phi,e,g0,collision_frequency,dissipation_rate", no_check,
       [](const TheoryArgs& a, double phi, const theory::ClosureParameters& p) {
         const double g = g0_at(a, phi, p);
         const double n = theory::number_density(phi, a.diameter);
         return fmt::format(
             "{:.6f},{},{:.10g},{:.10g},{:.10g}\n", phi, a.restitution, g,
             theory::enskog_collision_frequency(n, a.diameter, a.mass, a.temperature, g),
             theory::collisional_dissipation_rate(n, a.diameter, a.mass, a.temperature, g, a.restitution));
       }},
      {"shear_temperature", "the steady T of an undriven gas sheared at --shear-rate, Lun et al. and Garzo-Dufty",
       "phi,e,shear_rate,g0,temperature_lun1984,temperature_garzo_dufty1999", check_shear,
       [](const TheoryArgs& a, double phi, const theory::ClosureParameters& p) {
         const double g = g0_at(a, phi, p);
         const double e = a.restitution, rate = a.shear_rate;
         return fmt::format("{:.6f},{},{},{:.10g},{:.10g},{:.10g}\n", phi, e, rate, g,
                            theory::steady_shear_temperature_lun(phi, g, e, rate, a.diameter, a.mass),
                            theory::steady_shear_temperature_garzo_dufty(phi, g, e, rate, a.diameter, a.mass));
       }},
  };
  return table;
}

}  // namespace

Action add_theory_command(CLI::App& app) {
  auto args = std::make_shared<TheoryArgs>();
  auto* cmd = app.add_subcommand("theory", "Tabulate a kinetic-theory quantity against phi (CSV)");
  std::string help;
  std::vector<std::string> names;
  for (const auto& q : theory_quantities()) {
    help += fmt::format("{}{} ({})", help.empty() ? "" : ", ", q.name, q.help);
    names.emplace_back(q.name);
  }
  cmd->add_option("quantity", args->quantity, help)->required()->check(CLI::IsMember(names));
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
  cmd->add_option("--e", args->restitution, "restitution coefficient for y and the inelastic transport (eqs 9-10)")
      ->capture_default_str();
  cmd->add_option("--phi-max", args->phi_max, "phi_max of the closure (default: the closure's own)");
  cmd->add_flag("--mfix-ma-ahmadi", args->mfix, "Ma-Ahmadi with the 4.5094 coefficient MFiX codes (paper: 4.5904)");
  cmd->add_option("--temperature", args->temperature, "granular temperature T for the transport coefficients")
      ->capture_default_str();
  cmd->add_option("--diameter", args->diameter, "particle diameter d (paper's reduced units: 2)")
      ->capture_default_str();
  cmd->add_option("--mass", args->mass, "particle mass m (paper's reduced units: 4 pi / 3)")->capture_default_str();
  cmd->add_option("--shear-rate", args->shear_rate, "shear rate G of shear_temperature");
  cmd->add_option("--out", args->out, "write the CSV here instead of standard output");
  return [cmd, args]() -> int {
    if (!cmd->parsed()) return -1;
    if (!(args->restitution > 0.0 && args->restitution <= 1.0)) {
      throw Error("--e", fmt::format("{}", args->restitution), "must be in (0, 1]");
    }
    for (const auto& [key, value] : {std::pair<const char*, double>{"--temperature", args->temperature},
                                     {"--diameter", args->diameter},
                                     {"--mass", args->mass}}) {
      if (!(value > 0.0 && std::isfinite(value))) throw Error(key, fmt::format("{}", value), "must be > 0 and finite");
    }
    theory::ClosureParameters p;
    p.phi_max = args->phi_max;
    p.ma_ahmadi_mfix_coefficient = args->mfix;
    const auto phis = parse_range(args->phi);
    const auto& table = theory_quantities();
    const auto q = std::find_if(table.begin(), table.end(), [&](const auto& t) { return args->quantity == t.name; });
    if (q == table.end())
      throw Error("quantity", "\"" + args->quantity + "\"", "must be one of the names --help lists");
    q->check(*args);
    std::string csv = std::string(q->header) + "\n";
    for (const double phi : phis) csv += q->row(*args, phi, p);
    if (args->out.empty()) {
      std::fputs(csv.c_str(), stdout);
    } else {
      write_file_atomically(args->out, csv);
    }
    return 0;
  };
}

}  // namespace enskog::cli

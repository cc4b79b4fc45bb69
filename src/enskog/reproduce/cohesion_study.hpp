// The study of `enskog reproduce cohesion`: the run lengths of the quick and full modes
// and the sweep points behind every figure. Internal to the cohesion reproduction.
//
// Every point is soft spheres, N = 500, random start, Z0 = 8e-6, vdW range 0.1 d, with the
// structure (clusters, S(k_min), local T) and the bond order measured. Elastic points are
// rescaled to T; inelastic ones (e = 0.9) driven by random acceleration. The Hamaker
// constant sets both cohesion numbers at once at fixed K and T: w = a / (Z0 T), the
// paper's, and s = (a / Z0^2) / sqrt(2 K T), the saturated force against a thermal
// contact force (theory/cohesive_virial.hpp); lower T and other K move them apart.
#pragma once

#include <string>
#include <vector>

#include "enskog/sweep/sweep_spec.hpp"

namespace enskog::reproduce::detail {

struct CohesionStudy {
  std::string mode;
  double stiffness = 7.0e4;                               // the paper's K
  std::vector<double> phis;                               // the map (Fig 2) and Fig 4
  std::vector<double> map_hamaker;                        // the map's A at T = 1
  std::vector<double> scan_hamaker;                       // Fig 3: the w scan at scan_phi, T = 1
  std::vector<double> scan_cold_temperatures{0.1, 0.01};  // Fig 3: the largest A at lower T
  double scan_phi = 0.3;
  std::vector<double> inelastic_phis;  // Fig 5, e = 0.9
  std::vector<double> inelastic_hamaker;
  // Fig 6: T and K at fixed A (the closure's scaling), and one stiff contact at the
  // largest A (w of an agglomerating point with s of a homogeneous one).
  std::vector<double> scaling_temperatures{0.25, 4.0};
  std::vector<double> scaling_stiffness{1.75e4, 2.8e5};
  double scaling_hamaker = 3.0e-8;
  double stiff_stiffness = 7.0e6;
  double equilibration = 5.0;
  double time = 40.0;
  double dilute_factor_cap = 2.0;  // dilute points measure up to this many times longer
};

CohesionStudy make_cohesion_study(bool full);

// Point names: "map/A=3e-08_phi=0.30", "scan/A=3e-11", "scan/A=3e-07_T=0.10",
// "inelastic/A=3e-08_phi=0.30", "scaling/T=0.25", "scaling/K=1.75e+04", "scaling/stiff".
std::string map_name(double hamaker, double phi);
std::string scan_name(double hamaker, double temperature = 1.0);
std::string inelastic_name(double hamaker, double phi);
std::string scaling_temperature_name(double temperature);
std::string scaling_stiffness_name(double stiffness);
std::string stiff_name();

std::vector<NamedPoint> cohesion_points(const CohesionStudy& s);

}  // namespace enskog::reproduce::detail

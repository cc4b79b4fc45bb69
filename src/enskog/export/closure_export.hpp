// `enskog export closure`: the recommended cohesion closure of a closure.json
// (analysis/cohesion_closure.hpp: y3 and the solids pressure p_s of eq 30 with it) as
// code for a CFD solver, in one of the formats of closure_export_formats():
// - "c": one header, enskog_closure.h (static inline functions, C99 and C++);
// - "python": one module, enskog_closure.py (y3, solids_pressure; math only);
// - "fortran": a module, enskog_closure.f90 (pure functions, Fortran 2008 for erfc), and
//   usr_properties_enskog.f, the body of MFiX's USR_PROP_Mus user hook that sets P_S;
// - "openfoam": an OpenFOAM v1912 granularPressureModel (EnskogCohesive) and radialModel
//   (EnskogCarnahanStarling) with Make/files and Make/options, for the kineticTheory of
//   twoPhaseEulerFoam.
// Every format writes the same y3 and solids pressure (which is not eq 30 plus y3:
// analysis/cohesion_closure.hpp) with the coefficients to 17 significant digits;
// the functions take the closure's material (d, rho_p, Z_max, convention) as fitted, and a
// second variant (suffix _material, or keyword arguments in Python) takes them as
// arguments, so SI values can be used: the closure is dimensionally consistent.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "enskog/analysis/cohesion_closure.hpp"

namespace enskog {

const std::vector<std::string>& closure_export_formats();

// The entry of closure.json's "closures" that carries "recommended": true, read as a
// closure. Throws enskog::Error (key "closure.json") when there is none, or more than one,
// or it is malformed.
analysis::CohesionClosure recommended_closure(const nlohmann::json& closure_file);

struct ClosureCode {
  std::vector<std::pair<std::string, std::string>> files;  // relative path, text
};

// Throws enskog::Error (key "--format") naming the allowed formats.
ClosureCode make_closure_code(const analysis::CohesionClosure& closure, const std::string& format,
                              const std::string& source);

void write_closure_code(const ClosureCode& code, const std::filesystem::path& dir);

}  // namespace enskog

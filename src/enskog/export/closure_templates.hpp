// The code templates of `enskog export closure` (closure_export.hpp), one generator per
// format. Each writes the formula of analysis/cohesion_closure.hpp in its language; the
// tests compile or import the output and compare it with the library to 1e-12.
#pragma once

#include <string>
#include <vector>

#include "enskog/export/closure_export.hpp"

namespace enskog {

struct ClosureTemplateValues {
  std::string source;                     // where the closure came from (the closure.json path)
  std::string formula;                    // analysis::cohesion_closure_formula()
  std::string validity;                   // the fitted ranges and chi^2, for the header comment
  std::vector<std::string> coefficients;  // c_k to 17 digits
  std::string diameter, density, cohesion_range, length_factor;
  std::string bound_fraction;  // beta
};

// "@KEY@" in text replaced by the values (SOURCE, FORMULA, VALIDITY, NCOEF, COEFS joined
// by `separator` with `suffix` after each, D, RHO, RANGE, LF, BETA, VERSION).
std::string fill_closure_template(std::string text, const ClosureTemplateValues& v, const std::string& separator,
                                  const std::string& suffix = "");

ClosureCode closure_code_c(const ClosureTemplateValues& v);
ClosureCode closure_code_python(const ClosureTemplateValues& v);
ClosureCode closure_code_fortran(const ClosureTemplateValues& v);
ClosureCode closure_code_openfoam(const ClosureTemplateValues& v);

}  // namespace enskog

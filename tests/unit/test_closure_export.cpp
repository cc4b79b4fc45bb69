// `enskog export closure`: the C header compiled with gcc, the Fortran module with
// gfortran and the Python module imported, each evaluated at many (phi, A, T, K, e) and
// compared with the library's closure to 1e-12 relative; the OpenFOAM classes (which need
// OpenFOAM's headers and wmake, not in Debian's package) carry the same coefficients; the
// CLI writes the files of the recommended closure and refuses what it cannot export.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "../test_support.hpp"
#include "enskog/analysis/cohesion_closure.hpp"
#include "enskog/contact/hamaker.hpp"
#include "enskog/core/error.hpp"
#include "enskog/export/closure_export.hpp"

namespace enskog {
namespace {

analysis::CohesionClosure test_closure() {
  analysis::CohesionClosure c;
  c.coefficients = {1.0071234567890123, -0.047743210987654321, 0.0123};
  c.bound_fraction = 0.61234567890123456;
  c.phi_min = 0.05;
  c.phi_max = 0.45;
  return c;
}

struct Case {
  double phi, hamaker, temperature, stiffness, restitution;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (int i = 0; i < 12; ++i)
    for (const double hamaker : {3e-12, 3e-10, 7.2e-8, 3e-7})
      for (const double temperature : {0.25, 1.0})
        out.push_back({0.02 + 0.045 * i, hamaker, temperature, i % 2 ? 7e4 : 2.8e5, i % 3 ? 1.0 : 0.85});
  return out;
}

std::string cases_text() {
  std::string t;
  for (const auto& c : cases())
    t += fmt::format("{:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", c.phi, c.hamaker, c.temperature, c.stiffness,
                     c.restitution);
  return t;
}

// Reads "y3 p_s" per line and compares them with the library.
void expect_matches_library(const std::string& output, const std::string& language) {
  const auto closure = test_closure();
  std::istringstream in(output);
  std::size_t k = 0;
  for (const auto& c : cases()) {
    double y3 = 0.0;
    double ps = 0.0;
    ASSERT_TRUE(in >> y3 >> ps) << language << ": line " << k << " of\n" << output;
    const double want_y3 = closure.y3(c.phi, c.hamaker, c.temperature, c.stiffness, 8e-6, c.restitution);
    const double want_ps = closure.solids_pressure(c.phi, c.temperature, c.restitution, c.hamaker, c.stiffness, 8e-6);
    EXPECT_NEAR(y3, want_y3, 1e-12 * std::abs(want_y3)) << language << " phi = " << c.phi << " A = " << c.hamaker;
    EXPECT_NEAR(ps, want_ps, 1e-12 * std::abs(want_ps)) << language << " phi = " << c.phi << " A = " << c.hamaker;
    ++k;
  }
  EXPECT_EQ(k, cases().size());
}

std::filesystem::path write_code(const std::string& format) {
  const auto dir = testing::fresh_test_dir("closure_" + format);
  write_closure_code(make_closure_code(test_closure(), format, "test"), dir);
  std::ofstream(dir / "cases.txt") << cases_text();
  return dir;
}

std::string run_shell(const std::string& command) {
  const std::string log = (enskog::testing::scratch_root() / "closure_export.log").string();
  const int status = std::system((command + " > '" + log + "' 2>&1").c_str());
  const std::string text = testing::read_text(log);
  EXPECT_EQ(status, 0) << command << "\n" << text;
  return text;
}

TEST(ClosureExport, CHeaderCompilesAndAgreesWithTheLibrary) {
  const auto dir = write_code("c");
  std::ofstream(dir / "main.c") << R"(#include <stdio.h>
#include "enskog_closure.h"
int main(void) {
  double phi, a, t, k, e;
  FILE* f = fopen("cases.txt", "r");
  while (fscanf(f, "%lf %lf %lf %lf %lf", &phi, &a, &t, &k, &e) == 5)
    printf("%.17g %.17g\n", enskog_closure_y3(phi, a, t, k, 8e-6, e),
           enskog_closure_solids_pressure(phi, t, e, a, k, 8e-6));
  return 0;
}
)";
  run_shell("cd '" + dir.string() + "' && gcc -std=c99 -Wall -Wextra -Werror -O2 main.c -o main -lm");
  expect_matches_library(run_shell("cd '" + dir.string() + "' && ./main"), "C");
}

TEST(ClosureExport, FortranModuleCompilesAndAgreesWithTheLibrary) {
  const auto dir = write_code("fortran");
  EXPECT_TRUE(std::filesystem::exists(dir / "usr_properties_enskog.f"));
  std::ofstream(dir / "main.f90") << R"(program check
  use enskog_closure
  implicit none
  integer, parameter :: dp = kind(1.0d0)
  real(dp) :: phi, a, t, k, e
  integer :: io
  open(10, file='cases.txt', status='old')
  do
    read(10, *, iostat=io) phi, a, t, k, e
    if (io /= 0) exit
    write(*, '(2ES26.17E3)') enskog_y3(phi, a, t, k, 8.0e-6_dp, e), enskog_solids_pressure(phi, t, e, a, k, 8.0e-6_dp)
  end do
end program check
)";
  run_shell("cd '" + dir.string() + "' && gfortran -std=f2008 -Wall -Werror -O2 enskog_closure.f90 main.f90 -o main");
  expect_matches_library(run_shell("cd '" + dir.string() + "' && ./main"), "Fortran");
}

TEST(ClosureExport, PythonModuleImportsAndAgreesWithTheLibrary) {
  const auto dir = write_code("python");
  std::ofstream(dir / "check.py") << R"(import enskog_closure as c
for line in open("cases.txt"):
    phi, a, t, k, e = map(float, line.split())
    print(repr(c.y3(phi, a, t, k, restitution=e)), repr(c.solids_pressure(phi, t, e, a, k)))
)";
  expect_matches_library(run_shell("cd '" + dir.string() + "' && python3 check.py"), "Python");
}

// The _material variants in SI with the Derjaguin convention: a 50 um powder of
// 1500 kg/m^3, A = 1e-19 J, K = 100 N/m, Z0 = 0.4 nm, the vdW range 5 um, T = m Theta.
TEST(ClosureExport, MaterialVariantsAgreeInSiWithTheDerjaguinConvention) {
  analysis::CohesionClosure closure = test_closure();
  closure.material = {5e-5, 1500.0, 5e-6, hamaker_length_factor("derjaguin")};
  const auto dir = testing::fresh_test_dir("closure_si");
  write_closure_code(make_closure_code(closure, "c", "test"), dir / "c");
  write_closure_code(make_closure_code(closure, "python", "test"), dir / "py");
  const double mass = closure.material.mass();
  std::string cases;
  std::vector<std::array<double, 3>> points;  // phi, Theta, e
  for (const double phi : {0.05, 0.2, 0.4})
    for (const double theta : {1e-3, 1e-2})
      for (const double e : {1.0, 0.9}) points.push_back({phi, theta, e});
  for (const auto& p : points) cases += fmt::format("{:.17g} {:.17g} {:.17g}\n", p[0], mass * p[1], p[2]);
  std::ofstream(dir / "cases.txt") << cases;
  std::ofstream(dir / "c" / "main.c") << R"(#include <stdio.h>
#include "enskog_closure.h"
int main(void) {
  double phi, t, e;
  FILE* f = fopen("../cases.txt", "r");
  while (fscanf(f, "%lf %lf %lf", &phi, &t, &e) == 3)
    printf("%.17g %.17g\n", enskog_closure_y3_material(phi, 1e-19, t, 100.0, 4e-10, e, 5e-5, 1500.0, 5e-6),
           enskog_closure_solids_pressure_material(phi, t, e, 1e-19, 100.0, 4e-10, 5e-5, 1500.0, 5e-6));
  return 0;
}
)";
  std::ofstream(dir / "py" / "check.py") << R"(import enskog_closure as c
for line in open("../cases.txt"):
    phi, t, e = map(float, line.split())
    m = dict(diameter=5e-5, density=1500.0, cohesion_range=5e-6)
    print(repr(c.y3(phi, 1e-19, t, 100.0, 4e-10, e, **m)), repr(c.solids_pressure(phi, t, e, 1e-19, 100.0, 4e-10, **m)))
)";
  run_shell("cd '" + (dir / "c").string() + "' && gcc -std=c99 -Wall -Werror -O2 main.c -o main -lm");
  for (const std::string& out : {run_shell("cd '" + (dir / "c").string() + "' && ./main"),
                                 run_shell("cd '" + (dir / "py").string() + "' && python3 check.py")}) {
    std::istringstream in(out);
    for (const auto& p : points) {
      double y3 = 0.0;
      double ps = 0.0;
      ASSERT_TRUE(in >> y3 >> ps) << out;
      const double t = mass * p[1];
      const double want_y3 = closure.y3(p[0], 1e-19, t, 100.0, 4e-10, p[2]);
      const double want_ps = closure.solids_pressure(p[0], t, p[2], 1e-19, 100.0, 4e-10);
      EXPECT_NEAR(y3, want_y3, 1e-12 * std::abs(want_y3)) << "phi = " << p[0] << " Theta = " << p[1];
      EXPECT_NEAR(ps, want_ps, 1e-12 * std::abs(want_ps)) << "phi = " << p[0] << " Theta = " << p[1];
      EXPECT_LT(y3, 0.0);
    }
  }
}

TEST(ClosureExport, OpenFoamClassesCarryTheCoefficients) {
  const auto dir = write_code("openfoam");
  const std::string c = testing::read_text((dir / "EnskogCohesive.C").string());
  for (const double k : test_closure().coefficients)
    EXPECT_NE(c.find(fmt::format("{:.17g}", k)), std::string::npos) << k;
  EXPECT_NE(c.find("enskogNcoef = 3"), std::string::npos);
  for (const char* f :
       {"EnskogCohesive.H", "EnskogCarnahanStarling.H", "EnskogCarnahanStarling.C", "Make/files", "Make/options"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_NE(testing::read_text((dir / "Make/files").string()).find("EnskogCohesive.C"), std::string::npos);
}

TEST(ClosureExport, RefusesAnUnknownFormatAndAFileWithoutOneRecommendedClosure) {
  try {
    (void)make_closure_code(test_closure(), "matlab", "test");
    FAIL() << "matlab was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "--format");
    EXPECT_NE(std::string(e.what()).find("openfoam"), std::string::npos) << e.what();
  }
  nlohmann::json file = {{"closures", nlohmann::json::array()}};
  EXPECT_THROW((void)recommended_closure(file), Error);
  nlohmann::json entry = analysis::to_json(test_closure());
  entry["recommended"] = true;
  file["closures"].push_back(entry);
  EXPECT_EQ(recommended_closure(file).coefficients, test_closure().coefficients);
  file["closures"].push_back(entry);
  EXPECT_THROW((void)recommended_closure(file), Error);
}

TEST(ClosureExport, CliWritesThePythonModuleOfTheRecommendedClosure) {
  const auto dir = testing::fresh_test_dir("closure_cli");
  nlohmann::json entry = analysis::to_json(test_closure());
  entry["recommended"] = true;
  nlohmann::json other = entry;
  other["recommended"] = false;
  other["coefficients"] = {2.0};
  std::ofstream(dir / "closure.json") << nlohmann::json{{"closures", {other, entry}}}.dump();
  std::string out;
  ASSERT_EQ(testing::run_enskog("export closure '" + (dir / "closure.json").string() + "' --format python --out '" +
                                    (dir / "py").string() + "'",
                                &out),
            0)
      << out;
  const std::string module = testing::read_text((dir / "py" / "enskog_closure.py").string());
  EXPECT_NE(module.find(fmt::format("{:.17g}", test_closure().coefficients[1])), std::string::npos);
  EXPECT_EQ(module.find("2.0,)"), std::string::npos);  // not the entry that is not recommended
  EXPECT_NE(testing::run_enskog("export closure '" + (dir / "closure.json").string() + "' --format matlab --out '" +
                                    (dir / "m").string() + "'",
                                &out),
            0);
  EXPECT_NE(out.find("--format"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "m"));
}

}  // namespace
}  // namespace enskog

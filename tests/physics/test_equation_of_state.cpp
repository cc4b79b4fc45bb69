// Elastic soft spheres (K = 7e4) held at T = 1 by rescaling: the virial y lies within
// 3 % of the Carnahan-Starling column of reference/eos_fluid.csv, with a standard
// error small enough (< 1 %) for the comparison to mean something.
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"

namespace enskog {
namespace {

class EquationOfState : public ::testing::TestWithParam<std::pair<double, std::int64_t>> {};

TEST_P(EquationOfState, ElasticRescaledYOnCarnahanStarling) {
  const auto [phi, steps] = GetParam();
  const double y_cs = testing::ReferenceTable("eos_fluid.csv").lookup("phi", phi, "y_CS");
  RunConfig c;
  c.system.phi = phi;
  c.run.equilibration_steps = 20000;
  c.run.steps = steps;
  c.run.seed = 5;
  c.measure.rdf_every = 0;
  RunOptions o;
  o.out_dir = enskog::testing::scratch_root() / ("enskog_eos_" + std::to_string(phi));
  o.force = true;
  const auto summary = run_simulation(c, o);
  const double y = summary["y"]["mean"];
  const double se = summary["y"]["stderr"];
  EXPECT_LT(se, 0.01 * y_cs);
  EXPECT_NEAR(y, y_cs, 0.03 * y_cs) << "stderr " << se;
  RecordProperty("y", std::to_string(y));
  RecordProperty("stderr", std::to_string(se));
  std::filesystem::remove_all(o.out_dir);
}

INSTANTIATE_TEST_SUITE_P(Fluid, EquationOfState,
                         ::testing::Values(std::make_pair(0.1, std::int64_t{3000000}),
                                           std::make_pair(0.3, std::int64_t{800000})));

}  // namespace
}  // namespace enskog

// The cohesive part of the virial of a homogeneous cohesive gas (N = 500, phi = 0.3,
// e = 1 rescaled to T = 1, K = 7e4, A = 7.2e-8: s = 0.50, w = 1.5e-3, so cohesion doubles
// the contacts):
// - against the closure from contacts with the equilibrium count and no fitted
//   coefficient (theory/cohesive_virial.hpp): within 5 % plus 3 standard errors; the
//   same closure for weak cohesion (100 times smaller A, scaled up) is half of it;
// - y3 from the finely binned pair distribution (measure/cohesive_rdf_observer.hpp)
//   against the virial's, within 3 standard errors plus 1 % (the binning).
// Measured here (AMD EPYC, seed 3): y3 / closure = 0.96 +- 0.01; from g(r) within 0.1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../run_in_scratch.hpp"
#include "enskog/analysis/cohesion_closure.hpp"

namespace enskog {
namespace {

TEST(CohesiveVirial, MatchesTheClosureFromContactsAndTheRdfRoute) {
  const std::string text =
      "[system]\nn_particles = 500\nphi = 0.3\ninit = \"random\"\n[contact]\nstiffness = 7.0e4\nrestitution = "
      "1.0\nhamaker = 7.2e-8\nz0 = 8.0e-6\ncohesion_range = 0.2\n[drive]\nkind = \"rescale\"\ntemperature = "
      "1.0\n[run]\ndt = 1.0e-4\nequilibration_time = 5\ntime = 60\nsample_interval = 0.05\nseed = 3\n[measure]\n"
      "rdf_every = 0\ncohesive_rdf_every = 1\n";
  const auto s = testing::run_in_scratch("cohesive_virial", text, [](const std::filesystem::path& dir) {
    EXPECT_TRUE(std::filesystem::exists(dir / "cohesive_rdf.csv"));
  });
  const double y3 = s["y_cohesive"]["mean"].get<double>();
  const double err = s["y_cohesive"]["stderr"].get<double>();
  ASSERT_GT(err, 0.0);
  const double t = s["T"]["mean"].get<double>();
  const analysis::CohesionMaterial material;
  const auto parts = analysis::contact_model_parts(material, 0.3, 7.2e-8, t, 7.0e4, 8.0e-6, 1.0);
  const double closure = parts.binary + parts.bound;
  EXPECT_NEAR(y3 / closure, 1.0, 0.05 + 3.0 * err / std::abs(closure)) << y3 << " +- " << err << " vs " << closure;
  // Without cohesion's longer contacts (binary and bound) the closure would be half of it.
  const double no_cohesion_effect = analysis::contact_model_parts(material, 0.3, 7.2e-10, t, 7.0e4, 8.0e-6, 1.0).binary;
  EXPECT_GT(y3 / (100.0 * no_cohesion_effect), 1.5) << "cohesion lengthens the contacts";
  const double from_rdf = s["y_cohesive_from_rdf"]["mean"].get<double>();
  const double rdf_err = s["y_cohesive_from_rdf"]["stderr"].get<double>();
  EXPECT_NEAR(from_rdf, y3, 0.01 * std::abs(y3) + 3.0 * std::hypot(err, rdf_err)) << from_rdf << " vs " << y3;
}

}  // namespace
}  // namespace enskog

// The pressure tensor and the dissipation rate of a homogeneous driven gas, in both
// models (N = 500, phi = 0.3, e = 0.9, rescaled to T = 1): the tensor is isotropic (the
// off-diagonal components vanish and the diagonal ones agree, within their errors), its
// trace over 3 is n T (1 + y) with the thermo observer's T and y, and the energy the
// contacts dissipate is the kinetic theory's collisional rate
// (theory::collisional_dissipation_rate, checked against Haff's cooling time of
// reference/haff.csv in the unit label). The rate counts the collisions of Enskog's theory
// with Maxwellian speeds, and the measured collision rate and normal speeds of a dense
// driven gas each fall a little short of that: the rate may fall short by 6 % of the
// theory and exceed it by nothing, each plus three standard errors of the run's mean.
// Measured on these runs (AMD EPYC, seed 3): 0.959 (hard) and 0.944 (soft) of the
// theory, with standard errors of 0.4 % and 0.9 %; the soft run gave 0.938 once the pair
// loop's force additions were rounded as fused multiply-adds (the same physics, other
// last bits), 0.7 of a standard error away.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "../run_in_scratch.hpp"

namespace enskog {
namespace {

nlohmann::json run(const std::string& name, const std::string& model, double restitution, double time) {
  const std::string text = "[system]\nmodel = \"" + model +
                           "\"\nn_particles = 500\nphi = 0.3\n[contact]\nrestitution = " + std::to_string(restitution) +
                           "\n[drive]\nkind = \"rescale\"\ntemperature = 1.0\n[run]\nequilibration_time = 10\ntime = " +
                           std::to_string(time) + "\nseed = 3\n[measure]\nrdf_every = 0\n";
  return testing::run_in_scratch("pt_" + name, text, [](const std::filesystem::path& dir) {
    EXPECT_TRUE(std::filesystem::exists(dir / "pressure_tensor.csv"));
  });
}

double mean(const nlohmann::json& j) { return j["mean"].get<double>(); }
double stderr_of(const nlohmann::json& j) { return j["stderr"].get<double>(); }

void expect_isotropic_and_consistent(const nlohmann::json& s) {
  const auto& p = s["pressure_tensor"];
  for (const char* c : {"xy", "xz", "yz"}) {
    EXPECT_GT(stderr_of(p[c]), 0.0) << c;
    EXPECT_LT(std::abs(mean(p[c])), 4.0 * stderr_of(p[c])) << c << " = " << mean(p[c]) << " +- " << stderr_of(p[c]);
  }
  for (const auto& [a, b] : {std::pair{"xx", "yy"}, std::pair{"yy", "zz"}, std::pair{"xx", "zz"}}) {
    const double combined = std::hypot(stderr_of(p[a]), stderr_of(p[b]));
    EXPECT_LT(std::abs(mean(p[a]) - mean(p[b])), 4.0 * combined) << a << " against " << b;
  }
  const double n = 6.0 * 0.3 / (std::numbers::pi * std::pow(units::diameter, 3));
  const double from_virial = n * mean(s["T"]) * (1.0 + mean(s["y"]));
  EXPECT_NEAR(mean(s["pressure"]), from_virial, 0.01 * from_virial);
  const double trace = mean(p["xx"]) + mean(p["yy"]) + mean(p["zz"]);
  EXPECT_NEAR(trace / 3.0, mean(s["pressure"]), 1e-9 * trace);
}

void expect_dissipation_near_theory(const nlohmann::json& s) {
  const auto& rate = s["dissipation_rate"];
  const double theory = rate["theory"];
  EXPECT_LT(stderr_of(rate), 0.02 * theory);
  // One-sided: the theory counts more collisions than a dense driven gas has, not fewer.
  EXPECT_GT(mean(rate), (1.0 - 0.06) * theory - 3.0 * stderr_of(rate))
      << "measured " << mean(rate) << " +- " << stderr_of(rate);
  EXPECT_LT(mean(rate), theory + 3.0 * stderr_of(rate)) << "measured " << mean(rate) << " +- " << stderr_of(rate);
}

TEST(PressureTensor, HardSpheresAreIsotropicAndDissipateAsKineticTheory) {
  const auto s = run("hard", "hard", 0.9, 300.0);
  expect_isotropic_and_consistent(s);
  expect_dissipation_near_theory(s);
}

TEST(PressureTensor, SoftSpheresAreIsotropicAndDissipateAsKineticTheory) {
  const auto s = run("soft", "soft", 0.9, 60.0);
  expect_isotropic_and_consistent(s);
  EXPECT_LT(std::abs(mean(s["pressure_tensor_cohesive"]["xx"])), 1e-300);  // no cohesion
  expect_dissipation_near_theory(s);
}

TEST(PressureTensor, ElasticRunsReportNoDissipation) {
  const auto s = run("elastic", "hard", 1.0, 20.0);
  EXPECT_FALSE(s.contains("dissipation_rate"));
  EXPECT_TRUE(s.contains("pressure_tensor"));
}

}  // namespace
}  // namespace enskog

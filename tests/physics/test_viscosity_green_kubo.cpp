// The Green-Kubo shear viscosity of the elastic fluid at phi = 0.3 (N = 500, T = 1):
// the hard-sphere value against Enskog's (first Sonine approximation, Carnahan-Starling
// g0; the formula is checked against reference/enskog_transport.csv in the unit label),
// and the soft-sphere value against the hard-sphere one, two models, one viscosity.
// Measured on these runs (AMD EPYC): hard 0.360 +- 0.014 (0.97 of Enskog's 0.371). The 10 %
// allowed against Enskog is this project's choice, three times the measured deviation;
// no published molecular-dynamics value is in reference/. The soft run's relative
// standard error is itself a statistic of one trajectory: over run.seed = 1 ... 6 it was
// 0.067 to 0.130 (eta 0.27 to 0.41), so its bound, 0.2, is 1.5 times the largest seen.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "../run_in_scratch.hpp"

namespace enskog {
namespace {

nlohmann::json run(const std::string& name, const std::string& text) {
  bool wrote_file = false;
  const auto summary = testing::run_in_scratch("gk_" + name, text, [&](const std::filesystem::path& dir) {
    wrote_file = std::filesystem::exists(dir / "green_kubo.csv");
  });
  const auto gk = summary["viscosity_green_kubo"];
  EXPECT_EQ(wrote_file, !gk.contains("error"));
  return gk;
}

// The elastic fluid at phi = 0.3, undriven, with Green-Kubo on; model and run keys added.
std::string config(const std::string& model, const std::string& run_keys) {
  return "[system]\nmodel = \"" + model +
         "\"\nn_particles = 500\nphi = 0.3\n[contact]\nrestitution = 1.0\n[drive]\nkind = \"none\"\n[run]\n" +
         run_keys + "[measure]\nrdf_every = 0\nviscosity_green_kubo = true\n";
}

const std::string hard_config = config("hard", "equilibration_time = 20\ntime = 2000\nsample_interval = 0.02\n");
// Samples every 10 steps (1e-3), well inside a contact (t_c = 0.017).
const std::string soft_config = config("soft", "equilibration_time = 5\ntime = 200\nsample_every = 10\n");

TEST(ViscosityGreenKubo, HardSpheresNearEnskogAndSoftSpheresAgreeWithThem) {
  const auto hard = run("hard", hard_config);
  ASSERT_FALSE(hard.contains("error")) << hard.dump();
  const double eta = hard["mean"];
  const double se = hard["stderr"];
  const double enskog = hard["enskog"];
  EXPECT_LT(se, 0.05 * eta);
  EXPECT_NEAR(eta / enskog, 1.0, 0.10) << eta << " +- " << se << " against Enskog " << enskog;

  const auto soft = run("soft", soft_config);
  ASSERT_FALSE(soft.contains("error")) << soft.dump();
  const double eta_soft = soft["mean"];
  const double se_soft = soft["stderr"];
  EXPECT_LT(se_soft, 0.2 * eta_soft);
  EXPECT_NEAR(eta_soft, eta, 3.0 * std::hypot(se, se_soft)) << "soft " << eta_soft << " +- " << se_soft;
}

TEST(ViscosityGreenKubo, TooShortARunSaysSoInsteadOfANumber) {
  std::string text = hard_config;
  text.replace(text.find("time = 2000"), 11, "time = 40");
  const auto hard = run("short", text);
  EXPECT_TRUE(hard.contains("error"));
  EXPECT_FALSE(hard.contains("mean"));
}

}  // namespace
}  // namespace enskog

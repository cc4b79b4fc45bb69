// The enskog executable end to end: a short run writes the documented outputs; a bad
// config exits non-zero, names the key and writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "../test_support.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, std::string* output = nullptr) { return enskog::testing::run_enskog(args, output); }

TEST(Cli, ShortRunWritesTheDocumentedOutputs) {
  const fs::path out = enskog::testing::scratch_root() / "enskog_cli_run";
  fs::remove_all(out);
  const std::string config = std::string(ENSKOG_SOURCE_DIR) + "/examples/quick_elastic.toml";
  std::string text;
  ASSERT_EQ(run("run " + config + " --out " + out.string() +
                    " --set run.steps=2000 --set run.equilibration_steps=500 --set run.sample_every=10"
                    " --set measure.histogram_times=[0.0,0.1]",
                &text),
            0)
      << text;
  EXPECT_NE(text.find("y  ="), std::string::npos) << text;
  for (const char* f : {"config.toml", "timeseries.csv", "summary.json", "velocity_histograms.csv", "rdf.csv"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  for (const char* k : {"y", "y_contact", "y_cohesive", "T"}) {
    EXPECT_TRUE(s[k].contains("mean") && s[k].contains("stderr")) << k;
  }
  EXPECT_GT(s["performance"]["particle_steps_per_second"].get<double>(), 0.0);
  EXPECT_EQ(s["seed"], 1);
  EXPECT_EQ(s["parameters"]["run"]["steps"], 2000);
  // Timeseries: header plus one row per sample from step 0 to 2500.
  std::ifstream ts(out / "timeseries.csv");
  std::size_t lines = 0;
  for (std::string l; std::getline(ts, l);) ++lines;
  EXPECT_EQ(lines, 1 + 251U);
  // A second run into the same directory is refused without --force.
  EXPECT_NE(run("run " + config + " --out " + out.string() + " --set run.steps=100", &text), 0);
  EXPECT_NE(text.find("--force"), std::string::npos) << text;
  fs::remove_all(out);
}

TEST(Cli, BadConfigExitsNonZeroNamingTheKeyAndWritesNothing) {
  const fs::path out = enskog::testing::scratch_root() / "enskog_cli_bad";
  fs::remove_all(out);
  const std::string config = std::string(ENSKOG_SOURCE_DIR) + "/examples/quick_elastic.toml";
  std::string text;
  EXPECT_EQ(run("run " + config + " --out " + out.string() + " --set contact.restitution=1.5", &text), 2);
  EXPECT_NE(text.find("contact.restitution"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(run("run /nonexistent.toml --out " + out.string(), &text), 0);
  EXPECT_NE(text.find("does not exist"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

TEST(Cli, TheoryTabulatesTheReferenceG0) {
  const fs::path out = enskog::testing::scratch_root() / "enskog_cli_theory.csv";
  ASSERT_EQ(run("theory g0 --closure carnahan_starling --phi 0.05:0.5:0.05 --out " + out.string()), 0);
  const enskog::testing::ReferenceTable reference("g0_contact.csv");
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "phi,g0,dg0_dphi");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string phi;
    std::string g0;
    std::getline(s, phi, ',');
    std::getline(s, g0, ',');
    EXPECT_NEAR(std::stod(g0), reference.lookup("phi", std::stod(phi), "g_CS"), 1e-6) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 10U);
  fs::remove(out);
}

// Reads a CSV written by `enskog theory`: header, then rows of numbers.
std::vector<std::vector<double>> read_theory_csv(const fs::path& file, std::string* header) {
  std::ifstream in(file);
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::stringstream s(line);
    rows.emplace_back();
    for (std::string cell; std::getline(s, cell, ',');) rows.back().push_back(std::stod(cell));
  }
  return rows;
}

// The dissipation rate in the units of reference/haff.csv (d = m = T = 1, Hansen-Goos
// g0): divided by 3 n / 2 it is Haff's initial cooling rate 2 / t0.
TEST(Cli, TheoryTabulatesTheDissipationRateAsHaffsCooling) {
  const fs::path out = enskog::testing::scratch_root() / "enskog_cli_dissipation.csv";
  const enskog::testing::ReferenceTable haff("haff.csv");
  const double pi = 3.14159265358979323846;
  ASSERT_EQ(run("theory dissipation --closure hansen_goos --phi 0.1:0.4:0.1 --e 0.9 --diameter 1 --mass 1 --out " +
                out.string()),
            0);
  std::string header;
  const auto rows = read_theory_csv(out, &header);
  EXPECT_EQ(header, "phi,e,g0,collision_frequency,dissipation_rate");
  ASSERT_EQ(rows.size(), 4U);  // the table's phi = 0.1 ... 0.4
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 5U);
    const double n = 6.0 * r[0] / pi;
    double t0 = 0.0;
    for (std::size_t k = 0; k < haff.column("phi").size(); ++k) {
      if (std::abs(haff.column("phi")[k] - r[0]) < 1e-9 && std::abs(haff.column("e")[k] - 0.9) < 1e-9) {
        t0 = haff.column("t0")[k];
      }
    }
    ASSERT_GT(t0, 0.0) << r[0];
    EXPECT_NEAR(r[3], haff.lookup("phi", r[0], "omega0"), 1e-5 * r[3]);
    EXPECT_NEAR(r[4] / (1.5 * n), 2.0 / t0, 1e-5 * 2.0 / t0) << r[0];
  }
  fs::remove(out);
}

TEST(Cli, TheoryTabulatesTheTransportCoefficients) {
  const fs::path out = enskog::testing::scratch_root() / "enskog_cli_transport.csv";
  const enskog::testing::ReferenceTable reference("enskog_transport.csv");
  const double pi = 3.14159265358979323846;
  // Viscosity in the paper's default units (d = 2, m = 4 pi / 3, T = 1).
  ASSERT_EQ(run("theory viscosity --closure hansen_goos --phi 0.05:0.45:0.05 --e 0.9 --out " + out.string()), 0);
  std::string header;
  auto rows = read_theory_csv(out, &header);
  EXPECT_EQ(header, "phi,e,g0,mu0,mu1_eq5,mu2_eq9,eta_over_eta0_enskog,eta_over_eta0_garzo_dufty");
  ASSERT_EQ(rows.size(), 9U);
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 8U);
    EXPECT_EQ(r[1], 0.9);
    // eq 1: mu0 = 5/(16 d^2) sqrt(m T / pi) with m = 4 pi / 3: 5/64 sqrt(4/3).
    EXPECT_NEAR(r[3], 5.0 / 64.0 * std::sqrt(4.0 / 3.0), 1e-9);
    // eq 5 from the g0 and mu0 columns (y1 = 4 phi g0); eq 9 with y2 = 3.8 phi g0.
    const double y1 = 4.0 * r[0] * r[2];
    const double y2 = 3.8 * r[0] * r[2];
    EXPECT_NEAR(r[4], 4.0 * r[0] * r[3] * (1.0 / y1 + 0.8 + 0.7614 * y1), 1e-8 * r[4]);
    EXPECT_NEAR(r[5], 4.0640 * r[0] * r[3] * (1.0 / y2 + 0.8 + 0.761 * y2), 1e-8 * r[5]);
    const double eta = reference.lookup("phi", r[0], "eta_over_eta0");
    EXPECT_NEAR(r[6], eta, 1e-6 * eta) << r[0];
    // Garzo-Dufty at e = 0.9 (the g0 column is Hansen-Goos here, the table's is Carnahan-
    // Starling): below Enskog's at phi >= 0.2, where the inelastic kinetic part shrinks.
    if (r[0] >= 0.2 - 1e-9) EXPECT_LT(r[7], r[6]) << r[0];
  }
  // The steady temperature of an undriven sheared gas: four times higher at twice the rate.
  ASSERT_EQ(run("theory shear_temperature --phi 0.3 --e 0.9 --shear-rate 0.05 --out " + out.string()), 0);
  rows = read_theory_csv(out, &header);
  EXPECT_EQ(header, "phi,e,shear_rate,g0,temperature_lun1984,temperature_garzo_dufty1999");
  ASSERT_EQ(rows.size(), 1U);
  const auto slow = rows[0];
  ASSERT_EQ(run("theory shear_temperature --phi 0.3 --e 0.9 --shear-rate 0.1 --out " + out.string()), 0);
  rows = read_theory_csv(out, &header);
  EXPECT_NEAR(rows[0][4], 4.0 * slow[4], 1e-8 * rows[0][4]);
  EXPECT_NEAR(rows[0][5], 4.0 * slow[5], 1e-8 * rows[0][5]);
  EXPECT_NE(run("theory shear_temperature --phi 0.3 --e 1 --shear-rate 0.05 --out " + out.string()), 0);
  // Conductivity with every unit option set.
  ASSERT_EQ(run("theory conductivity --closure hansen_goos --phi 0.05:0.45:0.05 --temperature 2 --diameter 1 "
                "--mass 1 --out " +
                out.string()),
            0);
  rows = read_theory_csv(out, &header);
  EXPECT_EQ(header, "phi,e,g0,lambda0,lambda1_eq6,lambda2_eq10,lambda_over_lambda0_enskog");
  ASSERT_EQ(rows.size(), 9U);
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 7U);
    EXPECT_NEAR(r[3], 75.0 / 64.0 * std::sqrt(2.0 / pi), 1e-9);  // eq 1 at d = m = 1, T = 2
    const double y = 4.0 * r[0] * r[2];                          // e = 1 (default): y2 = y1
    EXPECT_NEAR(r[4], 4.0 * r[0] * r[3] * (1.0 / y + 1.2 + 0.7574 * y), 1e-8 * r[4]);
    EXPECT_NEAR(r[5], 4.1005 * r[0] * r[3] * (1.0 / y + 1.2 + 0.748 * y), 1e-8 * r[5]);
    const double lambda = reference.lookup("phi", r[0], "lambda_over_lambda0");
    EXPECT_NEAR(r[6], lambda, 1e-6 * lambda) << r[0];
  }
  fs::remove(out);
  std::string text;
  EXPECT_EQ(run("theory viscosity --phi 0.3 --temperature 0", &text), 2);
  EXPECT_NE(text.find("--temperature"), std::string::npos) << text;
  EXPECT_EQ(run("theory conductivity --phi 0.3 --mass=-1", &text), 2);
  EXPECT_NE(text.find("--mass"), std::string::npos) << text;
}

TEST(Cli, TheoryRefusesAnUnknownClosureAndABadRange) {
  std::string text;
  EXPECT_EQ(run("theory g0 --closure percus_yevick --phi 0.3", &text), 2);
  EXPECT_NE(text.find("closure"), std::string::npos) << text;
  EXPECT_EQ(run("theory y --phi 0.5:0.1:0.1", &text), 2);
  EXPECT_NE(text.find("--phi"), std::string::npos) << text;
}

}  // namespace

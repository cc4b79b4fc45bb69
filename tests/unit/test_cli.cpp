// The enskog executable end to end: a short run writes the documented outputs; a bad
// config exits non-zero, names the key and writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../test_support.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, std::string* output = nullptr) {
  // One log per process: ctest runs the tests of this file in parallel.
  const fs::path log = fs::temp_directory_path() / ("enskog_cli_test_" + std::to_string(::getpid()) + ".log");
  const int status = std::system((std::string(ENSKOG_BINARY) + " " + args + " > " + log.string() + " 2>&1").c_str());
  if (output != nullptr) {
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    *output = s.str();
  }
  return WEXITSTATUS(status);
}

TEST(Cli, ShortRunWritesTheDocumentedOutputs) {
  const fs::path out = fs::temp_directory_path() / "enskog_cli_run";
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
  const fs::path out = fs::temp_directory_path() / "enskog_cli_bad";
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
  const fs::path out = fs::temp_directory_path() / ("enskog_cli_theory_" + std::to_string(::getpid()) + ".csv");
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

TEST(Cli, TheoryRefusesAnUnknownClosureAndABadRange) {
  std::string text;
  EXPECT_EQ(run("theory g0 --closure percus_yevick --phi 0.3", &text), 2);
  EXPECT_NE(text.find("closure"), std::string::npos) << text;
  EXPECT_EQ(run("theory y --phi 0.5:0.1:0.1", &text), 2);
  EXPECT_NE(text.find("--phi"), std::string::npos) << text;
}

}  // namespace

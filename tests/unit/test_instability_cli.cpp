// Runs that go wrong stop with a message naming the likely cause and the remedy, exit
// non-zero, and keep what they wrote so far (config.toml, the timeseries up to the
// failure).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../test_support.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) { return enskog::testing::read_text(p.string()); }

struct Outcome {
  int status;
  std::string output;
};

Outcome run(const std::string& name, const std::string& config) {
  const fs::path dir = enskog::testing::scratch_root() / ("enskog_instability_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "c.toml") << config;
  Outcome o{};
  o.status = enskog::testing::run_enskog(
      "run " + (dir / "c.toml").string() + " --quiet --out " + (dir / "out").string(), dir / "log.txt", &o.output);
  return o;
}

std::size_t rows(const fs::path& file) {
  const std::string text = read(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Instability, TemperatureExplosionNamesTheAmplitudeAndKeepsTheOutput) {
  const auto o = run("explosion", R"(
[system]
n_particles = 108
phi = 0.2
[contact]
restitution = 0.9
[drive]
kind = "random_acceleration"
amplitude = 3.0e4
[run]
equilibration_steps = 0
steps = 20000
sample_every = 100
)");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("run unstable"), std::string::npos) << o.output;
  EXPECT_TRUE(o.output.find("drive.amplitude too large") != std::string::npos ||
              o.output.find("contact.stiffness too low") != std::string::npos)
      << o.output;
  const fs::path out = enskog::testing::scratch_root() / "enskog_instability_explosion" / "out";
  EXPECT_TRUE(fs::exists(out / "config.toml"));
  EXPECT_GE(rows(out / "timeseries.csv"), 2U);  // header and the samples before the failure
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(Instability, OverlapAboveTheLimitNamesTheStiffness) {
  const auto o = run("overlap", R"(
[system]
n_particles = 108
phi = 0.5
[contact]
stiffness = 700.0
[run]
equilibration_steps = 0
steps = 20000
sample_every = 100
)");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("exceeds run.max_overlap = 0.05 d"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("contact.stiffness too low"), std::string::npos) << o.output;
  EXPECT_GE(rows(enskog::testing::scratch_root() / "enskog_instability_overlap" / "out" / "timeseries.csv"), 2U);
}

TEST(Instability, InelasticCollapseOfHardSpheresNamesTheRemedy) {
  const auto o = run("collapse", R"(
[system]
model = "hard"
n_particles = 500
phi = 0.3
[contact]
restitution = 0.1
[drive]
kind = "none"
[run]
equilibration_time = 0.0
time = 50.0
sample_interval = 0.5
)");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("inelastic collapse"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("contact.elastic_below"), std::string::npos) << o.output;
}

}  // namespace

// Inelastic collapse of hard spheres (e = 0.1, free cooling) is reported as an error that
// names it and the remedy, instead of a hang; with contact.elastic_below the same run
// goes through.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/error.hpp"

namespace enskog {
namespace {

RunConfig collapsing(const std::vector<std::string>& extra) {
  return parse_run_config(toml::parse(R"(
    [system]
    model = "hard"
    n_particles = 500
    phi = 0.3
    [contact]
    restitution = 0.1
    [drive]
    kind = "none"
    [run]
    equilibration_time = 0
    time = 50
    sample_interval = 1
    [measure]
    rdf_every = 0
  )"),
                          extra);
}

RunOptions temporary_output(const std::string& name) {
  RunOptions o;
  o.out_dir = enskog::testing::scratch_root() / ("enskog_collapse_" + name);
  o.force = true;
  return o;
}

TEST(HardCollapse, IsReportedWithTheRemedy) {
  const RunOptions o = temporary_output("reported");
  try {
    (void)run_simulation(collapsing({}), o);
    FAIL() << "e = 0.1 free cooling must collapse";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("inelastic collapse"), std::string::npos) << message;
    EXPECT_NE(message.find("contact.elastic_below"), std::string::npos) << message;
  }
  std::filesystem::remove_all(o.out_dir);
}

TEST(HardCollapse, ElasticBelowAThresholdPreventsIt) {
  const RunOptions o = temporary_output("prevented");
  const auto summary = run_simulation(collapsing({"contact.elastic_below=1e-3"}), o);
  EXPECT_GT(summary["collision_statistics"]["collisions"].get<double>(), 1000.0);
  EXPECT_LT(summary["T"]["mean"].get<double>(), 0.5);  // it did cool
  std::filesystem::remove_all(o.out_dir);
}

}  // namespace
}  // namespace enskog

// Config validation: good configs resolve with their defaults; every bad one is
// rejected with a message that names the offending key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../test_support.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/units.hpp"

namespace enskog {
namespace {

toml::table parse(const std::string& text) { return toml::parse(text); }

TEST(RunConfig, DefaultsAndOverrides) {
  const RunConfig c = parse_run_config(
      parse("[system]\nphi = 0.2\n"),
      {"contact.restitution=0.9", "drive.kind=none", "run.steps=1e4", "measure.histogram_times=[0, 1.5]"});
  EXPECT_DOUBLE_EQ(c.system.phi, 0.2);
  EXPECT_EQ(c.system.n_particles, 500);
  EXPECT_DOUBLE_EQ(c.contact.restitution, 0.9);
  EXPECT_EQ(c.drive.kind, "none");
  EXPECT_EQ(c.run.steps, 10000);
  ASSERT_EQ(c.measure.histogram_times.size(), 2U);
  // The resolved table reads back to the same settings.
  const RunConfig again = parse_run_config(c.to_toml());
  EXPECT_EQ(again.drive.kind, "none");
  EXPECT_DOUBLE_EQ(again.contact.restitution, 0.9);
  EXPECT_EQ(again.run.steps, 10000);
}

struct BadCase {
  const char* name;
  const char* toml;
  std::vector<std::string> overrides;
  const char* must_mention;
};

class BadConfig : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadConfig, IsRejectedNamingTheKey) {
  const auto& c = GetParam();
  try {
    parse_run_config(parse(c.toml), c.overrides);
    FAIL() << c.name << ": accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(c.must_mention), std::string::npos) << c.name << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadConfig,
    ::testing::Values(
        BadCase{"unknown_key", "[system]\nphii = 0.3\n", {}, "system.phii"},
        BadCase{"unknown_section", "[sytem]\nphi = 0.3\n", {}, "[sytem]"},
        BadCase{"phi_zero", "[system]\nphi = 0.0\n", {}, "system.phi"},
        BadCase{"phi_negative", "[system]\nphi = -0.1\n", {}, "system.phi"},
        BadCase{"phi_above_close_packing", "[system]\nphi = 0.75\n", {}, "system.phi"},
        BadCase{"phi_nan", "[system]\nphi = nan\n", {}, "system.phi"},
        BadCase{"phi_string", "[system]\nphi = \"dense\"\n", {}, "system.phi"},
        BadCase{"random_too_dense", "[system]\nphi = 0.65\ninit = \"random\"\n", {}, "system.phi"},
        BadCase{"unknown_init", "[system]\ninit = \"bcc\"\n", {}, "system.init"},
        BadCase{"fcc_count", "[system]\nn_particles = 501\n", {}, "system.n_particles"},
        BadCase{"n_float", "[system]\nn_particles = 500.5\n", {}, "system.n_particles"},
        BadCase{"n_too_large", "[system]\nn_particles = 10000000000\ninit = \"random\"\n", {}, "system.n_particles"},
        BadCase{"n_too_small_for_box", "[system]\nn_particles = 4\n", {}, "system.n_particles"},
        BadCase{"e_above_one", "[contact]\nrestitution = 1.5\n", {}, "contact.restitution"},
        BadCase{"e_zero", "[contact]\nrestitution = 0.0\n", {}, "contact.restitution"},
        BadCase{"k_zero", "[contact]\nstiffness = 0\n", {}, "contact.stiffness"},
        BadCase{"k_negative", "[contact]\nstiffness = -7e4\n", {}, "contact.stiffness"},
        BadCase{"hamaker_negative", "[contact]\nhamaker = -1e-12\n", {}, "contact.hamaker"},
        BadCase{"z0_zero", "[contact]\nz0 = 0\n", {}, "contact.z0"},
        BadCase{"range_below_z0", "[contact]\ncohesion_range = 1e-6\n", {}, "contact.cohesion_range"},
        BadCase{"clamp_not_bool", "[contact]\nclamp_tensile = 1\n", {}, "contact.clamp_tensile"},
        BadCase{"unknown_driver", "[drive]\nkind = \"thermostat\"\n", {}, "drive.kind"},
        BadCase{"temperature_zero", "[drive]\ntemperature = 0\n", {}, "drive.temperature"},
        BadCase{"amplitude_with_rescale", "[drive]\namplitude = 3.0\n", {}, "drive.amplitude"},
        BadCase{"random_acceleration_elastic", "[drive]\nkind = \"random_acceleration\"\n", {}, "drive.kind"},
        BadCase{"dt_too_large", "[run]\ndt = 1e-3\n", {}, "run.dt"},
        BadCase{"dt_too_large_for_k", "[contact]\nstiffness = 7e6\n", {}, "run.dt"},
        BadCase{"dt_negative", "[run]\ndt = -1e-4\n", {}, "run.dt"},
        BadCase{"steps_zero", "[run]\nsteps = 0\n", {}, "run.steps"},
        BadCase{"sample_every_zero", "[run]\nsample_every = 0\n", {}, "run.sample_every"},
        BadCase{"seed_negative", "[run]\nseed = -1\n", {}, "run.seed"},
        BadCase{"threads_zero", "[run]\nthreads = 0\n", {}, "run.threads"},
        BadCase{"skin_zero", "[run]\nskin = 0\n", {}, "run.skin"},
        BadCase{"histogram_time_negative", "[measure]\nhistogram_times = [-1.0]\n", {}, "measure.histogram_times"},
        BadCase{"section_not_table", "system = 3\n", {}, "system"},
        BadCase{"override_unknown", "", {"run.step=10"}, "run.step"},
        BadCase{"override_malformed", "", {"phi=0.3"}, "--set"},
        BadCase{"override_bad_value", "", {"system.phi=abc"}, "system.phi"},
        // The hard model: run length in simulated time, no soft-sphere contact or step keys.
        BadCase{"unknown_model", "[system]\nmodel = \"lennard_jones\"\n", {}, "system.model"},
        BadCase{"model_not_string", "[system]\nmodel = 1\n", {}, "system.model"},
        BadCase{
            "hard_with_stiffness", "[system]\nmodel = \"hard\"\n[contact]\nstiffness = 7e4\n", {}, "contact.stiffness"},
        BadCase{"hard_with_dt", "[system]\nmodel = \"hard\"\n[run]\ndt = 1e-4\n", {}, "run.dt"},
        BadCase{"hard_with_steps", "[system]\nmodel = \"hard\"\n[run]\nsteps = 1000\n", {}, "run.steps"},
        BadCase{"hard_with_threads", "[system]\nmodel = \"hard\"\n", {"run.threads=2"}, "run.threads"},
        BadCase{"soft_with_elastic_below", "[contact]\nelastic_below = 0.01\n", {}, "contact.elastic_below"},
        BadCase{
            "soft_with_drive_interval", "[system]\nmodel = \"soft\"\n[drive]\ninterval = 0.1\n", {}, "drive.interval"},
        BadCase{"hard_time_zero", "[system]\nmodel = \"hard\"\n[run]\ntime = 0.0\n", {}, "run.time"},
        BadCase{"hard_time_negative", "[system]\nmodel = \"hard\"\n[run]\ntime = -5.0\n", {}, "run.time"},
        BadCase{"hard_equilibration_negative",
                "[system]\nmodel = \"hard\"\n[run]\nequilibration_time = -1.0\n",
                {},
                "run.equilibration_time"},
        BadCase{"hard_sample_interval_above_time",
                "[system]\nmodel = \"hard\"\n[run]\ntime = 1.0\nsample_interval = 2.0\n",
                {},
                "run.sample_interval"},
        BadCase{"hard_sample_interval_zero",
                "[system]\nmodel = \"hard\"\n[run]\nsample_interval = 0.0\n",
                {},
                "run.sample_interval"},
        BadCase{
            "hard_drive_interval_zero", "[system]\nmodel = \"hard\"\n[drive]\ninterval = 0.0\n", {}, "drive.interval"},
        BadCase{"hard_drive_interval_negative",
                "[system]\nmodel = \"hard\"\n[drive]\ninterval = -0.1\n",
                {},
                "drive.interval"},
        BadCase{"hard_elastic_below_negative",
                "[system]\nmodel = \"hard\"\n[contact]\nelastic_below = -0.01\n",
                {},
                "contact.elastic_below"},
        BadCase{"hard_skin_above_2d", "[system]\nmodel = \"hard\"\n[run]\nskin = 4.5\n", {}, "run.skin"},
        BadCase{"soft_time_and_steps", "[run]\ntime = 2.0\nsteps = 20000\n", {}, "run.steps"},
        BadCase{"soft_sample_interval_and_every",
                "[run]\nsample_interval = 0.01\nsample_every = 100\n",
                {},
                "run.sample_every"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RunConfig, SoftModelConvertsTimesToSteps) {
  const RunConfig c =
      parse_run_config(parse("[run]\ndt = 5e-5\nequilibration_time = 0.5\ntime = 2.0\nsample_interval = 0.01\n"));
  EXPECT_FALSE(c.hard());
  EXPECT_EQ(c.run.equilibration_steps, 10000);
  EXPECT_EQ(c.run.steps, 40000);
  EXPECT_EQ(c.run.sample_every, 200);
  // The times are resolved from the step counts, so both kinds agree.
  EXPECT_DOUBLE_EQ(c.run.time, 40000 * 5e-5);
  EXPECT_DOUBLE_EQ(c.run.sample_interval, 200 * 5e-5);
  EXPECT_DOUBLE_EQ(c.run.skin, soft_default_skin(c.system.phi));
  // The resolved table holds the steps and reads back to the same run.
  const RunConfig again = parse_run_config(c.to_toml());
  EXPECT_EQ(again.run.steps, 40000);
  EXPECT_EQ(again.run.sample_every, 200);
  EXPECT_EQ(again.run.equilibration_steps, 10000);
}

// The soft skin left out follows phi: thick in a dilute gas, thin in a dense one, within
// its bounds; one given is kept.
TEST(RunConfig, SoftSkinLeftOutFollowsThePackingFraction) {
  const double d = units::diameter;
  EXPECT_DOUBLE_EQ(soft_default_skin(0.3), 0.05 * d);
  EXPECT_DOUBLE_EQ(soft_default_skin(0.2), 0.075 * d);
  EXPECT_DOUBLE_EQ(soft_default_skin(0.01), 0.15 * d);
  EXPECT_DOUBLE_EQ(soft_default_skin(0.54), 0.035 * d);
  for (double phi = 0.02; phi < 0.6; phi += 0.02) EXPECT_GE(soft_default_skin(phi), soft_default_skin(phi + 0.02));
  const RunConfig dense = parse_run_config(parse("[system]\nphi = 0.54\n"));
  const RunConfig dilute = parse_run_config(parse("[system]\nphi = 0.1\n"));
  EXPECT_DOUBLE_EQ(dense.run.skin, soft_default_skin(0.54));
  EXPECT_DOUBLE_EQ(dilute.run.skin, soft_default_skin(0.1));
  EXPECT_DOUBLE_EQ(parse_run_config(parse("[system]\nphi = 0.1\n[run]\nskin = 0.12\n")).run.skin, 0.12);
}

TEST(RunConfig, HardModelKeepsTimesAndItsOwnDefaults) {
  const RunConfig c =
      parse_run_config(parse("[system]\nmodel = \"hard\"\n[contact]\nrestitution = 0.9\nelastic_below = 1e-3\n"
                             "[drive]\ninterval = 0.5\n[run]\ntime = 30.0\nsample_interval = 0.25\n"));
  EXPECT_TRUE(c.hard());
  EXPECT_DOUBLE_EQ(c.run.time, 30.0);
  EXPECT_DOUBLE_EQ(c.run.sample_interval, 0.25);
  EXPECT_DOUBLE_EQ(c.drive.interval, 0.5);
  EXPECT_DOUBLE_EQ(c.contact.elastic_below, 1e-3);
  EXPECT_DOUBLE_EQ(c.run.skin, hard_default_skin(c.system.phi));
  EXPECT_DOUBLE_EQ(hard_default_skin(0.3), 2.0);
  EXPECT_DOUBLE_EQ(hard_default_skin(0.45), 1.4);
  const toml::table resolved = c.to_toml();
  EXPECT_FALSE(resolved.at_path("run.steps"));  // the soft keys stay out of a hard config
  EXPECT_FALSE(resolved.at_path("contact.stiffness"));
  const RunConfig again = parse_run_config(resolved);
  EXPECT_TRUE(again.hard());
  EXPECT_DOUBLE_EQ(again.run.time, 30.0);
  EXPECT_DOUBLE_EQ(again.contact.elastic_below, 1e-3);
}

TEST(RunConfig, MissingFileAndDirectoryAreErrors) {
  EXPECT_THROW(load_run_config("/nonexistent/config.toml"), Error);
  EXPECT_THROW(load_run_config(enskog::testing::scratch_root()), Error);
  const auto bad = enskog::testing::scratch_root() / "enskog_bad_syntax.toml";
  std::ofstream(bad) << "[system\nphi = 0.3\n";
  try {
    load_run_config(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
  }
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace enskog

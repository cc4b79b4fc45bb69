// The per-particle kernels built for the build's instruction set and for AVX-512 on
// 256- and 512-bit vectors (core/vector_kernels.hpp) give the same bits: a soft-sphere
// run with a tuned random acceleration, whose amplitude follows the kicks' sums and the
// drift's energy account, ends in the same state with each. ENSKOG_SIMD's values are
// checked where they enter.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/vector_kernels.hpp"
#include "enskog/drive/random_acceleration_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

// The state after a tuned random-acceleration run on the given kernels. 501 particles
// in three threads' chunks leave rounds of eight unfilled, so the drift's tails run too.
struct RunEnd {
  ParticleArray x, vx, vz;
  double amplitude = 0.0;
};

RunEnd tuned_run(VectorKernels kernels, int threads) {
  set_vector_kernels(kernels);
  System s = make_positions("random", 501, 0.25, 2.0, 3);
  assign_maxwell_velocities(s, 1.0, 3);
  ContactSettings contact;
  contact.restitution = 0.8;
  RandomAccelerationSettings settings;
  settings.seed = 11;
  settings.tune_window = 50;
  settings.initial_amplitude = 5.0;
  RandomAccelerationDriver driver(settings);
  SoftEngineSettings engine_settings;
  engine_settings.threads = threads;
  SoftSphereEngine engine(s, make_contact_law(contact, s.mass, s.diameter), engine_settings, driver);
  engine.advance(1500);
  return {s.particles.x, s.particles.vx, s.particles.vz, driver.describe()["amplitude"].get<double>()};
}

TEST(VectorKernels, EveryBuildGivesTheSameBits) {
  if (!avx512_kernels_available())
    GTEST_SKIP() << "no AVX-512 build of the kernels on this CPU or build: one build runs";
  const VectorKernels before = vector_kernels();
  for (const int threads : {1, 3}) {
    const RunEnd baseline = tuned_run(VectorKernels::baseline, threads);
    EXPECT_NE(baseline.amplitude, 5.0) << "the amplitude was tuned";
    for (const VectorKernels kernels : {VectorKernels::avx512_256, VectorKernels::avx512}) {
      const RunEnd other = tuned_run(kernels, threads);
      EXPECT_EQ(baseline.amplitude, other.amplitude) << name(kernels) << " " << threads;
      EXPECT_EQ(baseline.x, other.x) << name(kernels) << " " << threads;
      EXPECT_EQ(baseline.vx, other.vx) << name(kernels) << " " << threads;
      EXPECT_EQ(baseline.vz, other.vz) << name(kernels) << " " << threads;
    }
  }
  set_vector_kernels(before);
}

TEST(VectorKernels, SettingIsCheckedWhereItEnters) {
  EXPECT_EQ(vector_kernels_from("baseline"), VectorKernels::baseline);
  const VectorKernels automatic = vector_kernels_from("auto");
  EXPECT_EQ(vector_kernels_from(""), automatic);
  EXPECT_EQ(automatic != VectorKernels::baseline, avx512_kernels_available());
  for (const VectorKernels kernels : {VectorKernels::avx512_256, VectorKernels::avx512}) {
    if (avx512_kernels_available()) {
      EXPECT_EQ(vector_kernels_from(name(kernels)), kernels);
    } else {
      EXPECT_THROW(vector_kernels_from(name(kernels)), Error);
      EXPECT_THROW(set_vector_kernels(kernels), Error);
    }
  }
  try {
    vector_kernels_from("sse9");
    FAIL() << "an unknown value was taken";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "ENSKOG_SIMD");
    EXPECT_NE(std::string(e.what()).find("auto, baseline, avx512_256 or avx512"), std::string::npos);
  }
}

// The command line refuses a bad ENSKOG_SIMD before it writes anything, and a run
// reports the kernels it ran.
TEST(VectorKernels, CommandLineReadsTheEnvironment) {
  const auto dir = testing::fresh_test_dir("vector_kernels_cli");
  const std::string run = "run " + std::string(ENSKOG_SOURCE_DIR) +
                          "/examples/quick_elastic.toml --quiet --force --set run.equilibration_steps=0 --set "
                          "run.steps=100 --out '" +
                          (dir / "run").string() + "'";
  std::string output;
  const char* user_setting = std::getenv("ENSKOG_SIMD");
  const bool had_setting = user_setting != nullptr;
  const std::string before = had_setting ? user_setting : "";
  ASSERT_EQ(setenv("ENSKOG_SIMD", "sse9", 1), 0);
  const int refused = testing::run_enskog(run, &output);
  const bool wrote = std::filesystem::exists(dir / "run");
  ASSERT_EQ(setenv("ENSKOG_SIMD", "baseline", 1), 0);
  const int ran = testing::run_enskog(run);
  if (had_setting) {
    setenv("ENSKOG_SIMD", before.c_str(), 1);
  } else {
    unsetenv("ENSKOG_SIMD");
  }
  EXPECT_EQ(refused, 2);
  EXPECT_FALSE(wrote);
  EXPECT_NE(output.find("ENSKOG_SIMD"), std::string::npos) << output;
  ASSERT_EQ(ran, 0);
  std::ifstream summary(dir / "run" / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(summary)["performance"]["vector_kernels"], "baseline");
}

}  // namespace
}  // namespace enskog

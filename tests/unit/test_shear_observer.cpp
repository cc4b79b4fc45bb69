// The shear observer's homogeneity checks on built samples: a gas spread evenly with the
// imposed streaming profile passes and gets a viscosity; the same gas with a dense lower
// half, or streaming at half the imposed rate, fails the density or the velocity check
// and is quoted no viscosity.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "../test_support.hpp"
#include "enskog/core/rng.hpp"
#include "enskog/measure/shear_observer.hpp"
#include "enskog/theory/radial_distribution.hpp"
#include "enskog/theory/simple_shear.hpp"

namespace enskog {
namespace {

// n particles: a fraction `lower` of them in y < L/2, streaming at `slope` times G.
System gas(double lower, double slope, std::uint64_t seed) {
  System s;
  const std::size_t n = 2000;
  s.particles.resize(n);
  s.box = Box(40.0);  // phi = 0.13
  s.box.set_shear_rate(0.05);
  auto rng = make_rng(seed, RngStream::positions);
  for (std::size_t i = 0; i < n; ++i) {
    const bool low = static_cast<double>(i) < lower * static_cast<double>(n);
    const double y = (low ? 0.0 : 20.0) + 20.0 * uniform01(rng);
    s.particles.set_position(i, {40.0 * uniform01(rng), y, 40.0 * uniform01(rng)});
    const double noise = 0.05 * (uniform01(rng) - 0.5);
    s.particles.set_velocity(i, {slope * s.box.streaming_velocity(y) + noise, noise, -noise});
  }
  return s;
}

nlohmann::json observe(double lower, double slope, int samples = 64, double restitution = 1.0, bool undriven = false) {
  ShearObserver observer(restitution, undriven);
  PairSums pairs;
  pairs.stress_contact.xy = -0.01 * 40.0 * 40.0 * 40.0;  // P_xy = -0.01 from the contacts
  for (int k = 0; k < samples; ++k) {
    const System s = gas(lower, slope, static_cast<std::uint64_t>(k + 1));
    Sample sample;
    sample.measuring = true;
    sample.time = 0.01 * k;
    sample.system = &s;
    sample.pairs = &pairs;
    sample.temperature = temperature(s);
    observer.observe(sample);
  }
  const auto dir = testing::fresh_test_dir("shear_observer");
  nlohmann::json summary;
  observer.finish(dir, summary);
  EXPECT_EQ(std::filesystem::exists(dir / "shear_profile.csv"), summary.contains("shear"));
  std::filesystem::remove_all(dir);
  return summary;
}

TEST(ShearObserver, AnEvenGasWithTheImposedProfileIsHomogeneous) {
  const auto s = observe(0.5, 1.0);
  EXPECT_TRUE(s["shear"]["homogeneous"].get<bool>()) << s["shear"].dump();
  EXPECT_NEAR(s["shear"]["velocity_profile_slope"].get<double>(), 0.05, 0.005);
  ASSERT_TRUE(s["viscosity"].contains("mean"));
  // -<P_xy> / G = 0.01 / 0.05, the kinetic part of these velocities 1e-3 of it.
  EXPECT_NEAR(s["viscosity"]["mean"].get<double>(), 0.2, 0.002);
}

TEST(ShearObserver, ADenseHalfOrASlowProfileIsNotAndGetsNoViscosity) {
  for (const auto& [lower, slope] : {std::pair{0.65, 1.0}, std::pair{0.5, 0.5}}) {
    const auto s = observe(lower, slope);
    EXPECT_FALSE(s["shear"]["homogeneous"].get<bool>()) << lower << " " << slope;
    EXPECT_FALSE(s["shear"]["failed_checks"].empty());
    EXPECT_FALSE(s["viscosity"].contains("mean"));
    EXPECT_TRUE(s["viscosity"].contains("error"));
  }
}

TEST(ShearObserver, TooFewSamplesSaySoInsteadOfAViscosity) {
  const auto s = observe(0.5, 1.0, 10);
  EXPECT_FALSE(s.contains("shear"));
  ASSERT_TRUE(s.contains("viscosity"));
  EXPECT_FALSE(s["viscosity"].contains("mean"));
  EXPECT_NE(s["viscosity"]["error"].get<std::string>().find("10 measured samples"), std::string::npos);
}

TEST(ShearObserver, AnUndrivenInelasticGasGetsTheSteadyTemperatureOfTheTheory) {
  const auto undriven = observe(0.5, 1.0, 64, 0.9, true);
  ASSERT_TRUE(undriven["shear"].contains("temperature_theory"));
  const auto& t = undriven["shear"]["temperature_theory"];
  // The theories at this gas's state: the observer passes them phi, g0, e, G, d and m.
  const System s = gas(0.5, 1.0, 1);
  const double phi = static_cast<double>(s.particles.size()) * std::numbers::pi / 6.0 * std::pow(s.diameter, 3) /
                     std::pow(s.box.length(), 3);
  const double g0 = theory::carnahan_starling_g0(phi);
  EXPECT_NEAR(t["lun1984"].get<double>(), theory::steady_shear_temperature_lun(phi, g0, 0.9, 0.05, s.diameter, s.mass),
              1e-12 * t["lun1984"].get<double>());
  EXPECT_NEAR(t["garzo_dufty1999"].get<double>(),
              theory::steady_shear_temperature_garzo_dufty(phi, g0, 0.9, 0.05, s.diameter, s.mass),
              1e-12 * t["garzo_dufty1999"].get<double>());
  EXPECT_GT(t["lun1984"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(t["measured"].get<double>(), undriven["viscosity"]["temperature"].get<double>());
  // Driven, or elastic: the thermostat sets T, and no steady temperature is predicted.
  EXPECT_FALSE(observe(0.5, 1.0, 64, 0.9, false)["shear"].contains("temperature_theory"));
  EXPECT_FALSE(observe(0.5, 1.0, 64, 1.0, true)["shear"].contains("temperature_theory"));
  // The Garzo-Dufty viscosity sits beside Enskog's; at e = 1 they are one number.
  const auto elastic = observe(0.5, 1.0);
  EXPECT_NEAR(elastic["viscosity"]["garzo_dufty"].get<double>(), elastic["viscosity"]["enskog"].get<double>(),
              1e-12 * elastic["viscosity"]["enskog"].get<double>());
}

}  // namespace
}  // namespace enskog

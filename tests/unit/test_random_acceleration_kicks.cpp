// The random-acceleration kicks (eq 26) dv = a dt R u keep their law: R uniform in
// [-1, 1) and u uniform on the unit sphere, independent, checked by their moments; their
// sum is zero; and the soft engine, which adds them in its next drift pass, moves the
// particles as applying them to synchronised velocities does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/core/quarter_sincos.hpp"
#include "enskog/core/vector_kernels.hpp"
#include "enskog/core/xoshiro_lanes.hpp"
#include "enskog/drive/random_acceleration_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace enskog {
namespace {

// The next word of every lane.
std::vector<std::uint32_t> next_row(XoshiroLanes& lanes) {
  std::vector<std::uint32_t> row(xoshiro_lane_count);
  for (std::size_t k = 0; k < xoshiro_lane_count; ++k) {
    row[k] = xoshiro_next(lanes.s[0][k], lanes.s[1][k], lanes.s[2][k], lanes.s[3][k]);
  }
  return row;
}

// The lanes the kicks are drawn from are xoshiro128++, each drawing the reference
// implementation's sequence: every lane set to the state (1, 2, 3, 4) gives its ten
// first outputs.
TEST(RandomAccelerationKicks, RandomBitsAreSixteenXoshiroLanes) {
  const testing::ReferenceTable reference("xoshiro128plusplus.csv");
  const auto& expected = reference.column("output");
  std::string text;
  for (std::size_t k = 0; k < xoshiro_lane_count; ++k) text += "1 2 3 4\n";
  XoshiroLanes lanes;
  ASSERT_TRUE(set_xoshiro_lanes_state(lanes, text));
  for (std::size_t b = 0; b < expected.size(); ++b) {
    const std::vector<std::uint32_t> row = next_row(lanes);
    for (std::size_t k = 0; k < xoshiro_lane_count; ++k) {
      ASSERT_EQ(row[k], static_cast<std::uint32_t>(expected[b])) << k << " " << b;
    }
  }
  // Seeded lanes differ from one another, the state round-trips through its text, and a
  // damaged text (a lane short, or a state of zeros) is refused.
  XoshiroLanes seeded = make_xoshiro_lanes(7, RngStream::driver);
  const std::vector<std::uint32_t> a = next_row(seeded);
  for (std::size_t k = 1; k < xoshiro_lane_count; ++k) EXPECT_NE(a[k], a[0]);
  XoshiroLanes copy = make_xoshiro_lanes(1, RngStream::driver);
  ASSERT_TRUE(set_xoshiro_lanes_state(copy, xoshiro_lanes_state(seeded)));
  EXPECT_EQ(next_row(seeded), next_row(copy));
  EXPECT_FALSE(set_xoshiro_lanes_state(copy, "1 2 3 4\n"));
  std::string zeros = xoshiro_lanes_state(seeded);
  zeros.replace(0, zeros.find('\n'), "0 0 0 0");
  EXPECT_FALSE(set_xoshiro_lanes_state(copy, zeros));
  EXPECT_NE(rng_lane_stream_id(RngStream::driver, 0), static_cast<std::uint64_t>(RngStream::positions));
}

// A jump of d steps (XoshiroJump) leaves every lane where d steps of its own leave it,
// and jumps compose: a draw in parts starts each part where the rows before it end.
TEST(RandomAccelerationKicks, AJumpOfDStepsIsDStepsOfEveryLane) {
  for (const std::uint64_t d : {0ULL, 1ULL, 2ULL, 31ULL, 32ULL, 127ULL, 128ULL, 3ULL * 1024 + 5}) {
    XoshiroLanes stepped = make_xoshiro_lanes(3, RngStream::driver);
    XoshiroLanes jumped = stepped;
    for (std::uint64_t k = 0; k < d; ++k) next_row(stepped);
    jump_lanes(xoshiro_jump(d), jumped);
    EXPECT_EQ(jumped.s, stepped.s) << d << " steps";
    EXPECT_EQ(next_row(jumped), next_row(stepped)) << d << " steps";
  }
  XoshiroLanes twice = make_xoshiro_lanes(4, RngStream::driver);
  XoshiroLanes once = twice;
  jump_lanes(xoshiro_jump(1000), twice);
  jump_lanes(xoshiro_jump(2345), twice);
  jump_lanes(xoshiro_jump(3345), once);
  EXPECT_EQ(twice.s, once.s);
}

// The engine's threads may draw a tuned driver's next kicks in parts (plan_kick_parts,
// draw_kick_part), in any order, some or all of them: the kicks, their mean and scale,
// the lanes after them and the tuning they feed are those of a draw at once, at any
// size (rows of sixteen, groups of 128 rows, a part's rows beginning on a group), any
// number of parts and every build of the kernels.
TEST(RandomAccelerationKicks, KicksDrawnInPartsAreTheKicksDrawnAtOnce) {
  const VectorKernels before = vector_kernels();
  std::vector<VectorKernels> builds = {VectorKernels::baseline};
  if (avx512_kernels_available()) builds.insert(builds.end(), {VectorKernels::avx512_256, VectorKernels::avx512});
  for (const std::size_t n : {std::size_t{5324}, std::size_t{10976}}) {  // 3 and 6 groups
    System s = make_positions("fcc", n, 0.1, 2.0, 5);
    for (const auto [chunks, build] :
         {std::pair{2, builds.back()}, std::pair{3, builds.front()}, std::pair{4, builds[builds.size() / 2]}}) {
      set_vector_kernels(build);
      RandomAccelerationSettings settings;
      settings.seed = 29;
      settings.tune_window = 2;
      RandomAccelerationDriver at_once(settings), in_parts(settings);
      const std::size_t parts = in_parts.plan_kick_parts(n, chunks);
      ASSERT_GE(parts, 2U) << n << " particles, " << chunks << " chunks";
      ASSERT_LE(parts, static_cast<std::size_t>(chunks));
      const std::string where =
          std::to_string(n) + " particles, " + std::to_string(chunks) + " chunks, " + std::string(name(build));
      for (int step = 0; step < 12; ++step) {
        // Every part ahead, last first; then only the first; then none.
        if (step % 3 == 0) {
          for (std::size_t k = parts; k-- > 0;) in_parts.draw_kick_part(k);
        } else if (step % 3 == 1) {
          in_parts.draw_kick_part(0);
        }
        const double energy = 1.5 * static_cast<double>(n) * (1.0 - 0.01 * step);
        const VelocityKicks a = *at_once.velocity_kicks(s, 1e-3, energy);
        const VelocityKicks b = *in_parts.velocity_kicks(s, 1e-3, energy);
        ASSERT_EQ(a.dvx, b.dvx) << where << ", step " << step;
        ASSERT_EQ(a.dvy, b.dvy) << where << ", step " << step;
        ASSERT_EQ(a.dvz, b.dvz) << where << ", step " << step;
        EXPECT_EQ(a.scale, b.scale) << where << ", step " << step;
        EXPECT_EQ(a.mean_x, b.mean_x) << where << ", step " << step;
        EXPECT_EQ(a.mean_y, b.mean_y) << where << ", step " << step;
        EXPECT_EQ(a.mean_z, b.mean_z) << where << ", step " << step;
        at_once.kicks_applied(s, 0.25 * step);
        in_parts.kicks_applied(s, 0.25 * step);
      }
      EXPECT_NE(at_once.amplitude(), settings.initial_amplitude) << where << ": the tuning moved";
      EXPECT_EQ(at_once.amplitude(), in_parts.amplitude()) << where;
    }
  }
  set_vector_kernels(before);
}

// Particle 16 b + k's kick takes lane k's words 3b (R), 3b + 1 (u_z) and 3b + 2 (the
// azimuth: its top two bits a quarter turn, the next 24 an angle in [-pi/4, pi/4)): its
// z component is u_z R on R's grid, its x and y those of |R| sqrt(1 - u_z^2) in the
// azimuth's direction, signed as R, to a few roundings of a float; the particles that
// fill the last row get no kick, the next step takes the next words, and every build
// of the kernels (core/vector_kernels.hpp) does the same, also past 128 rows, where each
// lane's sums start afresh.
TEST(RandomAccelerationKicks, EachParticleTakesItsLanesWords) {
  const VectorKernels before = vector_kernels();
  std::vector<VectorKernels> builds = {VectorKernels::baseline};
  if (avx512_kernels_available()) builds.insert(builds.end(), {VectorKernels::avx512_256, VectorKernels::avx512});
  for (const std::size_t n : {std::size_t{37}, std::size_t{2100}}) {  // whole rows, then particles: 2, 5; 131, 4
    System s = make_positions("random", n, 0.1, 2.0, 5);
    std::vector<std::int32_t> first_build_dvx;
    double first_build_mean = 0.0;
    for (const VectorKernels build : builds) {
      set_vector_kernels(build);
      RandomAccelerationSettings settings;
      settings.amplitude = 1.0;
      settings.seed = 23;
      RandomAccelerationDriver driver(settings);
      XoshiroLanes lanes = make_xoshiro_lanes(settings.seed, RngStream::driver);
      const std::size_t rows = (n + xoshiro_lane_count - 1) / xoshiro_lane_count;
      for (int step = 0; step < 2; ++step) {
        const VelocityKicks* kicks = driver.velocity_kicks(s, 1.0, 1.0);
        ASSERT_NE(kicks, nullptr);
        ASSERT_GE(kicks->dvz.size(), rows * xoshiro_lane_count);
        for (std::size_t b = 0; b < rows; ++b) {
          const std::vector<std::uint32_t> r_words = next_row(lanes);
          const std::vector<std::uint32_t> z_words = next_row(lanes);
          const std::vector<std::uint32_t> azimuth_words = next_row(lanes);
          for (std::size_t k = 0; k < xoshiro_lane_count; ++k) {
            const std::size_t i = b * xoshiro_lane_count + k;
            const std::string where = std::string(name(build)) + " n " + std::to_string(n) + " step " +
                                      std::to_string(step) + " particle " + std::to_string(i);
            if (i >= n) {
              EXPECT_EQ(kicks->dvx[i], 0) << where;
              EXPECT_EQ(kicks->dvy[i], 0) << where;
              EXPECT_EQ(kicks->dvz[i], 0) << where;
              continue;
            }
            const std::int32_t r = static_cast<std::int32_t>(r_words[k]) >> 8;
            const float uz = static_cast<float>(static_cast<std::int32_t>(z_words[k]) >> 8) * 0x1.0p-23F;
            EXPECT_EQ(kicks->dvz[i], std::lrint(uz * static_cast<float>(r))) << where;
            const std::uint32_t w = azimuth_words[k];
            const double angle =
                static_cast<double>(static_cast<std::int32_t>(w << 2U) >> 8) * 0x1.0p-23 * std::numbers::pi / 4.0 +
                static_cast<double>(w >> 30) * std::numbers::pi / 2.0;
            const double rho = static_cast<double>(r) * std::sqrt(1.0 - static_cast<double>(uz) * uz);
            EXPECT_NEAR(kicks->dvx[i], rho * std::cos(angle), 4.0) << where;
            EXPECT_NEAR(kicks->dvy[i], rho * std::sin(angle), 4.0) << where;
          }
        }
        if (step == 0 && build == builds.front()) {
          first_build_dvx = kicks->dvx;
          first_build_mean = kicks->mean_x;
        } else if (step == 0) {
          EXPECT_EQ(kicks->dvx, first_build_dvx) << name(build) << " n " << n;
          EXPECT_EQ(kicks->mean_x, first_build_mean) << name(build) << " n " << n;
        }
      }
    }
  }
  set_vector_kernels(before);
}

// The azimuth's sine and cosine, from a single-precision polynomial, against libm's in
// double over the quarter turn: within three roundings of a float (6e-8 each).
TEST(RandomAccelerationKicks, QuarterTurnSinCosMatchesLibm) {
  double worst = 0.0;
  for (int k = -100000; k <= 100000; ++k) {
    const float t = static_cast<float>(k) * (std::numbers::pi_v<float> / 4.0F) / 100000.0F;
    const SinCosF sc = quarter_sincos(t);
    const double exact = static_cast<double>(t);
    worst = std::max({worst, std::abs(sc.sin - std::sin(exact)), std::abs(sc.cos - std::cos(exact))});
  }
  EXPECT_LT(worst, 1.8e-7);
}

TEST(RandomAccelerationKicks, MomentsOfUniformRAndUniformDirection) {
  System s = make_positions("fcc", 4000, 0.3, 2.0, 1);
  RandomAccelerationSettings settings;
  settings.amplitude = 1.0;
  settings.seed = 17;
  RandomAccelerationDriver driver(settings);
  // Moments of R u with R uniform in [-1, 1) and u uniform on the sphere:
  // <x^2> = <R^2><u_x^2> = 1/9, <|v|^2> = <R^2> = 1/3, <|v|^4> = 1/5, <|v|> = 1/2,
  // <u_z^2> = 1/3 and <u_z^4> = 1/5 (u_z uniform in [-1, 1]), <x y> = <x z> = 0, and
  // <R u_z^3 |R|^-1 ...> odd moments 0.
  double x2 = 0, y2 = 0, z2 = 0, r2 = 0, r4 = 0, r1 = 0, uz2 = 0, uz4 = 0, xy = 0, xz = 0, z1 = 0, z3 = 0;
  double samples = 0;
  for (int step = 0; step < 250; ++step) {
    const VelocityKicks* kicks = driver.velocity_kicks(s, 1.0, 1.0);
    ASSERT_NE(kicks, nullptr);
    long double sum_x = 0, sum_y = 0, sum_z = 0;  // long: a double sum of 4000 kicks rounds by 1e-12
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double x = kicks->scale * kicks->dvx[i] - kicks->mean_x;
      const double y = kicks->scale * kicks->dvy[i] - kicks->mean_y;
      const double z = kicks->scale * kicks->dvz[i] - kicks->mean_z;
      sum_x += x;
      sum_y += y;
      sum_z += z;
      const double q = x * x + y * y + z * z;
      x2 += x * x;
      y2 += y * y;
      z2 += z * z;
      r2 += q;
      r4 += q * q;
      r1 += std::sqrt(q);
      const double uz = z / std::sqrt(q);
      uz2 += uz * uz;
      uz4 += uz * uz * uz * uz;
      xy += x * y;
      xz += x * z;
      z1 += z;
      z3 += z * z * z;
      samples += 1;
    }
    EXPECT_LT(static_cast<double>(std::abs(sum_x) + std::abs(sum_y) + std::abs(sum_z)), 1e-12);  // no momentum added
  }
  // 1e6 samples: the standard error of each moment is 1.2e-4 to 3e-4; every bound is at
  // least 6 of them wide. The momentum removal lowers second moments by 1/N.
  const double n = samples;
  EXPECT_NEAR(x2 / n, 1.0 / 9.0, 0.002);
  EXPECT_NEAR(y2 / n, 1.0 / 9.0, 0.002);
  EXPECT_NEAR(z2 / n, 1.0 / 9.0, 0.002);
  EXPECT_NEAR(r2 / n, 1.0 / 3.0, 0.002);
  EXPECT_NEAR(r4 / n, 1.0 / 5.0, 0.002);
  EXPECT_NEAR(r1 / n, 0.5, 0.002);
  EXPECT_NEAR(uz2 / n, 1.0 / 3.0, 0.002);
  EXPECT_NEAR(uz4 / n, 1.0 / 5.0, 0.002);
  EXPECT_NEAR(xy / n, 0.0, 0.001);
  EXPECT_NEAR(xz / n, 0.0, 0.001);
  EXPECT_NEAR(z1 / n, 0.0, 0.001);
  EXPECT_NEAR(z3 / n, 0.0, 0.001);
}

// The same driver, but through apply() on synchronised velocities every step.
class ApplyOnly final : public Driver {
 public:
  explicit ApplyOnly(const RandomAccelerationSettings& settings) : inner_(settings) {}
  void apply(System& system, double dt, double kinetic_energy) override { inner_.apply(system, dt, kinetic_energy); }
  [[nodiscard]] nlohmann::json describe() const override { return inner_.describe(); }

 private:
  RandomAccelerationDriver inner_;
};

TEST(RandomAccelerationKicks, SoftEngineFoldsThemIntoTheDriftAsApplyingThemDoes) {
  System a = make_positions("fcc", 500, 0.5, 2.0, 2);
  assign_maxwell_velocities(a, 1.0, 2);
  System b = a;
  ContactSettings contact;
  contact.restitution = 0.9;
  RandomAccelerationSettings settings;
  settings.amplitude = 20.0;
  settings.seed = 5;
  RandomAccelerationDriver folded(settings);
  ApplyOnly applied(settings);
  SoftSphereEngine fa(a, make_contact_law(contact, a.mass, a.diameter), SoftEngineSettings{}, folded);
  SoftSphereEngine fb(b, make_contact_law(contact, b.mass, b.diameter), SoftEngineSettings{}, applied);
  fa.advance(300);
  fb.advance(300);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max({worst, std::abs(a.particles.vx[i] - b.particles.vx[i]),
                      std::abs(a.particles.vy[i] - b.particles.vy[i]), std::abs(a.particles.vz[i] - b.particles.vz[i]),
                      std::abs(a.particles.x[i] - b.particles.x[i])});
  }
  // The same kicks in another order of additions: round-off only.
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(temperature(a), 0.0);
}

}  // namespace
}  // namespace enskog

#include "enskog/drive/random_acceleration_driver.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "enskog/core/quarter_sincos.hpp"
#include "enskog/core/vector_kernels.hpp"

namespace enskog {

RandomAccelerationDriver::RandomAccelerationDriver(const RandomAccelerationSettings& settings)
    : settings_(settings),
      amplitude_(settings.amplitude.value_or(settings.initial_amplitude)),
      tuning_(!settings.amplitude.has_value()),
      rng_(make_xoshiro_lanes(settings.seed, RngStream::driver)) {}

namespace {

// The top 24 bits of a word as a signed integer in [-2^23, 2^23), and that integer as a
// number in [-1, 1) on a grid of 2^-23 (exact in a float): uniform, from random bits.
inline std::int32_t top24(std::uint32_t bits) { return static_cast<std::int32_t>(bits) >> 8; }
inline float on_grid24(std::int32_t k) { return static_cast<float>(k) * 0x1.0p-23F; }
inline float symmetric24(std::uint32_t bits) { return on_grid24(top24(bits)); }

struct KickSums {
  Vec3 sum;       // of the kicks
  double square;  // of their squared lengths, as R^2 (units of 2^-46)
};

// A kick's component in [-1, 1] as a fixed-point integer, in units of 2^-23, the grid R
// is drawn on (symmetric24): rounded to the nearest, it moves by at most 2^-24.
inline constexpr float fixed_unit = 0x1.0p23F;
// Rounded to the nearest integer, ties to even (the default rounding mode), as nearbyint
// and a cast would; GCC makes one vector conversion of it, of those two.
inline std::int32_t round_to_int(float x) {
#if defined(__GNUC__) && !defined(__clang__)
  return __builtin_irintf(x);
#else
  return static_cast<std::int32_t>(std::lrint(x));
#endif
}

// Rows of sixteen particles whose sums each lane keeps in 32 bits: 128 components of
// |dv| <= 2^23 stay within 2^30, exact.
inline constexpr std::size_t rows_per_sum = 128;

// One particle's kick dv = R u, in units of the kick a dt 2^-23, from its three words: R
// from the first (0 where the particle is not kicked); u by Archimedes' theorem, its z
// uniform in [-1, 1) (the second) and its azimuth uniform (the third: its top two bits a
// quarter turn, the next 24 an angle t in [-pi/4, pi/4), whose sine and cosine a
// polynomial gives). Single precision (24 bits of each draw) does the work of eight
// particles per AVX2 instruction; 24 bits resolve the law as finely as any run samples
// it. No draw is rejected, so a loop over particles has no branch and vectorises.
struct Kick {
  std::int32_t x, y, z;
  float r;  // R in units of 2^-23
};
[[gnu::always_inline]] inline Kick kick_from_words(std::uint32_t r_bits, std::uint32_t z_bits, std::uint32_t w,
                                                   bool kicked) {
  constexpr float angle_unit = 0x1.0p-23F * std::numbers::pi_v<float> / 4.0F;
  // R in units of 2^-23 (so the kick too: scaling by a power of two commutes with every
  // rounding below, this is R u rounded to the grid, without the two scalings).
  const float r = static_cast<float>(top24(r_bits) & -static_cast<std::int32_t>(kicked));
  const float uz = symmetric24(z_bits);
  const SinCosF t = quarter_sincos(static_cast<float>(static_cast<std::int32_t>(w << 2U) >> 8) * angle_unit);
  // Turned by q = w >> 30 quarter turns: (c, s), (-s, c), (-c, -s), (s, -c).
  const bool odd = (w & 0x40000000U) != 0;
  const float ux = odd ? -t.sin : t.cos;
  const float uy = odd ? t.cos : t.sin;
  // Two more quarter turns where w's top bit is set: the sign of rho is that bit.
  const float rho =
      std::bit_cast<float>(std::bit_cast<std::uint32_t>(std::sqrt(1.0F - uz * uz) * r) ^ (w & 0x80000000U));
  return {round_to_int(rho * ux), round_to_int(rho * uy), round_to_int(uz * r), r};
}

// The kicks of particles [0, n) (kick_from_words) and their sums. Particle 16 b + k
// takes the words 3b, 3b + 1 and 3b + 2 of lane k. The lanes step inside the loop, so
// their words never pass through memory; Width lanes at a time go through all the rows
// (sixteen fill a 512-bit register per state word, eight a 256-bit one, and more would
// spill). |dv|^2 is summed as R^2 (|u| = 1 to a float's rounding), in single precision
// by each lane and then in double in the lanes' order, so every Width gives the same
// bits. The particles of the last row past n are not kicked.
template <std::size_t Width>
[[gnu::always_inline]] inline KickSums kicks_from_lanes(std::size_t n, XoshiroLanes& lanes,
                                                        std::int32_t* __restrict dvx, std::int32_t* __restrict dvy,
                                                        std::int32_t* __restrict dvz) {
  constexpr std::size_t lane_count = xoshiro_lane_count;
  static_assert(lane_count % Width == 0);
  std::int64_t tx = 0, ty = 0, tz = 0;
  double lane_square[lane_count] = {};
  const std::size_t rows = (n + lane_count - 1) / lane_count;
  for (std::size_t lane0 = 0; lane0 < lane_count; lane0 += Width) {
    std::uint32_t s0[Width], s1[Width], s2[Width], s3[Width];  // in registers for all the rows
    for (std::size_t j = 0; j < Width; ++j) {
      s0[j] = lanes.s[0][lane0 + j];
      s1[j] = lanes.s[1][lane0 + j];
      s2[j] = lanes.s[2][lane0 + j];
      s3[j] = lanes.s[3][lane0 + j];
    }
    for (std::size_t first = 0; first < rows; first += rows_per_sum) {
      std::int32_t sx[Width] = {}, sy[Width] = {}, sz[Width] = {};
      float sq[Width] = {};
      for (std::size_t b = first; b < std::min(rows, first + rows_per_sum); ++b) {
        // Lanes j < filled hold particles.
        const auto filled =
            static_cast<std::int32_t>(std::min(lane_count, n - b * lane_count)) - static_cast<std::int32_t>(lane0);
#pragma omp simd
        for (std::size_t j = 0; j < Width; ++j) {
          const std::uint32_t r_bits = xoshiro_next(s0[j], s1[j], s2[j], s3[j]);
          const std::uint32_t z_bits = xoshiro_next(s0[j], s1[j], s2[j], s3[j]);
          const std::uint32_t w = xoshiro_next(s0[j], s1[j], s2[j], s3[j]);
          const Kick kick = kick_from_words(r_bits, z_bits, w, static_cast<std::int32_t>(j) < filled);
          const std::size_t i = b * lane_count + lane0 + j;
          dvx[i] = kick.x;
          dvy[i] = kick.y;
          dvz[i] = kick.z;
          sx[j] += kick.x;
          sy[j] += kick.y;
          sz[j] += kick.z;
          sq[j] += kick.r * kick.r;
        }
      }
      for (std::size_t j = 0; j < Width; ++j) {
        tx += sx[j];
        ty += sy[j];
        tz += sz[j];
        lane_square[lane0 + j] += static_cast<double>(sq[j]);
      }
    }
    for (std::size_t j = 0; j < Width; ++j) {
      lanes.s[0][lane0 + j] = s0[j];
      lanes.s[1][lane0 + j] = s1[j];
      lanes.s[2][lane0 + j] = s2[j];
      lanes.s[3][lane0 + j] = s3[j];
    }
  }
  double tq = 0.0;
  for (const double q : lane_square) tq += q;
  return {{static_cast<double>(tx), static_cast<double>(ty), static_cast<double>(tz)}, tq};
}

[[gnu::noinline]] KickSums kicks_baseline(std::size_t n, XoshiroLanes& lanes, std::int32_t* dvx, std::int32_t* dvy,
                                          std::int32_t* dvz) {
  return kicks_from_lanes<8>(n, lanes, dvx, dvy, dvz);
}

#if ENSKOG_AVX512_KERNELS
[[gnu::noinline]] ENSKOG_AVX512_256_KERNEL KickSums kicks_avx512_256(std::size_t n, XoshiroLanes& lanes,
                                                                     std::int32_t* dvx, std::int32_t* dvy,
                                                                     std::int32_t* dvz) {
  return kicks_from_lanes<8>(n, lanes, dvx, dvy, dvz);
}
// Sixteen particles per instruction (vector_kernels.hpp).
[[gnu::noinline]] ENSKOG_AVX512_KERNEL KickSums kicks_avx512(std::size_t n, XoshiroLanes& lanes, std::int32_t* dvx,
                                                             std::int32_t* dvy, std::int32_t* dvz) {
  return kicks_from_lanes<16>(n, lanes, dvx, dvy, dvz);
}
#endif

KickSums draw_kicks_from_lanes(std::size_t n, XoshiroLanes& lanes, std::int32_t* dvx, std::int32_t* dvy,
                               std::int32_t* dvz) {
#if ENSKOG_AVX512_KERNELS
  switch (vector_kernels()) {
    case VectorKernels::avx512:
      return kicks_avx512(n, lanes, dvx, dvy, dvz);
    case VectorKernels::avx512_256:
      return kicks_avx512_256(n, lanes, dvx, dvy, dvz);
    case VectorKernels::baseline:
      break;
  }
#endif
  return kicks_baseline(n, lanes, dvx, dvy, dvz);
}

}  // namespace

void RandomAccelerationDriver::draw_kicks(const System& system, double dt, double kinetic_energy) {
  const std::size_t n = system.size();
  if (tuning_) tune(n, dt, system.mass, kinetic_energy, system.box.sheared());
  // Whole rows of sixteen: the last row's particles past n get no kick.
  const std::size_t padded = (n + xoshiro_lane_count - 1) / xoshiro_lane_count * xoshiro_lane_count;
  if (kicks_.dvx.size() != padded) {
    kicks_.dvx.resize(padded);
    kicks_.dvy.resize(padded);
    kicks_.dvz.resize(padded);
  }
  const KickSums sums = draw_kicks_from_lanes(n, rng_, kicks_.dvx.data(), kicks_.dvy.data(), kicks_.dvz.data());
  const double kick = amplitude_ * dt;
  kicks_.scale = kick / static_cast<double>(fixed_unit);
  // The kicks add no momentum: whoever adds them subtracts their mean.
  const Vec3 mean = sums.sum * (kicks_.scale / static_cast<double>(n));
  kicks_.mean_x = mean.x;
  kicks_.mean_y = mean.y;
  kicks_.mean_z = mean.z;
  // sum |dv - mean|^2 = sum |dv|^2 - n |mean|^2
  if (tuning_)
    window_input_ +=
        0.5 * system.mass * (kicks_.scale * kicks_.scale * sums.square - static_cast<double>(n) * dot(mean, mean));
}

const VelocityKicks* RandomAccelerationDriver::velocity_kicks(const System& system, double dt, double kinetic_energy) {
  draw_kicks(system, dt, kinetic_energy);
  return &kicks_;
}

void RandomAccelerationDriver::kicks_applied(const System& system, double velocity_dot_kick) {
  if (tuning_) window_input_ += system.mass * velocity_dot_kick;
}

void RandomAccelerationDriver::apply(System& system, double dt, double kinetic_energy) {
  draw_kicks(system, dt, kinetic_energy);
  auto& p = system.particles;
  double work = 0.0;
  for (std::size_t i = 0; i < system.size(); ++i) {
    const double kx = kicks_.scale * kicks_.dvx[i] - kicks_.mean_x;
    const double ky = kicks_.scale * kicks_.dvy[i] - kicks_.mean_y;
    const double kz = kicks_.scale * kicks_.dvz[i] - kicks_.mean_z;
    work += p.vx[i] * kx + p.vy[i] * ky + p.vz[i] * kz;
    p.vx[i] += kx;
    p.vy[i] += ky;
    p.vz[i] += kz;
  }
  kicks_applied(system, work);
}

// Every window of tune_window actions ends in an update of the amplitude. The loss of a
// window is the energy balance: the kicks' input less the change of E_k. The loss scales
// as T^(3/2) (collision rate ~ sqrt(T), loss per collision ~ T), the expected input as
// a^2, so the amplitude that balances the loss at the target follows from the loss at
// the T measured; this needs no steady state.
//
// The first fast_updates updates take one window each (large steps from a poor guess),
// against the window's actual input, whose cross term m sum v . dv is noisy. Later ones
// pool the windows since: the loss of the span over its integral of T^(3/2), against
// the expected input, so the estimate's noise falls as the span grows.
void RandomAccelerationDriver::tune(std::size_t n, double dt, double mass, double kinetic_energy, bool sheared) {
  const double t_now = 2.0 * kinetic_energy / (3.0 * static_cast<double>(n));
  const double t15_now = t_now * std::sqrt(std::max(t_now, 0.0));
  // A window is tune_window intervals between actions, each counted by the T at its
  // start: this call's T opens the next window, it does not close this one (counted in
  // both, it would bias the loss per T^(3/2) by 1/tune_window, 5 % in a hard-sphere run).
  if (window_steps_ == 0) window_start_energy_ = kinetic_energy;
  if (window_steps_ < settings_.tune_window) {
    window_sum_ += t_now;
    window_t15_ += t15_now;
    ++window_steps_;
    return;
  }
  const double loss = window_input_ - (kinetic_energy - window_start_energy_);
  const double target15 = std::pow(settings_.temperature, 1.5);
  double factor = 0.0;
  if (updates_ < fast_updates) {
    const double mean_t = window_sum_ / static_cast<double>(window_steps_);
    // A loss at rounding's level is no collision yet.
    if (loss > 1e-9 * kinetic_energy && window_input_ > 0.0 && mean_t > 0.0) {
      factor = std::sqrt(loss * std::pow(settings_.temperature / mean_t, 1.5) / window_input_);
    }
  } else {
    // Pool the later half of the windows since the fast updates: the earlier ones saw
    // a gas still settling from its start (a lattice, a first guess of a).
    window_losses_.push_back(loss);
    window_t15s_.push_back(window_t15_);
    span_loss_ += loss;
    span_t15_ += window_t15_;
    while (2 * (dropped_ + 1) <= window_losses_.size()) {  // keep the later ceil(k / 2) of k
      span_loss_ -= window_losses_[dropped_];
      span_t15_ -= window_t15s_[dropped_];
      ++dropped_;
    }
    // Expected input per action at amplitude a: m/2 (N - 1) (a dt)^2 <R^2>, <R^2> = 1/3
    // (the mean removed, N - 1 of the N degrees of freedom keep it).
    const double input_per_a2 = mass * static_cast<double>(n - 1) * dt * dt / 6.0;
    if (span_loss_ > 0.0 && span_t15_ > 0.0) {
      const double loss_at_target = span_loss_ / span_t15_ * target15;  // per action
      factor = std::sqrt(loss_at_target / input_per_a2) / amplitude_;
    }
  }
  // No loss: no collisions yet (a gas started on a lattice: keep the amplitude, and the
  // window does not count), or in a sheared box the viscous heating, which the balance
  // counts as negative loss, exceeds the collisions' loss (lower it: the shear alone
  // holds T at or above the target).
  if (!(factor > 0.0) && sheared) factor = 1.0 / max_step;
  if (factor > 0.0) {
    const double most = updates_ < fast_updates ? max_step : max_pooled_step;
    amplitude_ *= std::clamp(factor, 1.0 / most, most);
    ++updates_;
  }
  // This call also starts the next window.
  window_start_energy_ = kinetic_energy;
  window_sum_ = t_now;
  window_t15_ = t15_now;
  window_steps_ = 1;
  window_input_ = 0.0;
}

void RandomAccelerationDriver::end_equilibration() { amplitude_at_measurement_ = amplitude_; }

void RandomAccelerationDriver::save_state(CheckpointWriter& out) const {
  out.tag("random_acceleration");
  out.put(amplitude_);
  out.put(tuning_);
  out.put(xoshiro_lanes_state(rng_));
  out.put(window_sum_);
  out.put(window_steps_);
  out.put(updates_);
  out.put(window_input_);
  out.put(window_start_energy_);
  out.put(window_t15_);
  out.put(window_losses_);
  out.put(window_t15s_);
  out.put(dropped_);
  out.put(span_loss_);
  out.put(span_t15_);
  out.put(amplitude_at_measurement_);
}

void RandomAccelerationDriver::restore_state(CheckpointReader& in) {
  in.expect_tag("random_acceleration");
  in.get(amplitude_);
  in.get(tuning_);
  if (!set_xoshiro_lanes_state(rng_, in.get_string())) in.fail("bad random generator state of the driver");
  in.get(window_sum_);
  in.get(window_steps_);
  in.get(updates_);
  in.get(window_input_);
  in.get(window_start_energy_);
  in.get(window_t15_);
  in.get(window_losses_);
  in.get(window_t15s_);
  in.get(dropped_);
  in.get(span_loss_);  // the running sums themselves: summed afresh they could differ in the last bits
  in.get(span_t15_);
  in.get(amplitude_at_measurement_);
}

nlohmann::json RandomAccelerationDriver::describe() const {
  nlohmann::json d = {{"kind", "random_acceleration"}, {"temperature", settings_.temperature},
                      {"amplitude", amplitude_},       {"amplitude_tuned", !settings_.amplitude.has_value()},
                      {"tune_updates", updates_},      {"tune_window_steps", settings_.tune_window}};
  // How far the amplitude still moved while measuring (its relative change).
  if (tuning_ && amplitude_at_measurement_ > 0.0) {
    d["amplitude_change_while_measuring"] = amplitude_ / amplitude_at_measurement_ - 1.0;
  }
  return d;
}

}  // namespace enskog

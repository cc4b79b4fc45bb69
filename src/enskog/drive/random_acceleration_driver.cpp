#include "enskog/drive/random_acceleration_driver.hpp"

#include <algorithm>
#include <array>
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

using KickTotals = std::array<std::int64_t, 3>;  // the kicks' components summed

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

// The kicks of rows [first_row, end_row) of particles [0, n) (kick_from_words), from the
// lanes' state at first_row, which they leave at end_row; returns the sums of the kicks'
// components. Particle 16 b + k takes the words 3b, 3b + 1 and 3b + 2 of lane k. The
// lanes step inside the loop, so their words never pass through memory; Width lanes at a
// time go through all the rows (sixteen fill a 512-bit register per state word, eight a
// 256-bit one, and more would spill). |dv|^2 is summed as R^2 (|u| = 1 to a float's
// rounding), in single precision by each lane over each rows_per_sum rows: lane k's sum
// over the g-th of them goes to group_square[16 g + k] (first_row is a multiple of
// rows_per_sum, so the groups are those of a pass at once, whatever its parts). The
// particles of the last row past n are not kicked.
template <std::size_t Width>
[[gnu::always_inline]] inline KickTotals kicks_from_lanes(std::size_t first_row, std::size_t end_row, std::size_t n,
                                                          XoshiroLanes& lanes, std::int32_t* __restrict dvx,
                                                          std::int32_t* __restrict dvy, std::int32_t* __restrict dvz,
                                                          float* __restrict group_square) {
  constexpr std::size_t lane_count = xoshiro_lane_count;
  static_assert(lane_count % Width == 0);
  std::int64_t tx = 0, ty = 0, tz = 0;
  for (std::size_t lane0 = 0; lane0 < lane_count; lane0 += Width) {
    std::uint32_t s0[Width], s1[Width], s2[Width], s3[Width];  // in registers for all the rows
    for (std::size_t j = 0; j < Width; ++j) {
      s0[j] = lanes.s[0][lane0 + j];
      s1[j] = lanes.s[1][lane0 + j];
      s2[j] = lanes.s[2][lane0 + j];
      s3[j] = lanes.s[3][lane0 + j];
    }
    for (std::size_t first = first_row; first < end_row; first += rows_per_sum) {
      std::int32_t sx[Width] = {}, sy[Width] = {}, sz[Width] = {};
      float sq[Width] = {};
      for (std::size_t b = first; b < std::min(end_row, first + rows_per_sum); ++b) {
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
      float* group = group_square + (first - first_row) / rows_per_sum * lane_count + lane0;
      for (std::size_t j = 0; j < Width; ++j) {
        tx += sx[j];
        ty += sy[j];
        tz += sz[j];
        group[j] = sq[j];
      }
    }
    for (std::size_t j = 0; j < Width; ++j) {
      lanes.s[0][lane0 + j] = s0[j];
      lanes.s[1][lane0 + j] = s1[j];
      lanes.s[2][lane0 + j] = s2[j];
      lanes.s[3][lane0 + j] = s3[j];
    }
  }
  return {tx, ty, tz};
}

[[gnu::noinline]] KickTotals kicks_baseline(std::size_t first_row, std::size_t end_row, std::size_t n,
                                            XoshiroLanes& lanes, std::int32_t* dvx, std::int32_t* dvy,
                                            std::int32_t* dvz, float* group_square) {
  return kicks_from_lanes<8>(first_row, end_row, n, lanes, dvx, dvy, dvz, group_square);
}

#if ENSKOG_AVX512_KERNELS
[[gnu::noinline]] ENSKOG_AVX512_256_KERNEL KickTotals kicks_avx512_256(std::size_t first_row, std::size_t end_row,
                                                                       std::size_t n, XoshiroLanes& lanes,
                                                                       std::int32_t* dvx, std::int32_t* dvy,
                                                                       std::int32_t* dvz, float* group_square) {
  return kicks_from_lanes<8>(first_row, end_row, n, lanes, dvx, dvy, dvz, group_square);
}
// Sixteen particles per instruction (vector_kernels.hpp).
[[gnu::noinline]] ENSKOG_AVX512_KERNEL KickTotals kicks_avx512(std::size_t first_row, std::size_t end_row,
                                                               std::size_t n, XoshiroLanes& lanes, std::int32_t* dvx,
                                                               std::int32_t* dvy, std::int32_t* dvz,
                                                               float* group_square) {
  return kicks_from_lanes<16>(first_row, end_row, n, lanes, dvx, dvy, dvz, group_square);
}
#endif

KickTotals draw_kick_rows(std::size_t first_row, std::size_t end_row, std::size_t n, XoshiroLanes& lanes,
                          std::int32_t* dvx, std::int32_t* dvy, std::int32_t* dvz, float* group_square) {
#if ENSKOG_AVX512_KERNELS
  switch (vector_kernels()) {
    case VectorKernels::avx512:
      return kicks_avx512(first_row, end_row, n, lanes, dvx, dvy, dvz, group_square);
    case VectorKernels::avx512_256:
      return kicks_avx512_256(first_row, end_row, n, lanes, dvx, dvy, dvz, group_square);
    case VectorKernels::baseline:
      break;
  }
#endif
  return kicks_baseline(first_row, end_row, n, lanes, dvx, dvy, dvz, group_square);
}

}  // namespace

void RandomAccelerationDriver::plan(std::size_t n, int chunks) {
  planned_n_ = n;
  planned_chunks_ = chunks;
  // Whole rows of sixteen: the last row's particles past n get no kick.
  const std::size_t rows = (n + xoshiro_lane_count - 1) / xoshiro_lane_count;
  // Resized, not cleared: kicks drawn for a step and not yet added stay (the engine plans
  // when its team starts, with the last step's kicks pending).
  kicks_.dvx.resize(rows * xoshiro_lane_count);
  kicks_.dvy.resize(rows * xoshiro_lane_count);
  kicks_.dvz.resize(rows * xoshiro_lane_count);
  group_square_.assign((rows + rows_per_sum - 1) / rows_per_sum * xoshiro_lane_count, 0.0F);
  // Each part from the whole group of rows nearest to chunk k's first particle.
  std::vector<std::size_t> edges{0};
  const std::size_t group_particles = rows_per_sum * xoshiro_lane_count;
  for (int k = 1; k < chunks; ++k) {
    const std::size_t first = n * static_cast<std::size_t>(k) / static_cast<std::size_t>(chunks);
    const std::size_t row = (first + group_particles / 2) / group_particles * rows_per_sum;
    if (row > edges.back() && row < rows) edges.push_back(row);
  }
  edges.push_back(rows);
  parts_.assign(edges.size() - 1, KickPart{});
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    parts_[k].first_row = edges[k];
    parts_[k].end_row = edges[k + 1];
    if (k > 0) parts_[k].to_first = xoshiro_jump(3 * edges[k]);  // three words a row
  }
}

std::size_t RandomAccelerationDriver::plan_kick_parts(std::size_t n, int chunks) {
  if (parts_.empty() || n != planned_n_ || chunks != planned_chunks_) plan(n, std::max(chunks, 1));
  for (KickPart& part : parts_) part.drawn = false;  // a step left unfinished (an exception) drew them
  return parts_.size();
}

void RandomAccelerationDriver::draw_kick_part(std::size_t k) {
  KickPart& part = parts_[k];
  XoshiroLanes lanes = rng_;  // read by every part: the lanes move on in draw_kicks
  if (part.first_row > 0) jump_lanes(part.to_first, lanes);
  part.sum =
      draw_kick_rows(part.first_row, part.end_row, planned_n_, lanes, kicks_.dvx.data(), kicks_.dvy.data(),
                     kicks_.dvz.data(), group_square_.data() + part.first_row / rows_per_sum * xoshiro_lane_count);
  if (k + 1 == parts_.size()) after_parts_ = lanes;
  part.drawn = true;
}

void RandomAccelerationDriver::draw_kicks(const System& system, double dt, double kinetic_energy) {
  const std::size_t n = system.size();
  if (tuning_) tune(n, dt, system.mass, kinetic_energy, system.box.sheared());
  if (parts_.empty() || n != planned_n_) plan(n, 1);
  if (parts_.size() == 1 && !parts_[0].drawn) {
    // One part, here: the lanes move on in place (two copies of them made the kicks at
    // N = 500 7 % slower).
    parts_[0].sum = draw_kick_rows(0, parts_[0].end_row, n, rng_, kicks_.dvx.data(), kicks_.dvy.data(),
                                   kicks_.dvz.data(), group_square_.data());
  } else {
    for (std::size_t k = 0; k < parts_.size(); ++k) {  // the parts not drawn ahead
      if (!parts_[k].drawn) draw_kick_part(k);
    }
    rng_ = after_parts_;
  }
  // Summed as a pass at once would: the integers exactly, R^2 by each lane over its
  // groups in order, then over the lanes in order.
  KickTotals total{};
  for (KickPart& part : parts_) {
    for (std::size_t c = 0; c < 3; ++c) total[c] += part.sum[c];
    part.drawn = false;
  }
  double square = 0.0;  // of the kicks' lengths, as R^2 (units of 2^-46)
  for (std::size_t k = 0; k < xoshiro_lane_count; ++k) {
    double lane = 0.0;
    for (std::size_t g = k; g < group_square_.size(); g += xoshiro_lane_count)
      lane += static_cast<double>(group_square_[g]);
    square += lane;
  }
  const double kick = amplitude_ * dt;
  kicks_.scale = kick / static_cast<double>(fixed_unit);
  // The kicks add no momentum: whoever adds them subtracts their mean.
  const Vec3 mean = Vec3{static_cast<double>(total[0]), static_cast<double>(total[1]), static_cast<double>(total[2])} *
                    (kicks_.scale / static_cast<double>(n));
  kicks_.mean_x = mean.x;
  kicks_.mean_y = mean.y;
  kicks_.mean_z = mean.z;
  // sum |dv - mean|^2 = sum |dv|^2 - n |mean|^2
  if (tuning_)
    window_input_ +=
        0.5 * system.mass * (kicks_.scale * kicks_.scale * square - static_cast<double>(n) * dot(mean, mean));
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
  for (KickPart& part : parts_) part.drawn = false;  // drawn from the lanes before the restore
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

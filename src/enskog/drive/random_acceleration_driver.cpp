#include "enskog/drive/random_acceleration_driver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace enskog {

RandomAccelerationDriver::RandomAccelerationDriver(const RandomAccelerationSettings& settings)
    : settings_(settings),
      amplitude_(settings.amplitude.value_or(settings.initial_amplitude)),
      tuning_(!settings.amplitude.has_value()),
      rng_(make_rng(settings.seed, RngStream::driver)) {}

namespace {

// R uniform in [-1, 1) from 32 random bits, plenty for a kick.
inline double symmetric(Rng& rng) { return static_cast<double>(static_cast<std::int32_t>(rng())) * 0x1.0p-31; }

// Fills a, b, s with n points (a, b) uniform in the unit disc (0 < s = a^2 + b^2 < 1),
// for Marsaglia's (1972) direction on the sphere, without trigonometry. Candidates from
// the square are written at the end and kept by moving the end on only when inside, so
// the loop has no branch on the draw (about one in five is rejected: a branch on it
// would be mispredicted that often). a, b, s need room for n + batch entries.
void fill_unit_disc(Rng& rng, std::size_t n, double* __restrict a, double* __restrict b, double* __restrict s) {
  std::size_t count = 0;
  while (count < n) {
    const std::size_t batch = (n - count) + (n - count) / 4 + 4;  // expected acceptance pi/4
    const std::size_t room = n + n / 4 + 4;
    for (std::size_t k = 0; k < batch && count < room; ++k) {
      const double x = symmetric(rng);
      const double y = symmetric(rng);
      const double r2 = x * x + y * y;
      a[count] = x;
      b[count] = y;
      s[count] = r2;
      count += static_cast<std::size_t>(r2 < 1.0) & static_cast<std::size_t>(r2 > 0.0);
    }
  }
}

}  // namespace

void RandomAccelerationDriver::draw_kicks(const System& system, double dt, double kinetic_energy) {
  const std::size_t n = system.size();
  if (tuning_) tune(n, kinetic_energy);
  const std::size_t room = n + n / 4 + 4;
  if (disc_a_.size() < room) {
    disc_a_.resize(room);
    disc_b_.resize(room);
    disc_s_.resize(room);
    kicks_.dvx.resize(n);
    kicks_.dvy.resize(n);
    kicks_.dvz.resize(n);
  }
  double* __restrict dvx = kicks_.dvx.data();
  double* __restrict dvy = kicks_.dvy.data();
  double* __restrict dvz = kicks_.dvz.data();
  // R first (into dvz), then the directions: u = (2 a sqrt(1 - s), 2 b sqrt(1 - s), 1 - 2 s).
  for (std::size_t i = 0; i < n; ++i) dvz[i] = symmetric(rng_) * amplitude_ * dt;
  fill_unit_disc(rng_, n, disc_a_.data(), disc_b_.data(), disc_s_.data());
  const double* __restrict a = disc_a_.data();
  const double* __restrict b = disc_b_.data();
  const double* __restrict s = disc_s_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double kick_r = dvz[i];
    const double scale = 2.0 * std::sqrt(1.0 - s[i]) * kick_r;
    dvx[i] = a[i] * scale;
    dvy[i] = b[i] * scale;
    dvz[i] = (1.0 - 2.0 * s[i]) * kick_r;
  }
  Vec3 added;
  for (std::size_t i = 0; i < n; ++i) added += Vec3{dvx[i], dvy[i], dvz[i]};
  const Vec3 mean = added * (1.0 / static_cast<double>(n));
  double kick2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    dvx[i] -= mean.x;
    dvy[i] -= mean.y;
    dvz[i] -= mean.z;
    kick2 += dvx[i] * dvx[i] + dvy[i] * dvy[i] + dvz[i] * dvz[i];
  }
  if (tuning_) window_input_ += 0.5 * system.mass * kick2;
}

const VelocityKicks* RandomAccelerationDriver::velocity_kicks(const System& system, double dt, double kinetic_energy) {
  draw_kicks(system, dt, kinetic_energy);
  return &kicks_;
}

void RandomAccelerationDriver::apply(System& system, double dt, double kinetic_energy) {
  draw_kicks(system, dt, kinetic_energy);
  auto& p = system.particles;
  for (std::size_t i = 0; i < system.size(); ++i) {
    p.vx[i] += kicks_.dvx[i];
    p.vy[i] += kicks_.dvy[i];
    p.vz[i] += kicks_.dvz[i];
  }
}

// Energy balance over a window: the kicks put in a known energy, the change of E_k is
// known, so the collisions took the difference. The loss scales as T^(3/2) (collision
// rate ~ sqrt(T), loss per collision ~ T), the input as a^2; the new a makes the input
// equal the loss expected at the target T. Unlike steering by T alone this needs no
// steady state within a window.
void RandomAccelerationDriver::tune(std::size_t n, double kinetic_energy) {
  const double t_now = 2.0 * kinetic_energy / (3.0 * static_cast<double>(n));
  if (window_steps_ == 0) window_start_energy_ = kinetic_energy;
  window_sum_ += t_now;
  if (++window_steps_ <= settings_.tune_window) return;
  const double mean_t = window_sum_ / static_cast<double>(window_steps_);
  const double loss = window_input_ - (kinetic_energy - window_start_energy_);
  // Early updates may move far; later ones are damped (gain 1/sqrt(k - 3)), so that the
  // noise of one window moves the amplitude less and less.
  const double max_step = updates_ < 5 ? 2.0 : 1.2;
  const double gain = updates_ < 5 ? 1.0 : 1.0 / std::sqrt(static_cast<double>(updates_ - 3));
  double factor = max_step;
  if (loss > 0.0 && window_input_ > 0.0 && mean_t > 0.0) {
    const double loss_at_target = loss * std::pow(settings_.temperature / mean_t, 1.5);
    factor = std::pow(loss_at_target / window_input_, 0.5 * gain);
  }
  amplitude_ *= std::clamp(factor, 1.0 / max_step, max_step);
  log_amplitudes_.push_back(std::log(amplitude_));
  ++updates_;
  // This call also starts the next window.
  window_start_energy_ = kinetic_energy;
  window_sum_ = t_now;
  window_steps_ = 1;
  window_input_ = 0.0;
}

void RandomAccelerationDriver::end_equilibration() {
  if (!tuning_) return;
  tuning_ = false;
  // Hold the geometric mean of the amplitudes of the second half of the updates: the
  // last one alone carries the noise of its window.
  if (log_amplitudes_.size() >= 4) {
    const std::size_t half = log_amplitudes_.size() / 2;
    double sum = 0.0;
    for (std::size_t k = half; k < log_amplitudes_.size(); ++k) sum += log_amplitudes_[k];
    amplitude_ = std::exp(sum / static_cast<double>(log_amplitudes_.size() - half));
  }
}

void RandomAccelerationDriver::save_state(CheckpointWriter& out) const {
  out.tag("random_acceleration");
  out.put(amplitude_);
  out.put(tuning_);
  out.put(rng_state(rng_));
  out.put(window_sum_);
  out.put(window_steps_);
  out.put(updates_);
  out.put(log_amplitudes_);
  out.put(window_input_);
  out.put(window_start_energy_);
}

void RandomAccelerationDriver::restore_state(CheckpointReader& in) {
  in.expect_tag("random_acceleration");
  in.get(amplitude_);
  in.get(tuning_);
  if (!set_rng_state(rng_, in.get_string())) in.fail("bad random generator state of the driver");
  in.get(window_sum_);
  in.get(window_steps_);
  in.get(updates_);
  in.get(log_amplitudes_);
  in.get(window_input_);
  in.get(window_start_energy_);
}

nlohmann::json RandomAccelerationDriver::describe() const {
  return {{"kind", "random_acceleration"}, {"temperature", settings_.temperature},
          {"amplitude", amplitude_},       {"amplitude_tuned", !settings_.amplitude.has_value()},
          {"tune_updates", updates_},      {"tune_window_steps", settings_.tune_window}};
}

}  // namespace enskog

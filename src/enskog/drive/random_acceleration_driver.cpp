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

void RandomAccelerationDriver::apply(System& system, double dt, double kinetic_energy) {
  const std::size_t n = system.size();
  if (tuning_) tune(n, kinetic_energy);
  auto& p = system.particles;
  const double kick = amplitude_ * dt;
  Vec3 added;
  // 32 random bits per number are plenty for a kick; with Marsaglia's (1972) direction
  // (no trigonometry) this is about 4x cheaper than 53-bit uniforms with cos and sin.
  auto symmetric = [this] { return static_cast<double>(static_cast<std::int32_t>(rng_())) * 0x1.0p-31; };
  for (std::size_t i = 0; i < n; ++i) {
    const double r = symmetric();  // R uniform in [-1, 1)
    // Uniform direction on the sphere (Marsaglia): (a, b) uniform in the unit disc,
    // s = a^2 + b^2, u = (2 a sqrt(1 - s), 2 b sqrt(1 - s), 1 - 2 s).
    double a = 0.0;
    double b = 0.0;
    double s = 2.0;
    while (s >= 1.0 || s == 0.0) {
      a = symmetric();
      b = symmetric();
      s = a * a + b * b;
    }
    const double scale = 2.0 * std::sqrt(1.0 - s) * kick * r;
    const Vec3 dv{a * scale, b * scale, (1.0 - 2.0 * s) * kick * r};
    p.vx[i] += dv.x;
    p.vy[i] += dv.y;
    p.vz[i] += dv.z;
    added += dv;
  }
  const Vec3 mean = added * (1.0 / static_cast<double>(n));
  double after = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    p.vx[i] -= mean.x;
    p.vy[i] -= mean.y;
    p.vz[i] -= mean.z;
    after += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
  }
  if (tuning_) window_input_ += 0.5 * system.mass * after - kinetic_energy;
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

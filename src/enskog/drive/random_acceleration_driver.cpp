#include "enskog/drive/random_acceleration_driver.hpp"

#include <algorithm>
#include <cmath>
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
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 2.0 * uniform01(rng_) - 1.0;
    // Uniform direction: cos(theta) uniform in [-1, 1], azimuth uniform.
    const double cos_t = 2.0 * uniform01(rng_) - 1.0;
    const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
    const double az = 2.0 * std::numbers::pi * uniform01(rng_);
    const Vec3 dv{kick * r * sin_t * std::cos(az), kick * r * sin_t * std::sin(az), kick * r * cos_t};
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

nlohmann::json RandomAccelerationDriver::describe() const {
  return {{"kind", "random_acceleration"}, {"temperature", settings_.temperature},
          {"amplitude", amplitude_},       {"amplitude_tuned", !settings_.amplitude.has_value()},
          {"tune_updates", updates_},      {"tune_window_steps", settings_.tune_window}};
}

}  // namespace enskog

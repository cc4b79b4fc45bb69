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
  if (tuning_) {
    window_sum_ += 2.0 * kinetic_energy / (3.0 * static_cast<double>(n));
    if (++window_steps_ == settings_.tune_window) {
      const double mean_t = window_sum_ / static_cast<double>(window_steps_);
      // Early updates may move far; later ones only fine-tune, so noise does not wander.
      const double max_step = updates_ < 5 ? 2.0 : 1.2;
      const double factor = mean_t > 0.0 ? std::pow(settings_.temperature / mean_t, 0.75) : max_step;
      amplitude_ *= std::clamp(factor, 1.0 / max_step, max_step);
      window_sum_ = 0.0;
      window_steps_ = 0;
      ++updates_;
    }
  }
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
  for (std::size_t i = 0; i < n; ++i) {
    p.vx[i] -= mean.x;
    p.vy[i] -= mean.y;
    p.vz[i] -= mean.z;
  }
}

nlohmann::json RandomAccelerationDriver::describe() const {
  return {{"kind", "random_acceleration"}, {"temperature", settings_.temperature},
          {"amplitude", amplitude_},       {"amplitude_tuned", !settings_.amplitude.has_value()},
          {"tune_updates", updates_},      {"tune_window_steps", settings_.tune_window}};
}

}  // namespace enskog

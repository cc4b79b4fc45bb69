// Velocity rescaling at the end of every step (eqs 24-25): v = L v0 with
// L = sqrt(3 N T / (2 E_k0)), so the temperature is exactly the target after each step.
#pragma once

#include <cmath>

#include "enskog/drive/driver.hpp"

namespace enskog {

class RescaleDriver final : public Driver {
 public:
  explicit RescaleDriver(double temperature) : temperature_(temperature) {}

  void apply(System& system, double /*dt*/, double kinetic_energy) override {
    const double factor = *velocity_scale(system.size(), kinetic_energy);
    auto& p = system.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.vx[i] *= factor;
      p.vy[i] *= factor;
      p.vz[i] *= factor;
    }
  }
  [[nodiscard]] std::optional<double> velocity_scale(std::size_t n, double kinetic_energy) const override {
    if (kinetic_energy <= 0.0) return 1.0;
    return std::sqrt(1.5 * static_cast<double>(n) * temperature_ / kinetic_energy);
  }
  [[nodiscard]] nlohmann::json describe() const override {
    return {{"kind", "rescale"}, {"temperature", temperature_}, {"interval_steps", 1}};
  }

 private:
  double temperature_;
};

}  // namespace enskog

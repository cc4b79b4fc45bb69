// Free cooling: the velocities are left alone.
#pragma once

#include "enskog/drive/driver.hpp"

namespace enskog {

class NoDriver final : public Driver {
 public:
  void apply(System& /*system*/, double /*dt*/, double /*kinetic_energy*/) override {}
  [[nodiscard]] std::optional<double> velocity_scale(std::size_t /*n*/, double /*kinetic_energy*/) const override {
    return 1.0;
  }
  [[nodiscard]] nlohmann::json describe() const override { return {{"kind", "none"}}; }
};

}  // namespace enskog

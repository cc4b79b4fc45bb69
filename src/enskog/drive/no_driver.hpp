// Free cooling: the velocities are left alone.
#pragma once

#include "enskog/drive/driver.hpp"

namespace enskog {

class NoDriver final : public Driver {
 public:
  void apply(System& /*system*/, double /*dt*/, double /*kinetic_energy*/) override {}
  [[nodiscard]] nlohmann::json describe() const override { return {{"kind", "none"}}; }
};

}  // namespace enskog

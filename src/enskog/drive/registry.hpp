// Name -> factory for the drivers, so that `[drive] kind = "..."` is resolved in one
// place and the allowed names can be listed in error messages.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "enskog/drive/driver.hpp"

namespace enskog {

struct DriveSettings {
  std::string kind = "rescale";
  double temperature = 1.0;
  std::optional<double> amplitude;  // random_acceleration: fixed a
  std::uint64_t tune_window = 0;    // random_acceleration: steps per tuning update (0: auto)
  double interval = 0.1;            // hard model: time between two driver actions
};

// What a driver may need to know of the run besides its own settings.
struct DriverContext {
  std::uint64_t seed = 0;
  double initial_amplitude = 1.0;         // a first guess for tuned random acceleration
  std::uint64_t equilibration_steps = 0;  // driver actions during equilibration
  std::uint64_t min_tune_window = 500;    // fewest actions averaged per tuning update
};

std::unique_ptr<Driver> make_driver(const DriveSettings& settings, const DriverContext& context);
std::vector<std::string> driver_names();

}  // namespace enskog

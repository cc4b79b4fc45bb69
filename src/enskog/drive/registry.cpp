#include "enskog/drive/registry.hpp"

#include <algorithm>
#include <functional>
#include <map>

#include "enskog/core/error.hpp"
#include "enskog/core/names.hpp"
#include "enskog/drive/no_driver.hpp"
#include "enskog/drive/random_acceleration_driver.hpp"
#include "enskog/drive/rescale_driver.hpp"

namespace enskog {

namespace {

using Factory = std::function<std::unique_ptr<Driver>(const DriveSettings&, const DriverContext&)>;

const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> factories = {
      {"none", [](const DriveSettings&, const DriverContext&) { return std::make_unique<NoDriver>(); }},
      {"rescale",
       [](const DriveSettings& s, const DriverContext&) { return std::make_unique<RescaleDriver>(s.temperature); }},
      {"random_acceleration",
       [](const DriveSettings& s, const DriverContext& c) {
         RandomAccelerationSettings r;
         r.temperature = s.temperature;
         r.amplitude = s.amplitude;
         r.initial_amplitude = c.initial_amplitude;
         // Auto: about 40 updates over the equilibration, at least min_tune_window actions each.
         r.tune_window =
             s.tune_window > 0 ? s.tune_window : std::max<std::uint64_t>(c.min_tune_window, c.equilibration_steps / 40);
         r.seed = c.seed;
         return std::make_unique<RandomAccelerationDriver>(r);
       }},
  };
  return factories;
}

}  // namespace

std::vector<std::string> driver_names() { return names_of(registry()); }

std::unique_ptr<Driver> make_driver(const DriveSettings& settings, const DriverContext& context) {
  const auto& r = registry();
  const auto it = r.find(settings.kind);
  if (it == r.end()) {
    throw Error("drive.kind", "\"" + settings.kind + "\"", "must be one of " + quoted_list(driver_names()));
  }
  return it->second(settings, context);
}

}  // namespace enskog

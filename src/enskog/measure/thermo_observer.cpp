#include "enskog/measure/thermo_observer.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "enskog/core/error.hpp"
#include "enskog/measure/block_average.hpp"

namespace enskog {

ThermoRow thermo_row(const Sample& s) {
  ThermoRow row{};
  row.time = s.time;
  row.temperature = s.temperature;
  if (s.collisions != nullptr) {
    // y = W / (3 N int T dt) with T = 2 E_k / (3 N): y = W / (2 int E_k dt).
    const double integral = s.collisions->kinetic_time_integral;
    row.y = integral > 0.0 ? s.collisions->virial / (2.0 * integral) : 0.0;
    row.collisions = static_cast<double>(s.collisions->collisions);
    const double n = static_cast<double>(s.system->size());
    row.temperature_mean =
        s.collisions->duration > 0.0 ? 2.0 * integral / (3.0 * n * s.collisions->duration) : s.temperature;
    return row;
  }
  const auto n = static_cast<double>(s.system->size());
  const double norm = 3.0 * n * s.temperature;  // k_B = 1
  row.y_contact = norm > 0.0 ? s.pairs->virial_contact / norm : 0.0;
  row.y_cohesive = norm > 0.0 ? s.pairs->virial_cohesive / norm : 0.0;
  row.y = row.y_contact + row.y_cohesive;
  row.contacts = static_cast<double>(s.pairs->contacts);
  row.max_overlap_over_d = s.pairs->max_overlap / s.system->diameter;
  return row;
}

ThermoObserver::ThermoObserver(const std::filesystem::path& timeseries_path, bool hard_spheres)
    : out_(timeseries_path), hard_(hard_spheres) {
  if (!out_) throw Error("cannot write " + timeseries_path.string());
  out_ << (hard_ ? "t,T,T_mean,y,collisions\n" : "t,T,y,y_contact,y_cohesive,contacts,max_overlap_over_d\n");
}

void ThermoObserver::observe(const Sample& sample) {
  last_ = thermo_row(sample);
  if (hard_) {
    out_ << fmt::format("{:.6f},{:.9g},{:.9g},{:.9g},{:.0f}\n", last_.time, last_.temperature, last_.temperature_mean,
                        last_.y, last_.collisions);
  } else {
    out_ << fmt::format("{:.6f},{:.9g},{:.9g},{:.9g},{:.9g},{:.0f},{:.6g}\n", last_.time, last_.temperature, last_.y,
                        last_.y_contact, last_.y_cohesive, last_.contacts, last_.max_overlap_over_d);
  }
  if (sample.measuring) {
    measured_.push_back(last_);
    max_overlap_ = std::max(max_overlap_, last_.max_overlap_over_d);
  }
}

void ThermoObserver::finish(const std::filesystem::path& /*dir*/, nlohmann::json& summary) {
  out_.flush();
  const auto estimate = [&](double ThermoRow::*field) {
    std::vector<double> series;
    series.reserve(measured_.size());
    for (const auto& r : measured_) series.push_back(r.*field);
    const BlockEstimate e = block_average(series);
    return nlohmann::json{{"mean", e.mean},
                          {"stderr", e.stderr_},
                          {"block_length_samples", e.block_length},
                          {"blocks", e.blocks},
                          {"samples", e.samples}};
  };
  summary["y"] = estimate(&ThermoRow::y);
  summary["T"] = estimate(hard_ ? &ThermoRow::temperature_mean : &ThermoRow::temperature);
  if (hard_) {
    summary["collisions_per_sample"] = estimate(&ThermoRow::collisions);
    return;
  }
  summary["y_contact"] = estimate(&ThermoRow::y_contact);
  summary["y_cohesive"] = estimate(&ThermoRow::y_cohesive);
  summary["contacts"] = estimate(&ThermoRow::contacts);
  summary["max_overlap_over_d"] = max_overlap_;
}

}  // namespace enskog

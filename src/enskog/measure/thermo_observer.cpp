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

ThermoObserver::ThermoObserver(const std::filesystem::path& timeseries_path, bool hard_spheres, bool resuming)
    : path_(timeseries_path), hard_(hard_spheres) {
  if (resuming) return;
  out_.open(timeseries_path);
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

void ThermoObserver::save_state(CheckpointWriter& out) {
  out_.flush();
  if (!out_) throw Error("cannot write " + path_.string());
  out.tag("thermo");
  out.put(static_cast<std::uint64_t>(out_.tellp()));  // the bytes of timeseries.csv so far
  out.put(measured_);
  out.put(last_);
  out.put(max_overlap_);
}

void ThermoObserver::restore_state(CheckpointReader& in) {
  in.expect_tag("thermo");
  const auto bytes = in.get<std::uint64_t>();
  in.get(measured_);
  in.get(last_);
  in.get(max_overlap_);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  if (ec || size < bytes) {
    throw Error(fmt::format("cannot resume: {} has {} bytes, fewer than the {} of the checkpoint", path_.string(),
                            ec ? 0 : size, bytes));
  }
  std::filesystem::resize_file(path_, bytes, ec);
  if (ec) throw Error("cannot truncate " + path_.string() + ": " + ec.message());
  out_.close();
  out_.open(path_, std::ios::app);
  if (!out_) throw Error("cannot write " + path_.string());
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

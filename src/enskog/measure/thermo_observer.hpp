// Temperature, excess compressibility y from the virial (eq 27) split into the contact
// part and the cohesive part y3 (eq 28), contacts and the largest overlap: one row of
// timeseries.csv per sample, streamed; time averages with block standard errors of
// the measured samples. For hard spheres y is the collisional virial of the collisions
// since the previous sample, y = sum dp_i . r_ij / (3 N int T dt), and the row holds
// the number of those collisions and the time-averaged T of the interval instead of
// contacts and overlaps; summary.json's T is then that time average (what y divides by).
#pragma once

#include <fstream>
#include <vector>

#include "enskog/measure/observer.hpp"

namespace enskog {

struct ThermoRow {
  double time, temperature, y, y_contact, y_cohesive, contacts, max_overlap_over_d, collisions;
  double temperature_mean;  // hard spheres: time average of T since the previous sample
};

ThermoRow thermo_row(const Sample& sample);

class ThermoObserver final : public Observer {
 public:
  // A resumed run's observer (resuming) leaves the file alone until restore_state cuts it
  // back to the rows of the checkpoint and appends from there.
  ThermoObserver(const std::filesystem::path& timeseries_path, bool hard_spheres, bool resuming = false);
  void observe(const Sample& sample) override;
  void finish(const std::filesystem::path& dir, nlohmann::json& summary) override;
  void save_state(CheckpointWriter& out) override;
  void restore_state(CheckpointReader& in) override;
  [[nodiscard]] const ThermoRow& last() const { return last_; }
  [[nodiscard]] const std::vector<ThermoRow>& measured() const { return measured_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  bool hard_;
  std::vector<ThermoRow> measured_;
  ThermoRow last_{};
  double max_overlap_ = 0.0;
};

}  // namespace enskog

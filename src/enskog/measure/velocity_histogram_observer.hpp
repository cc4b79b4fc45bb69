// Velocity-component distributions at chosen times (the paper's Fig 6): for each
// requested time, the first sample at or after it is binned into normalised
// histograms of v_x, v_y, v_z, written beside the Maxwellian of the same temperature.
#pragma once

#include <vector>

#include "enskog/measure/observer.hpp"

namespace enskog {

class VelocityHistogramObserver final : public Observer {
 public:
  VelocityHistogramObserver(std::vector<double> times, int bins, double mass);
  void observe(const Sample& sample) override;
  void finish(const std::filesystem::path& dir, nlohmann::json& summary) override;
  void save_state(CheckpointWriter& out) override;
  void restore_state(CheckpointReader& in) override;

 private:
  struct Histogram {
    double requested_time, time, temperature, v_max;
    std::vector<double> px, py, pz;
  };
  std::vector<double> times_;
  std::size_t next_ = 0;
  int bins_;
  double mass_;
  std::vector<Histogram> taken_;
};

}  // namespace enskog

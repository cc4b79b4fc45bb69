// The radial distribution function g(r), averaged over measured samples (every
// `every`-th sample), and its contact value: g extrapolated to r = d by a straight
// line through the bins in [d, d + 0.1 d] (soft spheres overlap, so g does not jump
// exactly at d).
#pragma once

#include <vector>

#include "enskog/measure/observer.hpp"

namespace enskog {

class RdfObserver final : public Observer {
 public:
  // threads: how many share the cell path's pair search (the all-pairs path, used for
  // small boxes, takes one).
  RdfObserver(double r_max, int bins, int every, int threads = 1);
  void observe(const Sample& sample) override;
  void finish(const std::filesystem::path& dir, nlohmann::json& summary) override;
  void save_state(CheckpointWriter& out) override;
  void restore_state(CheckpointReader& in) override;

  [[nodiscard]] std::vector<double> g() const;
  [[nodiscard]] double bin_width() const { return r_max_ / static_cast<double>(counts_.size()); }
  [[nodiscard]] double contact_value(double diameter) const;

 private:
  void count_all_pairs(const System& wrapped);
  void count_pairs_by_cells(const System& wrapped);

  double r_max_;
  int every_;
  int threads_;
  std::uint64_t seen_ = 0;
  std::uint64_t taken_ = 0;
  double density_ = 0.0;
  std::size_t n_ = 0;
  double diameter_ = 2.0;
  std::vector<double> counts_;
};

}  // namespace enskog

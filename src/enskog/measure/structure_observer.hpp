// The structure of a cohesive gas (analysis/cohesive_structure.hpp) at the first measured
// sample at or after each multiple of `interval` of simulated time: bonded clusters
// (pairs within bond_distance), S(k_min) and the local over the global temperature.
// OUT/structure.csv (t, largest_cluster_fraction, mean_cluster_size, clusters, S_kmin,
// local_T_ratio), OUT/cluster_sizes.csv (the size distribution summed over the samples)
// and, in summary.json, "structure" with the block-averaged means. Only reads the System.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "enskog/measure/observer.hpp"

namespace enskog {

class StructureObserver final : public Observer {
 public:
  StructureObserver(double interval, double bond_distance, int temperature_cells)
      : interval_(interval), bond_distance_(bond_distance), temperature_cells_(temperature_cells) {}
  void observe(const Sample& sample) override;
  void finish(const std::filesystem::path& dir, nlohmann::json& summary) override;
  void save_state(CheckpointWriter& out) override;
  void restore_state(CheckpointReader& in) override;

  static constexpr const char* file = "structure.csv";
  static constexpr const char* sizes_file = "cluster_sizes.csv";

 private:
  using Row = std::array<double, 6>;
  double interval_;
  double bond_distance_;
  int temperature_cells_;
  std::vector<Row> rows_;
  std::vector<std::uint64_t> size_counts_;  // [s] = clusters of size s seen over the samples
  std::uint64_t next_index_ = 0;
};

}  // namespace enskog

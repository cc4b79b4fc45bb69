#include "enskog/measure/structure_observer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "enskog/analysis/cohesive_structure.hpp"
#include "enskog/measure/block_average.hpp"
#include "enskog/serial/atomic_file.hpp"

namespace enskog {

void StructureObserver::observe(const Sample& sample) {
  if (!sample.measuring) return;
  if (sample.time < (static_cast<double>(next_index_) - 1e-9) * interval_) return;
  const System& system = *sample.system;
  const auto census = analysis::bonded_clusters(system, bond_distance_);
  const double n = static_cast<double>(system.size());
  rows_.push_back({sample.time, static_cast<double>(census.largest) / n, census.mean_size_of_a_particle,
                   static_cast<double>(census.sizes.size()), analysis::structure_factor_at_smallest_k(system),
                   analysis::local_over_global_temperature(system, temperature_cells_)});
  if (size_counts_.size() < system.size() + 1) size_counts_.resize(system.size() + 1, 0);
  for (const std::size_t s : census.sizes) ++size_counts_[s];
  next_index_ = static_cast<std::uint64_t>(std::floor(sample.time / interval_ + 1e-9)) + 1;
}

void StructureObserver::finish(const std::filesystem::path& dir, nlohmann::json& summary) {
  std::string text = "t,largest_cluster_fraction,mean_cluster_size,clusters,S_kmin,local_T_ratio\n";
  for (const auto& r : rows_)
    text += fmt::format("{:.6f},{:.6g},{:.6g},{:.0f},{:.6g},{:.6g}\n", r[0], r[1], r[2], r[3], r[4], r[5]);
  write_file_atomically(dir / file, text);
  std::string sizes = "size,clusters\n";
  for (std::size_t s = 1; s < size_counts_.size(); ++s)
    if (size_counts_[s] > 0) sizes += fmt::format("{},{}\n", s, size_counts_[s]);
  write_file_atomically(dir / sizes_file, sizes);
  if (rows_.empty()) return;
  nlohmann::json j = {{"interval", interval_},
                      {"bond_distance", bond_distance_},
                      {"temperature_cells_per_side", temperature_cells_},
                      {"samples", rows_.size()}};
  const char* names[] = {"largest_cluster_fraction", "mean_cluster_size", "clusters", "s_kmin",
                         "local_temperature_ratio"};
  for (std::size_t k = 0; k < 5; ++k) {
    std::vector<double> series;
    for (const auto& r : rows_) series.push_back(r[k + 1]);
    const BlockEstimate e = block_average(series, 8);
    j[names[k]] = {{"mean", e.mean}, {"stderr", e.stderr_}, {"blocks", e.blocks}};
  }
  summary["structure"] = j;
}

void StructureObserver::save_state(CheckpointWriter& out) {
  out.tag("structure");
  out.put(rows_);
  out.put(size_counts_);
  out.put(next_index_);
}

void StructureObserver::restore_state(CheckpointReader& in) {
  in.expect_tag("structure");
  in.get(rows_);
  in.get(size_counts_);
  in.get(next_index_);
}

}  // namespace enskog

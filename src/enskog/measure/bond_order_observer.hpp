// The bond-orientational order of the particles (analysis/bond_order.hpp) at the first
// sample at or after each multiple of `interval` of simulated time (t = 0 included):
// OUT/bond_order.csv (t, Q6, crystal_fraction, bonds_per_particle) and, in summary.json,
// "bond_order" with the first and the last row. It shows whether a dense state
// crystallises while it is driven. Only reads the System.
#pragma once

#include <array>
#include <vector>

#include "enskog/analysis/bond_order.hpp"
#include "enskog/measure/observer.hpp"

namespace enskog {

class BondOrderObserver final : public Observer {
 public:
  explicit BondOrderObserver(double interval) : interval_(interval) {}
  void observe(const Sample& sample) override;
  void finish(const std::filesystem::path& dir, nlohmann::json& summary) override;
  void save_state(CheckpointWriter& out) override;
  void restore_state(CheckpointReader& in) override;

  static constexpr const char* file = "bond_order.csv";

 private:
  using Row = std::array<double, 4>;  // t, Q6, crystal fraction, bonds per particle
  double interval_;
  std::vector<Row> rows_;
  std::uint64_t next_index_ = 0;
};

}  // namespace enskog

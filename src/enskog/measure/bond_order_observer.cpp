#include "enskog/measure/bond_order_observer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "enskog/serial/atomic_file.hpp"

namespace enskog {

void BondOrderObserver::observe(const Sample& sample) {
  if (sample.time < (static_cast<double>(next_index_) - 1e-9) * interval_) return;
  const BondOrder order = bond_order(*sample.system);
  rows_.push_back({sample.time, order.q6_global, order.crystal_fraction, order.mean_bonds});
  next_index_ = static_cast<std::uint64_t>(std::floor(sample.time / interval_ + 1e-9)) + 1;
}

void BondOrderObserver::finish(const std::filesystem::path& dir, nlohmann::json& summary) {
  std::string text = "t,Q6,crystal_fraction,bonds_per_particle\n";
  for (const auto& r : rows_) text += fmt::format("{:.6f},{:.6f},{:.6f},{:.4f}\n", r[0], r[1], r[2], r[3]);
  write_file_atomically(dir / file, text);
  if (rows_.empty()) return;
  auto row = [](const Row& r) {
    return nlohmann::json{{"t", r[0]}, {"Q6", r[1]}, {"crystal_fraction", r[2]}, {"bonds_per_particle", r[3]}};
  };
  summary["bond_order"] = {{"interval", interval_},
                           {"cutoff_over_diameter", BondOrderSettings{}.cutoff_over_diameter},
                           {"first", row(rows_.front())},
                           {"last", row(rows_.back())}};
}

void BondOrderObserver::save_state(CheckpointWriter& out) {
  out.tag("bond_order");
  out.put(rows_);
  out.put(next_index_);
}

void BondOrderObserver::restore_state(CheckpointReader& in) {
  in.expect_tag("bond_order");
  in.get(rows_);
  in.get(next_index_);
}

}  // namespace enskog

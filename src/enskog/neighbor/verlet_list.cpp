#include "enskog/neighbor/verlet_list.hpp"

#include <algorithm>

#include "enskog/core/error.hpp"
#include "enskog/neighbor/cell_list.hpp"

namespace enskog {

namespace {

// Applies the permutation `order` (new index -> old index) to every array of the store.
void reorder(Particles& p, const std::vector<std::uint32_t>& order) {
  std::vector<double> tmp(p.size());
  for (auto* a : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz}) {
    for (std::size_t k = 0; k < order.size(); ++k) tmp[k] = (*a)[order[k]];
    a->swap(tmp);
  }
  std::vector<std::uint32_t> ids(p.size());
  for (std::size_t k = 0; k < order.size(); ++k) ids[k] = p.id[order[k]];
  p.id.swap(ids);
}

}  // namespace

VerletList::VerletList(double cutoff, double skin, bool sort_by_cell)
    : cutoff_(cutoff), skin_(skin), sort_by_cell_(sort_by_cell) {
  if (!(cutoff > 0.0) || !(skin >= 0.0)) throw Error("Verlet list: cutoff must be > 0 and skin >= 0");
}

void VerletList::build(System& system) {
  auto& p = system.particles;
  const std::size_t n = p.size();
  const double list_range = cutoff_ + skin_;
  if (2.0 * list_range > system.box.length()) {
    throw Error("Verlet list: cutoff + skin = " + std::to_string(list_range) +
                " exceeds half the box length " + std::to_string(0.5 * system.box.length()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = system.box.wrap(p.x[i]);
    p.y[i] = system.box.wrap(p.y[i]);
    p.z[i] = system.box.wrap(p.z[i]);
  }
  if (sort_by_cell_ && CellList::usable(system.box.length(), list_range)) {
    reorder(p, CellList(system, list_range).order());
  }
  // Pairs are stored under the lower index so that the rows are the half list.
  std::vector<std::uint32_t> count(n + 1, 0);
  std::vector<std::uint64_t> found;
  found.reserve(entries_.size() + 16);
  find_pairs(system, list_range, [&](std::uint32_t i, std::uint32_t j, std::uint32_t shift) {
    // Store under min(i, j); r_ji = -r_ij flips the shift (code 26 - c).
    if (i > j) {
      std::swap(i, j);
      shift = 26 - shift;
    }
    ++count[i + 1];
    found.push_back((static_cast<std::uint64_t>(i) << 32U) | ((j << shift_bits) | shift));
  });
  offsets_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] = offsets_[i] + count[i + 1];
  entries_.resize(found.size());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (const std::uint64_t f : found) entries_[fill[f >> 32U]++] = static_cast<std::uint32_t>(f);
  // Ascending j within a row keeps the loads of the pair loop in order.
  for (std::size_t i = 0; i < n; ++i) std::sort(entries_.begin() + offsets_[i], entries_.begin() + offsets_[i + 1]);
  x0_ = p.x;
  y0_ = p.y;
  z0_ = p.z;
  ++builds_;
}

bool VerletList::needs_rebuild(const System& system) const {
  const auto& p = system.particles;
  if (x0_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - x0_[i];
    const double dy = p.y[i] - y0_[i];
    const double dz = p.z[i] - z0_[i];
    if (dx * dx + dy * dy + dz * dz > limit2) return true;
  }
  return false;
}

}  // namespace enskog

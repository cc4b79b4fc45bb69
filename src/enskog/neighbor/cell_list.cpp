#include "enskog/neighbor/cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "enskog/core/error.hpp"
#include "enskog/neighbor/naive_search.hpp"
#include "enskog/neighbor/periodic_shift.hpp"

namespace enskog {

CellList::CellList(const System& system, double min_cell_size) {
  const double length = system.box.length();
  if (!usable(length, min_cell_size)) throw Error("cell list: box too small for its cell size");
  cells_per_side_ = static_cast<int>(length / min_cell_size);
  const auto nc = static_cast<std::size_t>(cells_per_side_);
  inv_cell_ = static_cast<double>(cells_per_side_) / length;
  const auto& p = system.particles;
  const std::size_t n = p.size();
  const auto cell_of = [&](std::size_t i) {
    const auto c = [&](double x) { return static_cast<std::size_t>(cell_coordinate(x)); };
    return c(p.x[i]) + nc * (c(p.y[i]) + nc * c(p.z[i]));
  };
  // Counting sort of particles by cell.
  std::vector<std::uint32_t> cell(n);
  cell_start_.assign(nc * nc * nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = static_cast<std::uint32_t>(cell_of(i));
    ++cell_start_[cell[i] + 1];
  }
  for (std::size_t c = 0; c < nc * nc * nc; ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
}

void CellList::for_each_pair(const System& system, double cutoff, const PairVisitor& visit) const {
  const auto& p = system.particles;
  const double length = system.box.length();
  const double cutoff2 = cutoff * cutoff;
  const int nc = cells_per_side_;
  const auto index = [this](int cx, int cy, int cz) { return cell_index(cx, cy, cz); };
  for (int cz = 0; cz < nc; ++cz) {
    for (int cy = 0; cy < nc; ++cy) {
      for (int cx = 0; cx < nc; ++cx) {
        const std::size_t home = index(cx, cy, cz);
        const std::uint32_t a0 = cell_start_[home];
        const std::uint32_t a1 = cell_start_[home + 1];
        for (std::uint32_t a = a0; a < a1; ++a) {
          const std::uint32_t i = order_[a];
          for (std::uint32_t b = a + 1; b < a1; ++b) {
            const std::uint32_t j = order_[b];
            const double dx = p.x[i] - p.x[j];
            const double dy = p.y[i] - p.y[j];
            const double dz = p.z[i] - p.z[j];
            if (dx * dx + dy * dy + dz * dz < cutoff2) visit(i, j, no_shift);
          }
        }
        for_each_half_stencil_cell(cx, cy, cz, [&](std::size_t other, int sx, int sy, int sz) {
          const double ox = -sx * length;  // r_j image = r_j - s L, so r_ij = r_i - r_j + s L
          const double oy = -sy * length;
          const double oz = -sz * length;
          const std::uint32_t code = shift_code(sx, sy, sz);
          for (std::uint32_t a = a0; a < a1; ++a) {
            const std::uint32_t i = order_[a];
            for (std::uint32_t b = cell_start_[other]; b < cell_start_[other + 1]; ++b) {
              const std::uint32_t j = order_[b];
              const double dx = p.x[i] - (p.x[j] + ox);
              const double dy = p.y[i] - (p.y[j] + oy);
              const double dz = p.z[i] - (p.z[j] + oz);
              if (dx * dx + dy * dy + dz * dz < cutoff2) visit(i, j, code);
            }
          }
        });
      }
    }
  }
}

void find_pairs(const System& system, double cutoff, const PairVisitor& visit) {
  if (CellList::usable(system.box.length(), cutoff)) {
    CellList(system, cutoff).for_each_pair(system, cutoff, visit);
  } else {
    naive_pair_search(system, cutoff, visit);
  }
}

}  // namespace enskog

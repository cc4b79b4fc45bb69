#include "enskog/neighbor/cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "enskog/core/error.hpp"
#include "enskog/neighbor/naive_search.hpp"
#include "enskog/neighbor/periodic_shift.hpp"

namespace enskog {

CellList::CellList(const System& system, double min_cell_size) {
  prepare(system.box.length(), min_cell_size, system.size(), 1);
  sort(system, TeamShare::alone());
}

void CellList::prepare(double box_length, double min_cell_size, std::size_t n, int chunks) {
  if (!usable(box_length, min_cell_size)) throw Error("cell list: box too small for its cell size");
  cells_per_side_ = static_cast<int>(box_length / min_cell_size);
  inv_cell_ = static_cast<double>(cells_per_side_) / box_length;
  const auto nc = static_cast<std::size_t>(cells_per_side_);
  const std::size_t cells = nc * nc * nc;
  cell_start_.assign(cells + 1, 0);
  cell_.resize(n);
  order_.resize(n);
  chunk_place_.resize(static_cast<std::size_t>(std::max(chunks, 1)) * cells);  // each chunk clears its own
  cell_chunk_totals_.assign(static_cast<std::size_t>(std::max(chunks, 1)), 0);
}

void CellList::sort(const System& system, const TeamShare& team) {
  const auto& p = system.particles;
  const std::size_t n = p.size();
  const auto nc = static_cast<std::size_t>(cells_per_side_);
  const std::size_t cells = cell_start_.size() - 1;
  const auto chunks = static_cast<std::size_t>(team.chunks());
  if (n != order_.size() || chunk_place_.size() != chunks * cells) throw Error("cell list: sorted as it was not made");
  const auto c = [&](double x) { return static_cast<std::size_t>(cell_coordinate(x)); };
  // Each chunk counts its particles per cell, ...
  team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int k) {
    std::uint32_t* count = chunk_place_.data() + static_cast<std::size_t>(k) * cells;
    std::fill_n(count, cells, 0U);
    for (std::size_t i = begin; i < end; ++i) {
      cell_[i] = static_cast<std::uint32_t>(c(p.x[i]) + nc * (c(p.y[i]) + nc * c(p.z[i])));
      ++count[cell_[i]];
    }
  });
  team.meet();
  // ... the cells' starts follow, each chunk of cells summing its own (from the total of
  // the chunks of cells before it), and chunk k's first place in a cell after the
  // particles of chunks 0 .. k - 1 there ...
  const auto cell_total = [&](std::size_t cell) {
    std::uint32_t total = 0;
    for (std::size_t k = 0; k < chunks; ++k) total += chunk_place_[k * cells + cell];
    return total;
  };
  team.for_my_chunks(cells, [&](std::size_t begin, std::size_t end, int k) {
    std::uint32_t total = 0;
    for (std::size_t cell = begin; cell < end; ++cell) total += cell_total(cell);
    cell_chunk_totals_[static_cast<std::size_t>(k)] = total;
  });
  team.meet();
  team.for_my_chunks(cells, [&](std::size_t begin, std::size_t end, int k) {
    std::uint32_t at = 0;
    for (int before = 0; before < k; ++before) at += cell_chunk_totals_[static_cast<std::size_t>(before)];
    for (std::size_t cell = begin; cell < end; ++cell) {
      cell_start_[cell] = at;
      for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
        const std::uint32_t count = chunk_place_[chunk * cells + cell];
        chunk_place_[chunk * cells + cell] = at;
        at += count;
      }
    }
    if (k + 1 == team.chunks()) cell_start_[cells] = at;
  });
  team.meet();
  // ... and each chunk places its particles, in order.
  team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int k) {
    std::uint32_t* place = chunk_place_.data() + static_cast<std::size_t>(k) * cells;
    for (std::size_t i = begin; i < end; ++i) order_[place[cell_[i]]++] = static_cast<std::uint32_t>(i);
  });
  team.meet();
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

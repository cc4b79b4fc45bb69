// A linked-cell grid over the periodic box: cells at least `min_cell_size` wide,
// particles binned by their wrapped position. Usable only with 3 or more cells per
// side (else the 27-cell stencil would visit a pair twice); callers fall back to the
// naive search.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "enskog/core/parallel.hpp"
#include "enskog/core/system.hpp"
#include "enskog/neighbor/pair_visitor.hpp"

namespace enskog {

class CellList {
 public:
  // Binned on this thread.
  CellList(const System& system, double min_cell_size);
  // No grid yet: prepare makes one.
  CellList() = default;
  // The grid of a box, for n particles to be binned by a team over `chunks` chunks: each
  // of its threads then calls sort. A list prepared again keeps its memory (a fresh one
  // pays its pages' first touch).
  void prepare(double box_length, double min_cell_size, std::size_t n, int chunks);
  // The counting sort of the particles by cell, stable: every thread of `team` calls it,
  // which makes the same order whatever the team (each chunk counts its particles per
  // cell, and places them after those of the earlier chunks in the cell). The team meets
  // at its end.
  void sort(const System& system, const TeamShare& team);

  [[nodiscard]] static bool usable(double box_length, double min_cell_size) {
    return static_cast<int>(box_length / min_cell_size) >= 3;
  }
  [[nodiscard]] int cells_per_side() const { return cells_per_side_; }
  // A neighbour's cell coordinate c in [-1, nc] folded into [0, nc), with the image
  // shift of its particles: r_ij = r_i - r_j + shift L.
  static int wrap_cell(int c, int nc, int& shift) {
    shift = c < 0 ? 1 : (c >= nc ? -1 : 0);
    return c + shift * nc;
  }
  // The cell coordinate (0 .. cells_per_side - 1) of a wrapped coordinate.
  [[nodiscard]] int cell_coordinate(double x) const {
    return std::min(static_cast<int>(x * inv_cell_), cells_per_side_ - 1);
  }
  // Particle indices in cell order: the particles of cell c are
  // order()[cell_start()[c] .. cell_start()[c+1]).
  [[nodiscard]] const std::vector<std::uint32_t>& order() const { return order_; }
  [[nodiscard]] const std::vector<std::uint32_t>& cell_start() const { return cell_start_; }

  // Half stencil: with the cell itself (pairs i < j), 13 of its 26 neighbours visit each
  // pair of neighbouring cells once.
  static constexpr int half_stencil[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {-1, -1, 1},
                                              {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1},
                                              {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
  // The index of cell (cx, cy, cz), each in [0, cells_per_side).
  [[nodiscard]] std::size_t cell_index(int cx, int cy, int cz) const {
    return static_cast<std::size_t>(cx + cells_per_side_ * (cy + cells_per_side_ * cz));
  }
  // The 13 half-stencil cells around cell (cx, cy, cz): visit(cell, sx, sy, sz) with the
  // periodic shift s of the wrap (a particle there has its image at r - s L).
  template <class Visit>
  void for_each_half_stencil_cell(int cx, int cy, int cz, Visit&& visit) const {
    for (const auto& o : half_stencil) {
      int sx = 0;
      int sy = 0;
      int sz = 0;
      const int nx = wrap_cell(cx + o[0], cells_per_side_, sx);
      const int ny = wrap_cell(cy + o[1], cells_per_side_, sy);
      const int nz = wrap_cell(cz + o[2], cells_per_side_, sz);
      visit(cell_index(nx, ny, nz), sx, sy, sz);
    }
  }

  // Visits each pair closer than cutoff (<= min_cell_size) once.
  void for_each_pair(const System& system, double cutoff, const PairVisitor& visit) const;

 private:
  int cells_per_side_ = 0;
  double inv_cell_ = 0.0;
  std::vector<std::uint32_t> order_;
  std::vector<std::uint32_t> cell_start_;
  // Scratch of sort: each particle's cell; chunk k's count of cell c, then where its
  // particles of c go, at k * cells + c; each chunk of cells' total.
  std::vector<std::uint32_t> cell_;
  std::vector<std::uint32_t> chunk_place_;
  std::vector<std::uint32_t> cell_chunk_totals_;
};

// Visits each pair closer than cutoff once, by cell list where the box allows it,
// else by the naive search.
void find_pairs(const System& system, double cutoff, const PairVisitor& visit);

}  // namespace enskog

#include "enskog/neighbor/verlet_list.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include "enskog/core/error.hpp"
#include "enskog/core/parallel.hpp"
#include "enskog/neighbor/cell_list.hpp"
#include "enskog/neighbor/periodic_shift.hpp"

namespace enskog {

VerletList::VerletList(double cutoff, double skin, bool sort_by_cell, int threads)
    : cutoff_(cutoff), skin_(skin), sort_by_cell_(sort_by_cell), threads_(std::max(threads, 1)) {
  if (!(cutoff > 0.0) || !(skin >= 0.0)) throw Error("Verlet list: cutoff must be > 0 and skin >= 0");
}

void VerletList::build(System& system) {
  auto& p = system.particles;
  const std::size_t n = p.size();
  const double list_range = cutoff_ + skin_;
  if (2.0 * list_range > system.box.length()) {
    throw Error("Verlet list: cutoff + skin = " + std::to_string(list_range) + " exceeds half the box length " +
                std::to_string(0.5 * system.box.length()));
  }
  const bool cells_usable = CellList::usable(system.box.length(), list_range);
  const bool from_cells = sort_by_cell_ && cells_usable;
  if (system.box.sheared() && !from_cells) {
    throw Error("Verlet list: Lees-Edwards shear needs the cell-sorted list, in a box at least three list ranges (" +
                std::to_string(list_range) + ") across");
  }
  // Sized here, before the team: its threads only write into them.
  x0_.resize(n);
  y0_.resize(n);
  z0_.resize(n);
  offsets_.assign(n + 1, 0);
  prepare_bands(n);
  // A wrap moves particles across the sliding boundary by the offset before it is folded.
  const Box unfolded = system.box;
  system.box.fold_shear_offset();
  offset_at_build_ = system.box.shear_offset();
  const auto keep_positions = [&](std::size_t begin, std::size_t end, int /*k*/) {
    std::copy(p.x.begin() + static_cast<std::ptrdiff_t>(begin), p.x.begin() + static_cast<std::ptrdiff_t>(end),
              x0_.begin() + static_cast<std::ptrdiff_t>(begin));
    std::copy(p.y.begin() + static_cast<std::ptrdiff_t>(begin), p.y.begin() + static_cast<std::ptrdiff_t>(end),
              y0_.begin() + static_cast<std::ptrdiff_t>(begin));
    std::copy(p.z.begin() + static_cast<std::ptrdiff_t>(begin), p.z.begin() + static_cast<std::ptrdiff_t>(end),
              z0_.begin() + static_cast<std::ptrdiff_t>(begin));
  };
  if (!from_cells) {
    for_each_chunk(n, threads_, [&](std::size_t begin, std::size_t end, int /*k*/) {
      wrap_positions(p, unfolded, begin, end);
      keep_positions(begin, end, 0);
    });
    build_rows_from_pairs(system, list_range);
    with_team(threads_, [&](const TeamShare& team) { fill_bands(system.box.length(), team); });
    ++builds_;
    return;
  }
  // One team from the wrap to the bands, its threads meeting between the passes.
  cells_.prepare(system.box.length(), list_range, n, threads_);
  reorder_scratch_.resize(n);
  reorder_ids_.resize(n);
  rows_.resize(static_cast<std::size_t>(threads_));
  row_sizes_.assign(static_cast<std::size_t>(threads_), 0);
  with_team(threads_, [&](const TeamShare& team) {
    // The cells' counts read only the chunk's own wrapped positions: no meeting between.
    team.for_my_chunks(n,
                       [&](std::size_t begin, std::size_t end, int /*k*/) { wrap_positions(p, unfolded, begin, end); });
    cells_.sort(system, team);
    reorder_particles(p, cells_.order(), team, reorder_scratch_, reorder_ids_);
    build_rows_from_cells(system, cells_, list_range, team);
    team.for_my_chunks(n, keep_positions);
    team.meet();
    fill_bands(system.box.length(), team);
  });
  ++builds_;
}

namespace {

// Appends the j in [first, last), j > i, within range of i's image (ix, iy, iz) to `out`
// from `w` on, and returns the new end. A branch-free store (every candidate is written,
// the end moves on only for a pair in range): whether a pair is in range is a coin toss
// the branch predictor loses, and a cell holds one or two particles.
std::size_t append_in_range(std::uint32_t* __restrict out, std::size_t w, const double* __restrict x,
                            const double* __restrict y, const double* __restrict z, std::uint32_t first,
                            std::uint32_t last, double ix, double iy, double iz, double range2, std::uint32_t code) {
  for (std::uint32_t j = first; j < last; ++j) {
    const double dx = ix - x[j];
    const double dy = iy - y[j];
    const double dz = iz - z[j];
    out[w] = (j << VerletList::shift_bits) | code;
    w += static_cast<std::size_t>(dx * dx + dy * dy + dz * dz < range2);
  }
  return w;
}

}  // namespace

void VerletList::build_rows_from_cells(const System& system, const CellList& cells, double list_range,
                                       const TeamShare& team) {
  // After the reorder, cell c holds the particles cell_start[c] .. cell_start[c+1] - 1.
  const auto& p = system.particles;
  const std::size_t n = p.size();
  const int nc = cells.cells_per_side();
  const std::uint32_t* start = cells.cell_start().data();
  const double length = system.box.length();
  const double offset = system.box.shear_offset();
  const double range2 = list_range * list_range;
  const double* x = p.x.data();
  const double* y = p.y.data();
  const double* z = p.z.data();
  team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int k) {
    auto& out = rows_[static_cast<std::size_t>(k)];
    std::size_t w = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const int cx = cells.cell_coordinate(x[i]);
      const int cy = cells.cell_coordinate(y[i]);
      const int cz = cells.cell_coordinate(z[i]);
      const auto after_i = static_cast<std::uint32_t>(i) + 1;
      // The scan order, which is the order of each row (and of the pair loop's force
      // additions): the 27 cells by z, y, x offset, each cell's particles ascending.
      const auto scan = [&](std::size_t first_cell, std::size_t last_cell, double ix, double iy, double iz,
                            std::uint32_t code) {
        const std::uint32_t first = std::max(start[first_cell], after_i);
        const std::uint32_t last = start[last_cell + 1];
        if (first >= last) return;
        if (out.size() < w + (last - first)) out.resize(std::max<std::size_t>(2 * out.size(), w + (last - first)));
        w = append_in_range(out.data(), w, x, y, z, first, last, ix, iy, iz, range2, code);
      };
      // A layer or row of cells that ends before i + 1 holds no partner (the store is in
      // cell order): four of the nine rows, unless they wrap, skipped at one comparison.
      const auto plane = static_cast<std::size_t>(nc) * static_cast<std::size_t>(nc);
      for (int oz = -1; oz <= 1; ++oz) {
        int sz = 0;
        const int nz = CellList::wrap_cell(cz + oz, nc, sz);
        if (start[plane * (static_cast<std::size_t>(nz) + 1)] <= after_i) continue;
        const double iz = z[i] + sz * length;  // r_ij = r_i - r_j + s L (+ s_y offset)
        for (int oy = -1; oy <= 1; ++oy) {
          int sy = 0;
          const int ny = CellList::wrap_cell(cy + oy, nc, sy);
          const std::size_t row =
              static_cast<std::size_t>(nc) *
              (static_cast<std::size_t>(ny) + static_cast<std::size_t>(nc) * static_cast<std::size_t>(nz));
          if (start[row + static_cast<std::size_t>(nc)] <= after_i) continue;
          // Across the sliding boundary i's image is displaced by sy * offset in x: scan
          // the cells around the displaced x (with |offset| <= L/2 and at least three
          // cells a side, the image's total x shift stays in {-1, 0, 1}).
          const double xi = x[i] + sy * offset;
          const double periods = sy == 0 ? 0.0 : std::floor(xi / length);
          const int cxi = sy == 0 ? cx : cells.cell_coordinate(xi - periods * length);
          const double iy = y[i] + sy * length;
          if (cxi >= 1 && cxi + 1 < nc) {
            // No wrap in x: the three cells are consecutive in the store, one run.
            const int sx = -static_cast<int>(periods);
            scan(row + static_cast<std::size_t>(cxi - 1), row + static_cast<std::size_t>(cxi + 1), xi + sx * length, iy,
                 iz, shift_code(sx, sy, sz));
            continue;
          }
          for (int ox = -1; ox <= 1; ++ox) {
            int sx = 0;
            const int nx = CellList::wrap_cell(cxi + ox, nc, sx);
            sx -= static_cast<int>(periods);
            const std::size_t c = row + static_cast<std::size_t>(nx);
            scan(c, c, xi + sx * length, iy, iz, shift_code(sx, sy, sz));
          }
        }
      }
      offsets_[i + 1] = static_cast<std::uint32_t>(w);  // the chunk's own rows' end, for now
    }
    row_sizes_[static_cast<std::size_t>(k)] = w;
  });
  team.meet();
  if (team.leads()) {
    std::size_t total = 0;
    for (const std::size_t size : row_sizes_) total += size;
    entries_.resize(total);
  }
  team.meet();
  // Each chunk's rows follow those of the chunks before it.
  team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int k) {
    std::size_t first = 0;
    for (int before = 0; before < k; ++before) first += row_sizes_[static_cast<std::size_t>(before)];
    const auto base = static_cast<std::uint32_t>(first);
    for (std::size_t i = begin; i < end; ++i) offsets_[i + 1] += base;
    const auto& out = rows_[static_cast<std::size_t>(k)];
    std::copy_n(out.begin(), row_sizes_[static_cast<std::size_t>(k)],
                entries_.begin() + static_cast<std::ptrdiff_t>(first));
  });
}

void VerletList::build_rows_from_pairs(const System& system, double list_range) {
  const std::size_t n = system.size();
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
}

void VerletList::prepare_bands(std::size_t n) {
  band_offsets_.resize(bands * (n + 1));  // each chunk clears its rows' counts
  later_partners_.resize(n);
  band_chunk_totals_.assign(static_cast<std::size_t>(threads_), {});
  band_chunk_first_.assign(static_cast<std::size_t>(threads_), {});
}

void VerletList::fill_bands(double box_length, const TeamShare& team) {
  static std::atomic<std::uint64_t> generations{0};
  const std::size_t n = size();
  const std::size_t stride = n + 1;
  // The pairs' distances at the build, from the positions and offset of the build.
  Box at_build(box_length);
  at_build.set_shear_offset(offset_at_build_);
  const auto shifts = shift_table(at_build);
  // Band b >= 1 starts at (cutoff + b w)^2: squared distances need no square root.
  std::array<double, bands> lower2{};
  for (std::size_t b = 0; b < bands; ++b) lower2[b] = std::pow(cutoff_ + static_cast<double>(b) * band_width(), 2);
  if (team.leads()) {
    generation_ = ++generations;
    band_.resize(entries_.size());
    band_entries_.resize(entries_.size());
    band_owners_.resize(entries_.size());
  }
  team.meet();
  // Rows are independent: each thread places its rows' pairs in their bands and counts
  // them (and the partners past its chunk, for the pair loop's blocks), ...
  team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int c) {
    std::array<std::uint32_t, bands> totals{};  // local: the chunks' totals share a cache line
    for (std::size_t b = 0; b < bands; ++b) {
      std::fill_n(band_offsets_.begin() + static_cast<std::ptrdiff_t>(b * stride + begin + 1), end - begin, 0U);
    }
    for (std::size_t i = begin; i < end; ++i) {
      std::uint32_t later = 0;
      for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
        const std::uint32_t j = entries_[k] >> shift_bits;
        const Vec3& s = shifts[entries_[k] & shift_mask];
        const double dx = x0_[i] - x0_[j] + s.x;
        const double dy = y0_[i] - y0_[j] + s.y;
        const double dz = z0_[i] - z0_[j] + s.z;
        const double r2 = dx * dx + dy * dy + dz * dz;
        // The last band whose lower edge the pair reaches, counted without branches (the
        // edges ascend): a pair's band is as good as random to a branch predictor.
        std::size_t b = 0;
        for (std::size_t e = 1; e < bands; ++e) b += static_cast<std::size_t>(lower2[e] <= r2);
        band_[k] = static_cast<std::uint8_t>(b);
        ++band_offsets_[b * stride + i + 1];
        ++totals[b];
        later += static_cast<std::uint32_t>(j >= end);
      }
      later_partners_[i] = later;
    }
    band_chunk_totals_[static_cast<std::size_t>(c)] = totals;
  });
  team.meet();
  // ... the counts become starts, band b's rows after all of band b - 1 (each chunk's
  // first start from the totals of the chunks and bands before it) ...
  if (team.leads()) {
    std::uint32_t total = 0;
    for (std::size_t b = 0; b < bands; ++b) {
      for (std::size_t c = 0; c < band_chunk_totals_.size(); ++c) {
        band_chunk_first_[c][b] = total;
        total += band_chunk_totals_[c][b];
      }
    }
  }
  team.meet();
  team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int c) {
    for (std::size_t b = 0; b < bands; ++b) {
      std::uint32_t at = band_chunk_first_[static_cast<std::size_t>(c)][b];
      if (c == 0) band_offsets_[b * stride] = at;
      for (std::size_t i = begin; i < end; ++i) {
        at += band_offsets_[b * stride + i + 1];
        band_offsets_[b * stride + i + 1] = at;
      }
    }
  });
  team.meet();
  // ... and each thread copies its rows' pairs to their places.
  team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int /*k*/) {
    std::array<std::uint32_t, bands> fill{};
    for (std::size_t i = begin; i < end; ++i) {
      for (std::size_t b = 0; b < bands; ++b) fill[b] = band_offsets_[b * stride + i];
      for (std::uint32_t k = offsets_[i]; k < offsets_[i + 1]; ++k) {
        const std::uint32_t at = fill[band_[k]]++;
        band_entries_[at] = entries_[k];
        band_owners_[at] = static_cast<std::uint32_t>(i);
      }
    }
  });
  team.meet();
}

std::size_t VerletList::bands_in_reach(double max_displacement, const Box& box) const {
  // How far any pair may have closed since the build, with a margin far above rounding.
  const double closed =
      2.0 * max_displacement + std::abs(box.shear_offset() - offset_at_build_) + 1e-9 * (cutoff_ + skin_);
  if (!(closed < skin_)) return bands;  // also for an infinite or NaN displacement
  std::size_t reach = 1;                // band 0 holds the pairs in range at the build
  while (reach < bands && static_cast<double>(reach) * band_width() < closed) ++reach;
  return reach;
}

bool VerletList::needs_rebuild(const System& system) const {
  const auto& p = system.particles;
  if (x0_.size() != p.size()) return true;
  const double limit = move_limit(system.box);
  if (limit <= 0.0) return true;
  const double limit2 = limit * limit;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - x0_[i];
    const double dy = p.y[i] - y0_[i];
    const double dz = p.z[i] - z0_[i];
    if (dx * dx + dy * dy + dz * dz > limit2) return true;
  }
  return false;
}

void VerletList::save_state(CheckpointWriter& out) const {
  out.tag("verlet_list");
  out.put(static_cast<std::uint64_t>(builds_));
  out.put(offsets_);
  out.put(entries_);
  out.put(x0_);
  out.put(y0_);
  out.put(z0_);
  out.put(offset_at_build_);
}

void VerletList::restore_state(CheckpointReader& in, std::size_t particles, const Box& box) {
  in.expect_tag("verlet_list");
  builds_ = static_cast<std::size_t>(in.get<std::uint64_t>());
  in.get_sized(offsets_, particles + 1, "the neighbour list offsets");
  in.get(entries_);
  if (offsets_.front() != 0 || offsets_.back() != entries_.size()) in.fail("inconsistent neighbour list");
  for (std::size_t i = 0; i < particles; ++i) {
    if (offsets_[i] > offsets_[i + 1]) in.fail("inconsistent neighbour list");
  }
  for (const std::uint32_t e : entries_) {
    // 27 shift codes: the shift table has no more.
    if ((e >> shift_bits) >= particles || (e & shift_mask) > 26) in.fail("neighbour list entry out of range");
  }
  in.get_sized(x0_, particles, "the neighbour list reference positions");
  in.get_sized(y0_, particles, "the neighbour list reference positions");
  in.get_sized(z0_, particles, "the neighbour list reference positions");
  in.get(offset_at_build_);
  prepare_bands(particles);
  with_team(threads_, [&](const TeamShare& team) { fill_bands(box.length(), team); });
}

}  // namespace enskog

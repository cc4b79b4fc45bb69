// A half Verlet list with a skin: for each particle i the j > i (in build order)
// within cutoff + skin, stored in compressed rows with the periodic shift code packed
// into the low 5 bits. Rebuilt when any particle has moved more than half the skin
// since the last build; a build wraps positions and may reorder the particle store
// by cell for memory locality. In a sheared box (Lees-Edwards) a build also folds the
// shear offset, and the offset's growth since the build counts against the skin: a
// pair across the sliding boundary approaches by it.
//
// The pair loop reads the list band by band (band_entries): band b holds the pairs that
// were farther apart than cutoff + b w at the build, w = skin / bands. Such a pair can
// only come within the cutoff once 2 D + |offset change| exceeds b w, D the largest
// displacement since the build; until then its band can be left out with no change to
// any force (bands_in_reach). Over the steps between builds the pair loop then reads 70 %
// of the listed pairs in a dense driven gas (phi = 0.6) and 95 % in a cohesive one, whose
// pairs mostly sit within its longer range.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "enskog/core/system.hpp"
#include "enskog/neighbor/cell_list.hpp"
#include "enskog/serial/checkpoint.hpp"

namespace enskog {

class VerletList {
 public:
  static constexpr std::uint32_t shift_bits = 5;
  static constexpr std::uint32_t shift_mask = (1U << shift_bits) - 1;

  // threads: for the build (one team from the wrap to the bands when the store is sorted
  // by cell; the bands, and the wrap, by a team in the other builds and a restore).
  VerletList(double cutoff, double skin, bool sort_by_cell = true, int threads = 1);

  // Wraps positions, optionally reorders the store by cell, and rebuilds the list.
  void build(System& system);
  [[nodiscard]] bool needs_rebuild(const System& system) const;
  // How far a particle may move from its reference position before the list must be
  // rebuilt: skin/2, less half the shear offset's change since the build (negative: now).
  [[nodiscard]] double move_limit(const Box& box) const {
    return 0.5 * (skin_ - std::abs(box.shear_offset() - offset_at_build_));
  }
  // Positions at the last build, for callers that check the displacement themselves
  // (the integrator does, inside its drift loop).
  [[nodiscard]] const ParticleArray& reference_x() const { return x0_; }
  [[nodiscard]] const ParticleArray& reference_y() const { return y0_; }
  [[nodiscard]] const ParticleArray& reference_z() const { return z0_; }

  [[nodiscard]] std::span<const std::uint32_t> neighbors_of(std::size_t i) const {
    return {entries_.data() + offsets_[i], entries_.data() + offsets_[i + 1]};
  }
  // The same pairs flat, band after band and in row order within a band, for loops over
  // pairs rather than rows: band_owners()[k] is the row (the i) of band_entries()[k];
  // rows [i, j) of band b are the entries [band_begin(b, i), band_begin(b, j)).
  static constexpr std::size_t bands = 8;  // at most 256 (a band is a byte)
  [[nodiscard]] std::span<const std::uint32_t> band_entries() const { return band_entries_; }
  [[nodiscard]] std::span<const std::uint32_t> band_owners() const { return band_owners_; }
  [[nodiscard]] std::size_t band_begin(std::size_t band, std::size_t i) const {
    return band_offsets_[band * offsets_.size() + i];
  }
  // How many leading bands may hold a pair within the cutoff once no particle has moved
  // farther than max_displacement from its position at the build (all, if unknown: pass
  // infinity). The others hold none.
  [[nodiscard]] std::size_t bands_in_reach(double max_displacement, const Box& box) const;
  [[nodiscard]] std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  [[nodiscard]] std::size_t pair_count() const { return entries_.size(); }
  [[nodiscard]] std::size_t builds() const { return builds_; }
  // Row i's partners past its chunk of `chunks()` equal chunks of [0, size())
  // (chunk_edge): those whose forces a pair loop split the same way defers.
  [[nodiscard]] int chunks() const { return threads_; }
  [[nodiscard]] std::uint32_t later_partners(std::size_t i) const { return later_partners_[i]; }
  // Changes whenever the rows do (a build or a restore), and differs between lists: what
  // a caller derived from the rows is current while the generation is the same.
  [[nodiscard]] std::uint64_t generation() const { return generation_; }
  [[nodiscard]] double cutoff() const { return cutoff_; }
  // The list as built (rows, reference positions, build count), for checkpoints; a list
  // restored into one of the same cutoff and skin continues exactly.
  void save_state(CheckpointWriter& out) const;
  // box: the restored system's (its length places the pairs in their bands).
  void restore_state(CheckpointReader& in, std::size_t particles, const Box& box);
  [[nodiscard]] double skin() const { return skin_; }

 private:
  // Rows straight from the cells of a store in cell order: each particle scans the 27
  // cells around its own (nine runs of three cells adjacent in the store, where x does not
  // wrap) and keeps j > i. Rows are independent, so threads build them.
  void build_rows_from_cells(const System& system, const CellList& cells, double list_range, const TeamShare& team);
  // Rows from any pair search (small boxes, unsorted stores).
  void build_rows_from_pairs(const System& system, double list_range);
  // The band view from the rows and the positions at the build (derived, so checkpoints
  // do not hold it), and each row's partners past its chunk, by every thread of the team
  // (prepare_bands first, before the team starts, for n particles). The team meets at its
  // end.
  void prepare_bands(std::size_t n);
  void fill_bands(double box_length, const TeamShare& team);
  [[nodiscard]] double band_width() const { return skin_ / static_cast<double>(bands); }

  double cutoff_;
  double skin_;
  bool sort_by_cell_;
  int threads_;
  std::size_t builds_ = 0;
  std::uint64_t generation_ = 0;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> entries_;  // (j << shift_bits) | shift_code
  std::vector<std::uint32_t> band_entries_, band_owners_;
  std::vector<std::uint32_t> band_offsets_;    // bands blocks of size() + 1
  std::vector<std::uint8_t> band_;             // scratch of fill_bands: each entry's band
  std::vector<std::uint32_t> later_partners_;  // each row's partners in later chunks
  std::vector<std::array<std::uint32_t, bands>> band_chunk_totals_, band_chunk_first_;  // scratch of fill_bands
  std::vector<std::vector<std::uint32_t>> rows_;  // scratch of build_rows_from_cells: each thread's rows
  std::vector<std::size_t> row_sizes_;            // and their lengths
  CellList cells_;                                // the build's, kept for its memory
  std::vector<double> reorder_scratch_;           // scratch of the store's reorder
  std::vector<std::uint32_t> reorder_ids_;
  ParticleArray x0_, y0_, z0_;    // positions at the last build
  double offset_at_build_ = 0.0;  // the (folded) shear offset at the last build
};

}  // namespace enskog

// The symmetric neighbour lists of the event-driven engine: particle i's neighbours in a
// row of capacity() entries that starts a cache line, with `spare` entries kept free at
// its end (a prediction pads its last SIMD pack there); all rows grow when one fills.
//
// Index is the entry type: 16 bits where the particle count allows it (N < 65536), so
// that a list of up to 28 neighbours is one cache line and the lists take half the
// memory. Removing a pair finds its mirror by scanning the other row, which is mostly
// that one line, so no table of mirror positions is kept either. At N = 32000 the lists
// were the largest part of what the engine touches at random; with 16-bit rows, no
// mirror table and rebuilds that keep the persisting pairs, cachegrind counted half the
// last-level read misses with a 4 MB cache.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "enskog/core/error.hpp"
#include "enskog/core/huge_page_allocator.hpp"
#include "enskog/serial/checkpoint.hpp"

namespace enskog {

template <class Index>
class NeighborLists {
 public:
  static constexpr std::uint32_t per_line = 64 / sizeof(Index);

  NeighborLists() = default;
  // n empty rows with room for at least `room` entries each, `spare` of them kept free.
  NeighborLists(std::size_t n, std::uint32_t room, std::uint32_t spare)
      : counts_(n, 0), capacity_(lines_for(room + spare) * per_line), spare_(spare) {
    entries_.assign(n * capacity_, 0);
  }

  [[nodiscard]] Index* row(std::uint32_t i) { return &entries_[std::size_t{i} * capacity_]; }
  [[nodiscard]] const Index* row(std::uint32_t i) const { return &entries_[std::size_t{i} * capacity_]; }
  [[nodiscard]] std::uint32_t count(std::uint32_t i) const { return counts_[i]; }
  [[nodiscard]] std::uint32_t capacity() const { return capacity_; }
  [[nodiscard]] const std::vector<std::uint32_t>& counts() const { return counts_; }

  // Starts loading row i (its start and its end, mostly one line).
  void prefetch(std::uint32_t i) const {
    __builtin_prefetch(row(i));
    __builtin_prefetch(row(i) + counts_[i]);
  }

  void add_pair(std::uint32_t i, std::uint32_t j) {
    if (std::max(counts_[i], counts_[j]) + spare_ >= capacity_) grow();
    row(i)[counts_[i]++] = static_cast<Index>(j);
    row(j)[counts_[j]++] = static_cast<Index>(i);
  }

  // Row i becomes `now`: i leaves the rows of `leaving` (in the old row, not in `now`)
  // and joins those of `arriving` (in `now`, not in the old row). The other rows keep
  // their order but for the holes of leaving entries, which their last entries fill.
  void replace_row(std::uint32_t i, std::span<const std::uint32_t> now, std::span<const std::uint32_t> leaving,
                   std::span<const std::uint32_t> arriving) {
    for (const std::uint32_t j : leaving) {
      Index* row_j = row(j);
      const std::uint32_t last_j = --counts_[j];
      // i is in j's row; if not before last_j, it is at last_j and moves onto itself.
      *std::find(row_j, row_j + last_j, static_cast<Index>(i)) = row_j[last_j];
    }
    auto fullest = static_cast<std::uint32_t>(now.size());
    for (const std::uint32_t j : arriving) fullest = std::max(fullest, counts_[j] + 1);
    while (fullest + spare_ > capacity_) grow();
    for (const std::uint32_t j : arriving) row(j)[counts_[j]++] = static_cast<Index>(i);
    std::transform(now.begin(), now.end(), row(i), [](std::uint32_t j) { return static_cast<Index>(j); });
    counts_[i] = static_cast<std::uint32_t>(now.size());
  }

  void save(CheckpointWriter& out) const {
    out.put(capacity_);
    out.put(counts_);
    out.put(entries_);
  }
  // Entries must name particles below `size` (the padding entry `size` is allowed too).
  void restore(CheckpointReader& in, std::size_t size) {
    in.get(capacity_);
    if (capacity_ == 0 || capacity_ % per_line != 0 || capacity_ <= spare_) {
      in.fail("the neighbour-list room is not a whole number of cache lines");
    }
    in.get_sized(counts_, size, "the neighbour counts");
    in.get_sized(entries_, size * capacity_, "the neighbour lists");
    for (const auto c : counts_) {
      if (c + spare_ > capacity_) in.fail("a neighbour count exceeds the list room");
    }
    for (const Index e : entries_) {
      if (e > size) in.fail("a neighbour is out of range");
    }
    // Symmetric, as every update assumes (a removal looks for i in j's row).
    for (std::uint32_t i = 0; i < size; ++i) {
      for (std::uint32_t a = 0; a < counts_[i]; ++a) {
        const std::uint32_t j = row(i)[a];
        if (j == i || j >= size ||
            std::find(row(j), row(j) + counts_[j], static_cast<Index>(i)) == row(j) + counts_[j]) {
          in.fail("the neighbour lists are not symmetric");
        }
      }
    }
  }

 private:
  static std::uint32_t lines_for(std::uint32_t entries) { return (entries + per_line - 1) / per_line; }

  void grow() {
    const std::uint32_t grown = capacity_ + per_line;
    if (grown > 65536) throw Error("hard-sphere engine: more than 65535 neighbours in one list (run.skin too large?)");
    decltype(entries_) wider(counts_.size() * grown, 0);
    for (std::size_t i = 0; i < counts_.size(); ++i) {
      std::copy_n(&entries_[i * capacity_], counts_[i], &wider[i * grown]);
    }
    entries_ = std::move(wider);
    capacity_ = grown;
  }

  std::vector<Index, HugePageAllocator<Index>> entries_;
  std::vector<std::uint32_t> counts_;
  std::uint32_t capacity_ = 0;
  std::uint32_t spare_ = 0;
};

}  // namespace enskog

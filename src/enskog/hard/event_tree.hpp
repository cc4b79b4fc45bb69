// The event calendar of the event-driven engine: each particle has one pending event
// (single-event scheme), and a 4-ary tournament tree over the particles keeps
// the earliest. Setting a particle's event time walks one leaf-to-root path, taking the
// minimum of four siblings at each level (the four share one cache line), so an update
// costs log4 N cache lines where a binary tree or heap costs log2 N; the next event is
// the root. Stale events need no removal: the engine recognises them by collision
// counters.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "enskog/core/huge_page_allocator.hpp"

namespace enskog {

class EventTree {
 public:
  explicit EventTree(std::size_t n = 0) { reset(n); }

  void reset(std::size_t n) {
    // Node counts from the leaves (n) up to the root (1), each level a quarter (rounded
    // up) of the one below; a level is stored with room for four children per parent,
    // padded with never-events, so every sibling group is whole and 64-byte aligned.
    std::vector<std::size_t> counts{std::max<std::size_t>(n, 1)};
    while (counts.back() > 1) counts.push_back((counts.back() + 3) / 4);
    std::reverse(counts.begin(), counts.end());  // root first
    counts_ = counts;
    levels_.assign(counts.size(), 0);
    std::size_t offset = 4;  // the root's group
    for (std::size_t level = 1; level < counts.size(); ++level) {
      levels_[level] = offset;
      offset += 4 * counts[level - 1];
    }
    nodes_.assign(offset, Node{never_time(), 0});
    for (std::size_t i = 0; i < counts.back(); ++i) leaf(i).index = static_cast<std::uint32_t>(i);
    rebuild();
  }

  void set(std::size_t i, double time) {
    leaf(i).time = time;
    std::size_t p = i;
    for (std::size_t level = levels_.size() - 1; level > 0; --level) {
      p >>= 2U;
      Node& parent = nodes_[levels_[level - 1] + p];
      const Node winner = earliest(&nodes_[levels_[level] + 4 * p]);
      // An unchanged winner leaves every ancestor unchanged too.
      if (winner.index == parent.index && winner.time == parent.time) return;
      parent = winner;
    }
  }
  // Sets every time at once and rebuilds in O(N) (after a global change of the events).
  template <class TimeOf>
  void set_all(std::size_t n, TimeOf time_of) {
    for (std::size_t i = 0; i < n; ++i) leaf(i).time = time_of(i);
    rebuild();
  }

  [[nodiscard]] std::size_t next() const { return nodes_[0].index; }
  [[nodiscard]] double next_time() const { return nodes_[0].time; }
  [[nodiscard]] double time(std::size_t i) const { return nodes_[levels_.back() + i].time; }

 private:
  struct alignas(16) Node {
    double time;
    std::uint32_t index;
  };
  static constexpr double never_time() { return std::numeric_limits<double>::infinity(); }
  Node& leaf(std::size_t i) { return nodes_[levels_.back() + i]; }
  // The earliest of four siblings; ties go to the leftmost, so simultaneous events are
  // taken in a fixed order.
  static Node earliest(const Node* c) {
    const Node& a = c[1].time < c[0].time ? c[1] : c[0];
    const Node& b = c[3].time < c[2].time ? c[3] : c[2];
    return b.time < a.time ? b : a;
  }
  void rebuild() {
    for (std::size_t level = levels_.size() - 1; level > 0; --level) {
      for (std::size_t p = 0; p < counts_[level - 1]; ++p) {
        nodes_[levels_[level - 1] + p] = earliest(&nodes_[levels_[level] + 4 * p]);
      }
    }
  }

  std::vector<std::size_t> levels_;  // offset of each level, root first
  std::vector<std::size_t> counts_;  // nodes in use on each level
  std::vector<Node, HugePageAllocator<Node>> nodes_;
};

}  // namespace enskog

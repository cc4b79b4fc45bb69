// The event calendar of the event-driven engine: each particle has one pending event
// (single-event scheme), and a complete binary tournament tree over the particles keeps
// the earliest. Setting a particle's event time walks one leaf-to-root path (log2 N
// pairwise minima, no branches on the data, siblings adjacent in memory); the next
// event is the root. For N up to 10^6 this beats a heap with position tracking and
// needs no invalidation of its own: stale events are recognised by collision counters.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace enskog {

class EventTree {
 public:
  explicit EventTree(std::size_t n = 0) { reset(n); }

  void reset(std::size_t n) {
    leaves_ = std::bit_ceil(std::max<std::size_t>(n, 2));
    nodes_.assign(2 * leaves_, Node{std::numeric_limits<double>::infinity(), 0});
    for (std::size_t i = 0; i < leaves_; ++i) nodes_[leaves_ + i].index = static_cast<std::uint32_t>(i);
    for (std::size_t k = leaves_ - 1; k >= 1; --k) nodes_[k] = earlier(nodes_[2 * k], nodes_[2 * k + 1]);
  }

  void set(std::size_t i, double time) {
    std::size_t k = leaves_ + i;
    nodes_[k].time = time;
    for (k >>= 1U; k >= 1; k >>= 1U) nodes_[k] = earlier(nodes_[2 * k], nodes_[2 * k + 1]);
  }
  // Sets every time at once and rebuilds in O(N) (after a global change of the events).
  template <class TimeOf>
  void set_all(std::size_t n, TimeOf time_of) {
    for (std::size_t i = 0; i < n; ++i) nodes_[leaves_ + i].time = time_of(i);
    for (std::size_t k = leaves_ - 1; k >= 1; --k) nodes_[k] = earlier(nodes_[2 * k], nodes_[2 * k + 1]);
  }

  [[nodiscard]] std::size_t next() const { return nodes_[1].index; }
  [[nodiscard]] double next_time() const { return nodes_[1].time; }
  [[nodiscard]] double time(std::size_t i) const { return nodes_[leaves_ + i].time; }

 private:
  struct Node {
    double time;
    std::uint32_t index;
  };
  // Ties go to the left child, so the order of simultaneous events is deterministic.
  static Node earlier(const Node& a, const Node& b) { return b.time < a.time ? b : a; }

  std::size_t leaves_ = 0;
  std::vector<Node> nodes_;
};

}  // namespace enskog

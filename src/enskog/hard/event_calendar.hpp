// The event calendar of the event-driven engine: one pending event per particle
// (single-event scheme) in a bounded priority queue after Paul (J. Comput. Phys. 221,
// 615, 2007). Time is cut into buckets. Future events are appended unsorted to the bucket
// of their time (a ring of buckets; those beyond the ring wait in an overflow list that
// is looked at once per turn of the ring). When the current bucket is used up the next
// one is sorted, and events that arrive for the current bucket after that go into a small
// binary heap beside it. Setting an event is then mostly an append, where a tree over all
// N particles walks log N scattered nodes (a 4-ary tournament tree took 20 % of the
// engine's time at N = 32000, measured with perf).
//
// A bucket holds particle indices alone (4 bytes where an entry with its time took 16:
// the buckets are written once and read once, and at N = 32000 their stream of lines
// was most of the calendar's time and pushed the particles out of the cache). Entries
// are never removed: an entry is current while its particle's time is still the one it
// was filed with (for a bucket: a time in that bucket), and stale ones are dropped when
// they come up. Two entries that both pass stand for the same event, the particle's
// pending one, so either may be taken: taking it sets the particle's event again. The
// order is by time, then by particle index, so simultaneous events are taken in a fixed
// order. An entry's bucket is floor((t - origin) * (1 / width)), computed the same way
// everywhere, so that round-off can never put a later time into an earlier bucket. The
// width follows the event rate: after each turn of the ring it is re-chosen if a bucket
// held on average more than four times, or less than a quarter of, the entries aimed at
// (16 to 256, growing with N).
//
// Each particle's pending time is stored beside a payload of the caller's (the engine's
// event: partner and its collision count), so that taking an event reads one line for
// both.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace enskog {

struct NoPayload {};

template <class Payload = NoPayload>
class EventCalendar {
 public:
  explicit EventCalendar(std::size_t n = 0) { reset(n); }

  // n particles, every event `never`.
  void reset(std::size_t n) {
    slots_.assign(n, Slot{never_time(), Payload{}});
    // Larger systems take larger buckets: fewer of them, so that the tails being appended
    // to stay in cache (measured at N = 500 and 32000 with bench/bench_edmd.cpp).
    per_bucket_ = std::clamp(static_cast<double>(n) / 128.0, 16.0, 256.0);
    std::size_t ring = 64;
    while (static_cast<double>(ring) < 8.0 * static_cast<double>(n) / per_bucket_) ring *= 2;
    buckets_.assign(ring, {});
    rebuild(1.0);
  }

  void set(std::size_t i, double time, const Payload& payload = Payload{}) {
    slots_[i] = Slot{time, payload};
    file(Entry{time, static_cast<std::uint32_t>(i)});
  }

  // Sets every time at once (after a global change of the events). time_of(i) may read
  // time(i), the old time.
  template <class TimeOf>
  void set_all(std::size_t n, TimeOf time_of) {
    for (std::size_t i = 0; i < n; ++i) slots_[i].time = time_of(i);
    rebuild(0.0);
  }
  // The same with the payloads (a restart).
  template <class TimeOf, class PayloadOf>
  void set_all(std::size_t n, TimeOf time_of, PayloadOf payload_of) {
    for (std::size_t i = 0; i < n; ++i) slots_[i] = Slot{time_of(i), payload_of(i)};
    rebuild(0.0);
  }

  // The earliest event: its time (never when there is none) and particle.
  struct Upcoming {
    double time;
    std::size_t particle;
  };
  [[nodiscard]] Upcoming upcoming() {
    settle();
    return {top_.time, top_.particle};
  }
  [[nodiscard]] double time(std::size_t i) const { return slots_[i].time; }
  [[nodiscard]] const Payload& payload(std::size_t i) const { return slots_[i].payload; }
  // A guess at the particle of the event `ahead` places after the earliest one, for
  // prefetching: the entry that far down the current bucket's sorted run (it may be
  // stale, or a heap entry may come first); the particle count where the run is too short.
  [[nodiscard]] std::size_t probable(std::size_t ahead) const {
    const std::size_t at = run_at_ + ahead;
    return at < run_.size() ? run_[at].particle : slots_.size();
  }
  void prefetch_slot(std::size_t i) const { __builtin_prefetch(&slots_[i]); }

 private:
  struct Entry {
    double time;
    std::uint32_t particle;
  };
  static constexpr std::size_t overloaded = 4096;  // heap entries
  static constexpr double never_time() { return std::numeric_limits<double>::infinity(); }
  // The order of events: by time, ties by particle index.
  static bool earlier(const Entry& a, const Entry& b) {
    return a.time < b.time || (a.time == b.time && a.particle < b.particle);
  }
  // The same as types, so that sort and the heap inline them; the heap's puts the
  // earliest on top.
  struct Earlier {
    bool operator()(const Entry& a, const Entry& b) const { return earlier(a, b); }
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const { return earlier(b, a); }
  };
  [[nodiscard]] bool current(const Entry& e) const { return slots_[e.particle].time == e.time; }
  [[nodiscard]] double bucket_of(double time) const { return std::floor((time - origin_) * per_width_); }
  [[nodiscard]] std::size_t ring() const { return buckets_.size(); }

  // Where an entry goes: the heap (its bucket is the current one or earlier: the entries
  // that arrive after their bucket was sorted), a bucket of the ring, or the overflow;
  // `never` goes nowhere.
  void file(const Entry& e) {
    if (!(e.time < never_time())) return;
    const double bucket = bucket_of(e.time);
    if (bucket <= static_cast<double>(bucket_)) {
      heap_.push_back(e);
      std::push_heap(heap_.begin(), heap_.end(), Later{});
      ++load_;
    } else if (bucket < static_cast<double>(bucket_ + ring())) {
      buckets_[static_cast<std::size_t>(bucket) & (ring() - 1)].push_back(e.particle);
      ++pending_;
    } else {
      overflow_.push_back(e);
    }
  }

  // Finds the earliest current entry, top_: the first of the sorted run of the current
  // bucket or the top of the heap, dropping stale ones; moves on to the next bucket while
  // both are used up.
  void settle() {
    for (;;) {
      while (run_at_ < run_.size() && !current(run_[run_at_])) ++run_at_;
      while (!heap_.empty() && !current(heap_.front())) {
        std::pop_heap(heap_.begin(), heap_.end(), Later{});
        heap_.pop_back();
      }
      if (heap_.size() > overloaded) {
        rebuild(0.125 * width_);  // far too wide buckets (the width chosen before any event)
        continue;
      }
      const bool in_run = run_at_ < run_.size();
      if (in_run || !heap_.empty()) {
        top_ = !in_run                                                  ? heap_.front()
               : heap_.empty() || earlier(run_[run_at_], heap_.front()) ? run_[run_at_]
                                                                        : heap_.front();
        return;
      }
      if (pending_ == 0) {
        if (overflow_.empty()) {
          top_ = Entry{never_time(), 0};
          return;
        }
        rebuild(width_);  // nothing within the ring: start it at the earliest event
        continue;
      }
      advance();
    }
  }

  void advance() {
    ++bucket_;
    if (bucket_ % ring() == 0) {
      // A turn of the ring: re-choose the width if the buckets were far from per_bucket_,
      // else let the overflow's entries that now fall within the ring into it.
      const double mean = static_cast<double>(load_) / static_cast<double>(ring());
      if (mean > 4.0 * per_bucket_ || mean < 0.25 * per_bucket_) {
        rebuild(width_ * per_bucket_ / std::max(mean, 0.125 * per_bucket_));
        return;
      }
      load_ = 0;
      std::vector<Entry> waiting;
      waiting.swap(overflow_);
      for (const Entry& e : waiting) {
        if (current(e)) file(e);
      }
    }
    // The next bucket, sorted once (cheaper than a heap push and pop per entry): its
    // particles whose time is still in it.
    auto& b = buckets_[bucket_ & (ring() - 1)];
    pending_ -= b.size();
    load_ += b.size();
    run_.clear();
    run_at_ = 0;
    const auto here = static_cast<double>(bucket_);
    for (const std::uint32_t i : b) {
      const double time = slots_[i].time;
      if (bucket_of(time) == here) run_.push_back(Entry{time, i});
    }
    sort_run(here);
    b.clear();
  }

  // Sorts run_, the entries of bucket `here`, by time and index. A comparison sort of a
  // few hundred entries mispredicts about half its comparisons (std::sort was 8 % of the
  // engine at N = 32000, phi = 0.45); instead the entries are dealt into sub-buckets of
  // their time, two to four for each entry, in order (a counting sort, no comparisons), and
  // an insertion sort puts the few that share a sub-bucket in order. The sub-bucket is a
  // non-decreasing function of the time, so the dealt entries are nearly in order; the
  // insertion sort makes the order exact whatever the dealing. Many entries in one
  // sub-bucket (equal times, say) would make it slow: those buckets take std::sort.
  void sort_run(double here) {
    const std::size_t n = run_.size();
    if (n > 16) {
      std::size_t bins = 32;
      while (bins < 2 * n) bins *= 2;
      const auto scale = static_cast<double>(bins);
      sub_.resize(n);
      sub_count_.assign(bins + 1, 0);
      for (std::size_t k = 0; k < n; ++k) {
        // (t - origin) / width lies in [here, here + 1) as the bucket was chosen; the
        // compiler may fuse this product and difference, which puts f a hair outside
        // [0, scale) at the edges: the clamp keeps the index in range, and the index
        // stays a non-decreasing function of t either way.
        const double f = ((run_[k].time - origin_) * per_width_ - here) * scale;
        const auto s = static_cast<std::uint32_t>(std::clamp(f, 0.0, scale - 1.0));
        sub_[k] = s;
        ++sub_count_[s + 1];
      }
      if (*std::max_element(sub_count_.begin(), sub_count_.end()) > 16) {
        std::sort(run_.begin(), run_.end(), Earlier{});
        return;
      }
      for (std::size_t s = 1; s <= bins; ++s) sub_count_[s] += sub_count_[s - 1];
      dealt_.resize(n);
      for (std::size_t k = 0; k < n; ++k) dealt_[sub_count_[sub_[k]]++] = run_[k];
      run_.swap(dealt_);
    }
    for (std::size_t k = 1; k < n; ++k) {
      const Entry e = run_[k];
      std::size_t at = k;
      for (; at > 0 && earlier(e, run_[at - 1]); --at) run_[at] = run_[at - 1];
      run_[at] = e;
    }
  }

  // Files every particle's event afresh from its slot, with buckets of the given width (0:
  // estimated from the spread of the times), bucket 0 starting at the earliest event.
  void rebuild(double width) {
    double earliest = never_time();
    double sum = 0.0;
    std::size_t finite = 0;
    for (const Slot& slot : slots_) {
      const double t = slot.time;
      if (t < never_time()) {
        earliest = std::min(earliest, t);
        sum += t;
        ++finite;
      }
    }
    if (finite == 0) earliest = 0.0;
    if (!(width > 0.0 && std::isfinite(width))) {
      const double spread = finite > 0 ? sum / static_cast<double>(finite) - earliest : 0.0;
      width = spread > 0.0 ? 2.0 * spread * per_bucket_ / static_cast<double>(finite) : 1.0;
    }
    width_ = width;
    per_width_ = 1.0 / width;
    origin_ = earliest;
    bucket_ = 0;
    heap_.clear();
    run_.clear();
    run_at_ = 0;
    overflow_.clear();
    for (auto& b : buckets_) b.clear();
    pending_ = 0;
    load_ = 0;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      file(Entry{slots_[i].time, static_cast<std::uint32_t>(i)});
    }
  }

  double per_bucket_ = 16.0;  // the mean entries per bucket aimed at
  struct Slot {
    double time;
    [[no_unique_address]] Payload payload;
  };
  std::vector<Slot> slots_;                     // each particle's pending time and payload
  std::vector<Entry> run_;                      // the current bucket's entries, sorted; run_at_ is the next
  std::vector<Entry> dealt_;                    // scratch of sort_run: the entries dealt into sub-buckets,
  std::vector<std::uint32_t> sub_, sub_count_;  // each entry's sub-bucket, where each begins
  std::size_t run_at_ = 0;
  std::vector<Entry> heap_;  // entries filed into the current bucket after it was sorted
  Entry top_{never_time(), 0};
  std::vector<std::vector<std::uint32_t>> buckets_;  // particle indices; a power of two of them
  std::vector<Entry> overflow_;
  double width_ = 1.0;
  double per_width_ = 1.0;   // 1 / width_: buckets are numbered by this product alone
  double origin_ = 0.0;      // start of bucket 0
  std::size_t bucket_ = 0;   // the current bucket, counted from the last rebuild
  std::size_t pending_ = 0;  // entries waiting in the ring's buckets
  std::size_t load_ = 0;     // entries that came into the heap in this turn of the ring
};

}  // namespace enskog

// Static, deterministic work sharing: [0, n) split into one contiguous chunk per
// thread; per-chunk results are combined by the caller in chunk order, so sums do not
// depend on scheduling. One thread runs inline, without an OpenMP region.
#pragma once

#include <omp.h>

#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace enskog {

// Chunk k of `chunks` over [0, n).
inline std::size_t chunk_edge(std::size_t n, int chunks, int k) {
  return n * static_cast<std::size_t>(k) / static_cast<std::size_t>(chunks);
}

// The calling thread's place in its OpenMP team: a team of one outside any region.
struct TeamPlace {
  int size;
  int me;
};
inline TeamPlace team_place() {
#ifdef _OPENMP
  return {omp_get_num_threads(), omp_get_thread_num()};
#else
  return {1, 0};
#endif
}

template <class Body>
void for_each_chunk(std::size_t n, int threads, Body&& body) {
  if (threads <= 1) {
    body(std::size_t{0}, n, 0);
    return;
  }
#pragma omp parallel for schedule(static, 1) num_threads(threads)
  for (int k = 0; k < threads; ++k) body(chunk_edge(n, threads, k), chunk_edge(n, threads, k + 1), k);
}

// for_each_chunk(first), then for_each_chunk(second) over the same chunks, in one
// parallel region with a barrier between (second may read what any chunk's first wrote):
// the threads meet at a barrier instead of ending one region and starting another. A
// team smaller than asked still runs every chunk.
template <class First, class Second>
void for_each_chunk_then(std::size_t n, int threads, First&& first, Second&& second) {
  if (threads <= 1) {
    first(std::size_t{0}, n, 0);
    second(std::size_t{0}, n, 0);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const auto [team, me] = team_place();
    for (int k = me; k < threads; k += team) first(chunk_edge(n, threads, k), chunk_edge(n, threads, k + 1), k);
#pragma omp barrier
    for (int k = me; k < threads; k += team) second(chunk_edge(n, threads, k), chunk_edge(n, threads, k + 1), k);
  }
}

// A barrier for a team that meets thousands of times a second (the soft engine's step):
// the threads spin instead of sleeping in the kernel (libgomp's barrier ends in a futex
// wake, a system call: 1 us on a VM with the Meltdown mitigation). Each thread counts its
// arrivals in a cache line of its own and waits for the others' counts: an arrival is a
// plain store, which the core's store buffer takes without stopping, where an atomic add
// to a shared counter must first fetch the line from the core that added last. A thread
// may wait for some of the team only (arrive, then await). One that has spun for long
// yields its core, so a team larger than the machine still moves on.
class SpinBarrier {
 public:
  explicit SpinBarrier(int count) : arrivals_(static_cast<std::size_t>(count)) {}
  // Thread `me` (0 .. count - 1, each thread its own) arrives, and waits for all.
  void wait(int me) {
    arrive(me);
    await(0, size(), me, arrivals(me));
  }
  // The pieces, for a team whose threads wait for fewer than all: each thread arrives
  // once for each meeting, and may then await some of the others.
  void arrive(int me) {
    auto& mine = arrivals_[static_cast<std::size_t>(me)].count;
    mine.store(mine.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }
  [[nodiscard]] unsigned arrivals(int me) const {
    return arrivals_[static_cast<std::size_t>(me)].count.load(std::memory_order_relaxed);
  }
  // Waits until each thread of [first, last) but `me` has arrived at least `count` times.
  void await(int first, int last, int me, unsigned count) const {
    for (int other = first; other < last; ++other) {
      if (other == me) continue;
      const auto& theirs = arrivals_[static_cast<std::size_t>(other)].count;
      // A thread may be arrivals ahead; the difference, not the order of the counts,
      // survives their wrapping.
      for (int spins = 0; static_cast<int>(theirs.load(std::memory_order_acquire) - count) < 0; ++spins) {
        if (spins < 4096) {
#if defined(__x86_64__) || defined(__i386__)
          __builtin_ia32_pause();
#endif
        } else {
          std::this_thread::yield();
        }
      }
    }
  }
  [[nodiscard]] int size() const { return static_cast<int>(arrivals_.size()); }

 private:
  struct alignas(64) Arrivals {
    std::atomic<unsigned> count{0};
  };
  std::vector<Arrivals> arrivals_;
};

// One thread's share of a team's work over `chunks` chunks (with_team): its chunks, the
// team's meetings, and whether it leads (does the team's serial parts between meetings).
class TeamShare {
 public:
  TeamShare(int chunks, int team, int me, SpinBarrier* barrier)
      : chunks_(chunks), team_(team), me_(me), barrier_(barrier) {}
  // A thread working alone through one chunk.
  static TeamShare alone() { return {1, 1, 0, nullptr}; }
  [[nodiscard]] int chunks() const { return chunks_; }
  [[nodiscard]] bool leads() const { return me_ == 0; }
  // body(begin, end, k) for each of this thread's chunks k of [0, n).
  template <class Body>
  void for_my_chunks(std::size_t n, Body&& body) const {
    for (int k = me_; k < chunks_; k += team_) body(chunk_edge(n, chunks_, k), chunk_edge(n, chunks_, k + 1), k);
  }
  // Waits for the whole team: what any thread wrote before is seen by all after.
  void meet() const {
    if (team_ <= 1) return;
    if (barrier_ != nullptr) {
      barrier_->wait(me_);
    } else {
#pragma omp barrier
    }
  }

 private:
  int chunks_, team_, me_;
  SpinBarrier* barrier_;
};

// Runs body(const TeamShare&) on each thread of one parallel region of `chunks` threads
// (inline on one, without a region), for work of several passes with meetings between:
// one region in place of a region a pass. The team meets at a SpinBarrier where each
// thread has a core (a libgomp barrier ends in a futex wake, a system call), else at
// libgomp's; a team smaller than asked still runs every chunk. omp_get_num_procs is a
// system call: once a call here.
template <class Body>
void with_team(int chunks, Body&& body) {
  if (chunks <= 1) {
    body(TeamShare::alone());
    return;
  }
  SpinBarrier barrier(chunks);
  const bool spin = chunks <= omp_get_num_procs();
#pragma omp parallel num_threads(chunks)
  {
    const auto [team, me] = team_place();
    body(TeamShare(chunks, team, me, spin && team == chunks ? &barrier : nullptr));
  }
}

}  // namespace enskog

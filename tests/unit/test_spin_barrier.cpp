// The soft engine's spin barrier: no thread leaves a meeting before every thread it
// waits for has arrived, and what they wrote before arriving is seen after it; the same
// for the meetings where a thread waits for the threads before it only, or where one
// thread goes on alone and the others wait for it.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "enskog/core/parallel.hpp"

namespace enskog {
namespace {

// Many meetings on two threads; more threads than this VM's two cores spin a while
// before they yield, so fewer there.
int rounds(int threads) { return threads <= 2 ? 20000 : 500; }

// Runs body(me) on `threads` threads and joins them.
template <class Body>
void on_threads(int threads, Body body) {
  std::vector<std::thread> team;
  for (int me = 0; me < threads; ++me) team.emplace_back(body, me);
  for (auto& t : team) t.join();
}

TEST(SpinBarrier, EachThreadSeesWhatAllWroteBeforeTheMeeting) {
  for (const int threads : {2, 3, 4}) {
    SpinBarrier barrier(threads);
    std::vector<int> written(static_cast<std::size_t>(threads), -1);  // plain ints: the barrier orders them
    std::vector<int> stale(static_cast<std::size_t>(threads), 0);
    on_threads(threads, [&](int me) {
      for (int r = 0; r < rounds(threads); ++r) {
        written[static_cast<std::size_t>(me)] = r;
        barrier.wait(me);
        for (const int w : written) stale[static_cast<std::size_t>(me)] += w != r ? 1 : 0;
        barrier.wait(me);  // nobody writes the next round before all have read this one
      }
    });
    for (int me = 0; me < threads; ++me) EXPECT_EQ(stale[static_cast<std::size_t>(me)], 0) << threads << " threads";
  }
}

TEST(SpinBarrier, WaitingForTheThreadsBeforeAndForOneThread) {
  for (const int threads : {2, 3, 4}) {
    SpinBarrier barrier(threads);
    std::vector<int> written(static_cast<std::size_t>(threads), -1);
    int leader_word = -1;
    std::vector<int> stale(static_cast<std::size_t>(threads), 0);
    on_threads(threads, [&](int me) {
      auto& my_stale = stale[static_cast<std::size_t>(me)];
      for (int r = 0; r < rounds(threads); ++r) {
        written[static_cast<std::size_t>(me)] = r;
        // Each thread waits for those before it only.
        barrier.arrive(me);
        barrier.await(0, me, me, barrier.arrivals(me));
        for (int t = 0; t < me; ++t) my_stale += written[static_cast<std::size_t>(t)] < r ? 1 : 0;
        // Thread 0 waits for all, writes alone, and the others wait for it.
        if (me == 0) {
          barrier.await(1, threads, 0, barrier.arrivals(0) + 1);
          for (const int w : written) my_stale += w != r ? 1 : 0;
          leader_word = r;
          barrier.arrive(0);
        } else {
          barrier.arrive(me);
          barrier.await(0, 1, me, barrier.arrivals(me));
          my_stale += leader_word != r ? 1 : 0;
        }
        barrier.wait(me);  // nobody writes the next round before all have read this one
      }
    });
    for (int me = 0; me < threads; ++me) EXPECT_EQ(stale[static_cast<std::size_t>(me)], 0) << threads << " threads";
  }
}

}  // namespace
}  // namespace enskog

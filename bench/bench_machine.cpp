// What this machine's two cores cost each other: the round trip of one cache line between
// a thread on CPU 0 and one on CPU 1, each spinning on it. Two threads of the soft engine
// meet at four spin barriers a step and share the lines at their chunks' edges, so their
// speed-up follows this latency (a VM's two vCPUs may sit in one core complex or in two),
// which two independent one-thread runs do not see. bench/speed_goals.sh prints it beside
// two threads / one.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdint>
#include <thread>

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

namespace {

#ifdef __linux__
bool pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}
#endif

void BM_CoreRoundTrip(benchmark::State& state) {
#ifdef __linux__
  if (std::thread::hardware_concurrency() < 2) {
    state.SkipWithError("needs two CPUs");
    return;
  }
  // Odd values are CPU 0's pings, even ones CPU 1's answers; 0 tells CPU 1 to stop.
  alignas(64) std::atomic<std::uint64_t> line{2};
  bool partner_pinned = true;
  std::thread partner([&] {
    partner_pinned = pin_to(1);
    for (std::uint64_t seen = 2;;) {
      std::uint64_t now = line.load(std::memory_order_acquire);
      while (now == seen) now = line.load(std::memory_order_acquire);
      if (now == 0) return;
      seen = now + 1;
      line.store(seen, std::memory_order_release);
    }
  });
  const bool pinned = pin_to(0);
  std::uint64_t ping = 1;
  for (auto _ : state) {
    line.store(ping, std::memory_order_release);
    while (line.load(std::memory_order_acquire) != ping + 1) {
    }
    ping += 2;
  }
  line.store(0, std::memory_order_release);
  partner.join();
  if (!pinned || !partner_pinned) state.SkipWithError("could not pin the threads to CPUs 0 and 1");
#else
  state.SkipWithError("pins threads with Linux's affinity calls");
#endif
}
BENCHMARK(BM_CoreRoundTrip)->Unit(benchmark::kNanosecond)->UseRealTime();

}  // namespace

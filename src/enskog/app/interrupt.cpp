#include "enskog/app/interrupt.hpp"

#include <signal.h>

#include <atomic>
#include <cstring>

namespace enskog {

namespace {

std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_signal(int sig) {
  int none = 0;
  if (!received.compare_exchange_strong(none, sig)) {
    // A second signal: stop now.
    ::signal(sig, SIG_DFL);
    ::raise(sig);
  }
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

int pending_interrupt() { return received.load(std::memory_order_relaxed); }

void request_interrupt(int signal) { received.store(signal, std::memory_order_relaxed); }

void clear_interrupt() { received.store(0, std::memory_order_relaxed); }

RunInterrupted::RunInterrupted(int signal, const std::filesystem::path& dir)
    : Error(std::string("interrupted by ") +
            (signal == SIGINT    ? "SIGINT"
             : signal == SIGTERM ? "SIGTERM"
                                 : "a signal") +
            "; checkpoint written to " + (dir / "checkpoint.bin").string() + "\ncontinue with: enskog run --resume " +
            dir.string()),
      signal_(signal) {}

}  // namespace enskog

// SIGINT / SIGTERM during `enskog run`: the handler only records the signal (an
// async-signal-safe atomic); the run loops poll it once per sample, write a checkpoint
// there and stop with RunInterrupted. A second signal while the first is pending ends
// the process at once (the default action). Without install_interrupt_handlers (sweeps,
// tests) nothing changes.
#pragma once

#include <filesystem>

#include "enskog/core/error.hpp"

namespace enskog {

void install_interrupt_handlers();
// The signal received and not yet handled, or 0.
int pending_interrupt();
// For an embedding that catches signals itself (the Python module): ask the running loops
// to stop as if the signal had arrived, and forget a handled one before the next run.
void request_interrupt(int signal);
void clear_interrupt();

// Thrown by a run loop after it wrote the checkpoint a signal asked for.
class RunInterrupted : public Error {
 public:
  RunInterrupted(int signal, const std::filesystem::path& dir);
  [[nodiscard]] int signal() const { return signal_; }
  // 128 + the signal number, as a shell reports a process the signal ended.
  [[nodiscard]] int exit_status() const { return 128 + signal_; }

 private:
  int signal_;
};

}  // namespace enskog

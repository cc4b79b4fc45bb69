// A one-line progress report on a terminal (step, simulated time, ETA, current y),
// redrawn at most a few times per second; silent when disabled.
#pragma once

#include <chrono>
#include <cstdint>

namespace enskog {

class Progress {
 public:
  Progress(bool enabled, std::uint64_t total_steps);
  void update(std::uint64_t step, double time, double y);
  void finish();

 private:
  bool enabled_;
  std::uint64_t total_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace enskog

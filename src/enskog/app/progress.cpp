#include "enskog/app/progress.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace enskog {

Progress::Progress(bool enabled, std::uint64_t total_steps)
    : enabled_(enabled), total_(total_steps), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(std::uint64_t step, double time, double y) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(250) && step < total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = total_ > 0 ? static_cast<double>(step) / static_cast<double>(total_) : 1.0;
  const double eta = frac > 0.0 ? elapsed * (1.0 - frac) / frac : 0.0;
  fmt::print(stderr, "\rstep {}/{} ({:.0f}%)  t = {:.3f}  y = {:.4f}  ETA {:.0f} s   ", step, total_, 100.0 * frac,
             time, y, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_) fmt::print(stderr, "\n");
}

}  // namespace enskog

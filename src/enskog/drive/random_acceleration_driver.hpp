// Random acceleration (eq 26): every step each particle gets v += a R u dt with R
// uniform in [-1, 1) and u a random unit vector; the total momentum the kicks add is
// removed. The kicks do not depend on the velocities, so the soft engine takes them
// from velocity_kicks() and adds them in its next pass over the particles.
//
// The paper does not say how a is chosen. If no amplitude is given, it is tuned from the
// energy balance of windows of tune_window steps (tune()) from the first step to the
// last: while measuring too, by steps that shrink as the pooled span grows, so that the
// mean T lands on the target instead of carrying the noise of the equilibration's
// estimate. summary.json reports how far it moved while measuring.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "enskog/core/xoshiro_lanes.hpp"
#include "enskog/drive/driver.hpp"

namespace enskog {

struct RandomAccelerationSettings {
  double temperature = 1.0;
  std::optional<double> amplitude;   // fixed a; tuned when absent
  double initial_amplitude = 1.0;    // starting guess for tuning
  std::uint64_t tune_window = 2000;  // steps averaged per tuning update
  std::uint64_t seed = 0;
};

class RandomAccelerationDriver final : public Driver {
 public:
  explicit RandomAccelerationDriver(const RandomAccelerationSettings& settings);

  void apply(System& system, double dt, double kinetic_energy) override;
  const VelocityKicks* velocity_kicks(const System& system, double dt, double kinetic_energy) override;
  std::size_t plan_kick_parts(std::size_t n, int chunks) override;
  void draw_kick_part(std::size_t part) override;
  void kicks_applied(const System& system, double velocity_dot_kick) override;
  void end_equilibration() override;
  [[nodiscard]] nlohmann::json describe() const override;
  void save_state(CheckpointWriter& out) const override;
  void restore_state(CheckpointReader& in) override;
  [[nodiscard]] double amplitude() const { return amplitude_; }

 private:
  void tune(std::size_t n, double dt, double mass, double kinetic_energy, bool sheared);
  // Draws this step's kicks into kicks_ (momentum removed) and, while tuning, counts
  // their own energy, m/2 sum |dv|^2, into the input; kicks_applied adds the cross term
  // m sum v . dv once the kicks are added (its mean is zero, but not its noise, which
  // would blur the energy balance the tuning reads).
  void draw_kicks(const System& system, double dt, double kinetic_energy);
  // Splits the rows of n particles' kicks into parts of whole groups of rows_per_sum
  // rows, each beginning near one of `chunks` equal chunks.
  void plan(std::size_t n, int chunks);

 private:
  RandomAccelerationSettings settings_;
  double amplitude_;
  bool tuning_;
  XoshiroLanes rng_;
  double window_sum_ = 0.0;
  std::uint64_t window_steps_ = 0;
  static constexpr std::uint64_t fast_updates = 5;  // from one window each; then pooled
  static constexpr double max_step = 2.0;           // most a fast update may change a by
  static constexpr double max_pooled_step = 1.2;    // and a pooled one
  std::uint64_t updates_ = 0;
  double window_input_ = 0.0;  // energy the kicks added in this window
  double window_start_energy_ = 0.0;
  double window_t15_ = 0.0;  // sum of T^(3/2) over the window's actions
  // Every window's loss and sum of T^(3/2) since the fast updates; the first dropped_
  // are no longer pooled, span_ holds the sums of the others.
  std::vector<double> window_losses_, window_t15s_;
  std::size_t dropped_ = 0;
  double span_loss_ = 0.0;
  double span_t15_ = 0.0;
  double amplitude_at_measurement_ = 0.0;
  VelocityKicks kicks_;
  // The next kicks' rows in parts, each drawn from the lanes jumped to its first row, and
  // its kicks' sums; lane k's R^2 summed over the g-th group of rows is group_square_[16 g
  // + k]; the lanes after the last row.
  struct KickPart {
    std::size_t first_row = 0, end_row = 0;
    XoshiroJump to_first;
    std::array<std::int64_t, 3> sum{};
    bool drawn = false;
  };
  std::size_t planned_n_ = 0;
  int planned_chunks_ = 0;
  std::vector<KickPart> parts_;
  std::vector<float> group_square_;
  XoshiroLanes after_parts_;
};

}  // namespace enskog

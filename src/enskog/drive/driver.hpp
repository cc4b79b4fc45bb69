// A driver keeps a granular gas at its target temperature by acting on the velocities
// at the end of every time step (eqs 24-26). Drivers are selected by name through the
// registry (drive/registry.hpp); a new driver is a new file plus one registration line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "enskog/core/system.hpp"
#include "enskog/serial/checkpoint.hpp"

namespace enskog {

// One velocity change per particle, scale dv_i - mean: three arrays (of at least the
// system's size; the entries past it are zero) in units of scale, and their mean, which
// whoever adds the kicks subtracts (a pass of its own less). The dv_i are integers
// (fixed point, 32 bits): half what doubles would make the pass read, and their sums, of
// which the mean is made, are exact.
struct VelocityKicks {
  std::vector<std::int32_t> dvx, dvy, dvz;
  double scale = 1.0;
  double mean_x = 0.0, mean_y = 0.0, mean_z = 0.0;
};

class Driver {
 public:
  virtual ~Driver() = default;
  // Called after the second half kick; kinetic_energy is that of the velocities now.
  virtual void apply(System& system, double dt, double kinetic_energy) = 0;
  // A driver whose action this step is only a common factor on all velocities returns
  // it here (and must then do exactly that in apply); the engine then folds the factor
  // into its next pass over the particles instead of calling apply. Others return none.
  [[nodiscard]] virtual std::optional<double> velocity_scale(std::size_t /*n*/, double /*kinetic_energy*/) const {
    return std::nullopt;
  }
  // A driver whose action this step is v_i += dv_i - mean, with kicks that do not depend
  // on the velocities, draws them here (and apply must then do exactly that);
  // the engine adds them in its next pass over the particles instead of calling apply,
  // as it folds a rescale. Others return nullptr. kinetic_energy is that of the
  // velocities before the kicks.
  [[nodiscard]] virtual const VelocityKicks* velocity_kicks(const System& /*system*/, double /*dt*/,
                                                            double /*kinetic_energy*/) {
    return nullptr;
  }
  // Such a driver may let the engine draw its next kicks ahead, in parts, on the engine's
  // threads: plan_kick_parts says how many parts (0: none), each beginning near one of
  // `chunks` equal chunks of the n particles, and forgets any part drawn before; the
  // engine then calls draw_kick_part for some or all of them before the next
  // velocity_kicks, which draws the others and adds up all: the bits of a draw there.
  // Parts are independent and may run at once, on any threads, but each overwrites the
  // arrays the last velocity_kicks returned: only once those kicks are added, and never
  // beside velocity_kicks, apply or restore_state.
  [[nodiscard]] virtual std::size_t plan_kick_parts(std::size_t /*n*/, int /*chunks*/) { return 0; }
  virtual void draw_kick_part(std::size_t /*part*/) {}
  // Called by the engine once it has added the kicks of velocity_kicks to velocities v,
  // with the sum over particles of v . (dv - mean) (v before the kicks): with
  // m/2 sum |dv - mean|^2 it is the energy the kicks put in.
  virtual void kicks_applied(const System& /*system*/, double /*velocity_dot_kick*/) {}
  // Called once when the measured part of the run begins (tuning drivers freeze here).
  virtual void end_equilibration() {}
  // Everything that changes during a run (a tuned amplitude, tuning sums, a random
  // generator), for checkpoints; restore_state reads back what save_state wrote, into a
  // driver built from the same settings. A driver without such state keeps the defaults.
  virtual void save_state(CheckpointWriter& /*out*/) const {}
  virtual void restore_state(CheckpointReader& /*in*/) {}
  // Name and parameters (as used, after any tuning) for summary.json.
  [[nodiscard]] virtual nlohmann::json describe() const = 0;
};

}  // namespace enskog

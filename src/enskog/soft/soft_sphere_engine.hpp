// The time-driven soft-sphere engine: velocity Verlet over the one pair loop, with a
// Verlet neighbour list and a driver. half_kick_and_drift() and after_drift() read as the
// list of what happens in one time step; on several threads team_steps() runs the same
// pieces in one parallel region. ARCHITECTURE.md describes the data flow.
//
// To save passes over memory, the second half kick and a driver that only rescales or
// only adds kicks are not written back at once: they stay pending and are folded into
// the next step's drift loop, which then does v = s (v + h F) + dv + h F in one go
// (bit-identical to doing the updates in turn where there are no kicks). advance(k) runs k steps that way and leaves
// the velocities synchronised at the end, as does step(); between calls the state is always a plain velocity-Verlet
// state.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "enskog/contact/normal_contact_law.hpp"
#include "enskog/core/system.hpp"
#include "enskog/drive/driver.hpp"
#include "enskog/neighbor/verlet_list.hpp"
#include "enskog/soft/pair_forces.hpp"

namespace enskog {

struct SoftEngineSettings {
  double dt = 1e-4;
  double skin = 0.1;  // Verlet skin, in length units (`enskog run` takes soft_default_skin(phi))
  int threads = 1;
  bool sort_by_cell = true;
  // advance() stops at the first step whose largest overlap exceeds this (length units)
  // or whose kinetic energy is not finite: instability() then says when and why.
  double max_overlap = std::numeric_limits<double>::infinity();
  // On two or more threads, run the steps in one team that meets at spin barriers (when
  // there is a core per thread, no shear and a driver that only rescales or adds kicks);
  // false: a parallel region per loop, as on one thread. The same bits either way.
  bool team = true;
  // The team only where OpenMP counts a core for each thread; false: on fewer cores too,
  // where a thread that waits for a descheduled one spins and then yields (slow: for
  // tests of teams larger than the machine).
  bool team_needs_a_core_each = true;
  // Where a thread's chunk holds at most this many particles, the drift zeroes each force
  // as it reads it for the last time, for the pair loop to add the new one to; above, the
  // pair loop clears its block first, a pass of its own, which is then faster: it leaves
  // the forces in the core's cache for the loop (measured on AMD EPYC, Zen 5:
  // docs/performance-history.md). The same bits either way.
  std::size_t drift_zeroes_forces_up_to = 16384;
};

// The step where a run went unstable: an overlap beyond SoftEngineSettings::max_overlap,
// or a non-finite kinetic energy (a NaN anywhere in the positions or velocities reaches
// it within a step).
struct SoftInstability {
  bool found = false;
  double time = 0.0;
  double overlap = 0.0;  // the step's largest overlap, length units
  bool non_finite = false;
};

class SoftSphereEngine {
 public:
  // Builds the neighbour list and evaluates the initial forces.
  SoftSphereEngine(System& system, const NormalContactLaw& law, const SoftEngineSettings& settings, Driver& driver);

  void step() { advance(1); }
  // k steps; velocities are synchronised (full-step, driver applied) on return.
  void advance(std::uint64_t k);

  // The pair sums of the last step (with its stress tensors and dissipation).
  [[nodiscard]] const PairSums& pair_sums() const { return pair_sums_; }
  [[nodiscard]] const SoftInstability& instability() const { return instability_; }
  [[nodiscard]] std::uint64_t steps() const { return steps_; }
  [[nodiscard]] const VerletList& neighbors() const { return neighbors_; }
  // The engine's own state between two advance() calls (the System's particles, forces
  // included, are saved by the caller), for checkpoints: an engine built on the restored
  // System and given this continues bit for bit as the one that saved it.
  void save_state(CheckpointWriter& out) const;
  void restore_state(CheckpointReader& in);

 private:
  // The steps on two or more threads, up to k of them, in one team; returns how many it
  // finished. It stops early after an unstable step, or after the drift of a step whose
  // list must be rebuilt (that step is then the caller's to finish: after_drift), or after
  // a step whose driver acted on synchronised velocities; `stop` says which.
  enum class TeamStop { finished, unstable, list_build, driver };
  std::uint64_t team_steps(std::uint64_t k, TeamStop& stop);
  [[nodiscard]] bool team_usable() const;
  bool after_drift(bool with_stress);         // the rest of a step: list, forces, driver; true if unstable
  bool end_step();                            // energy, driver, clock, stability check; true if unstable
  void half_kick_and_drift();                 // also finishes a pending kick and scale
  void prepare_drift();                       // the drift's factors, from what is pending
  void drift_chunk(int chunk);                // the drift of one chunk of the particles
  bool rebuild_due(double& farthest2) const;  // from the chunks' farthest displacements
  void finish_drift();                        // hands on the kicks' work, clears what was pending
  void update_neighbors_if_needed();
  // forces_zeroed: the drift has zeroed the forces (drift_zeroes_forces_), the pair loop
  // need not.
  void compute_forces(bool with_stress, bool forces_zeroed);
  void measure_half_kicked_energy();  // kinetic energy of v + h F, without storing it
  void drive();                       // a pure rescale or pure kicks stay pending; others act now
  void synchronize();                 // writes a pending kick, scale and kicks into v
  void report_kick_work();            // hands the kicks' sum of v . dv to the driver

  System& system_;
  NormalContactLaw law_;
  SoftEngineSettings settings_;
  Driver& driver_;
  VerletList neighbors_;
  PairForces forces_;
  PairSums pair_sums_;
  SoftInstability instability_;
  double kinetic_energy_ = 0.0;
  bool needs_rebuild_ = false;                    // set by the drift loop
  bool kick_pending_ = false;                     // v lacks the second half kick h F ...
  double pending_scale_ = 1.0;                    // ... and then the driver's factor
  const VelocityKicks* pending_kicks_ = nullptr;  // ... and then the driver's kicks
  double max_displacement_ = 0.0;                 // farthest any particle is from where the list was built
  double drift_hp_ = 0.0, drift_scale_ = 1.0;     // this step's drift: v = s (v + hp F) + kicks + h F
  const VelocityKicks* drift_kicks_ = nullptr;    // ... with these kicks
  double drift_limit_ = 0.0;                      // ... and the displacement that calls for a list build
  int chunks_;                                    // the particles' chunks: one per thread asked for
  std::vector<double> chunk_moved2_;              // one per chunk: the farthest squared, of its particles
  std::vector<double> chunk_work_;                // one per chunk: sum of v . dv of the kicks it added
  bool drift_zeroes_forces_;                      // SoftEngineSettings::drift_zeroes_forces_up_to, for this size
  bool driver_folds_ = true;                      // the driver has only rescaled or kicked so far
  std::uint64_t steps_ = 0;
};

}  // namespace enskog

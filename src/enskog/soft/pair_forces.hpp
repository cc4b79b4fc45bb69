// The one pair loop of the soft-sphere engine: one pass over the half Verlet list that
// evaluates the contact law for each pair in range, accumulates the forces and, in the
// same pass, the virial sums the pressure observers need (eqs 27-28).
//
// Threads each own a contiguous block of particles and walk their own rows. A pair whose
// partner j lies in a later block is not written there; its force goes to a small
// per-thread buffer that j's owner adds after all threads are done. The store is sorted
// by cell, so such pairs are few, but each costs several pairs' time (it reads, and
// defers to, lines another core writes), and the half list puts all of them in the
// earlier blocks: the blocks are cut where the rows' work, a pair counted once and such a
// pair cross_pair_weight times, is shared equally (cut again for each new list, from its
// rows alone). Sums are combined in thread order, so results are deterministic for a
// given thread count.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "enskog/contact/normal_contact_law.hpp"
#include "enskog/core/system.hpp"
#include "enskog/core/vec3.hpp"
#include "enskog/neighbor/verlet_list.hpp"
#include "enskog/soft/pair_sums.hpp"

namespace enskog {

// A force on j found by the owner of i, for j's owner to add: -scale (dx, dy, dz), worked
// out there as the owner of j does for the pairs of its own block (the same roundings).
struct DeferredForce {
  std::uint32_t j;
  double scale, dx, dy, dz;
};

class PairForces {
 public:
  explicit PairForces(int threads = 1);

  // Overwrites the forces in system.particles and returns the pair sums. The forces of a
  // thread's block of rows are final once the block's pairs are done (the half list holds
  // each pair under the lower index; a partner in a later block gets its share deferred to
  // that block's owner), so each block then sums |v + kick F|^2, the kinetic energy the
  // integrator needs after its half kick (kick = dt / 2m), while v and F are in cache.
  // Without with_stress the stress tensors, the dissipation and the potential stay zero.
  // Only the list's first `bands` bands are read: the caller vouches that the others hold
  // no pair within range (VerletList::bands_in_reach); the result is the same bit for bit.
  // forces_zeroed: the caller has set every force to zero already (the engine's drift
  // does, as it reads them for the last time), so the blocks do not clear theirs.
  PairSums compute(System& system, const VerletList& list, const NormalContactLaw& law, double kick = 0.0,
                   bool with_stress = true, std::size_t bands = VerletList::bands, bool forces_zeroed = false);
  [[nodiscard]] int threads() const { return threads_; }
  // Where block k of threads() begins (k = threads(): the end), once prepare() or
  // compute() has seen the list.
  [[nodiscard]] std::size_t block_begin(int k) const { return edges_[static_cast<std::size_t>(k)]; }

  // compute() in pieces, for a caller that runs the threads itself (SoftSphereEngine's
  // team): prepare() once; pairs(k, bands) for each chunk k of threads() over the
  // particles; deferred(k) for each chunk once pairs(0 .. k - 1) are done (a block's
  // deferred forces come from earlier blocks only, and pairs(m) writes the forces of
  // block m alone, so deferred(k) may run beside pairs(m > k)); once all are done, sum().
  // The same bits as compute(). The system, list and law must outlive the pieces.
  void prepare(System& system, const VerletList& list, const NormalContactLaw& law, double kick, bool with_stress,
               bool forces_zeroed = false);
  void pairs(int chunk, std::size_t bands);
  void deferred(int chunk);
  [[nodiscard]] PairSums sum() const;

  // What a pair with j in a later block counts for: 4 puts the cut at 0.470 N for two
  // threads at N = 32 000, phi = 0.54, the fastest of the cuts 0.45, 0.47 and 0.50 N
  // tried there (AMD EPYC; 1 gives 0.481 N).
  static constexpr double cross_pair_weight = 4.0;

 private:
  struct Job {
    System* system = nullptr;
    const VerletList* list = nullptr;
    const NormalContactLaw* law = nullptr;
    double kick = 0.0;
    bool with_stress = true;
    bool forces_zeroed = false;
    std::array<Vec3, 27> shifts{};
    std::array<double, 27> vx_shifts{};
    double range2 = 0.0;
  };
  // The blocks' edges for the job's list and system (equal work, see above).
  void cut_blocks();

  int threads_;
  std::vector<std::size_t> edges_;                      // threads_ + 1 block edges
  std::uint64_t edges_generation_ = ~std::uint64_t{0};  // of the list they were cut for (none yet)
  Job job_;
  std::vector<std::vector<DeferredForce>> deferred_;  // one per thread
  std::vector<PairSums> partial_;                     // one per thread
  std::vector<double> row_work_;                      // scratch of cut_blocks: each row's work
};

}  // namespace enskog

// The one pair loop of the soft-sphere engine. On one thread it is a single pass over
// the Verlet list. On several it runs in two passes: a read-only search for the pairs
// inside the interaction range (threaded over
// rows; at T = 1 only a few per cent of listed pairs touch), then the contact law on
// those pairs alone, which accumulates forces and, in the same pass, the virial sums
// the pressure observers need (eqs 27-28). Both visit pairs in list order, so the
// forces do not depend on the thread count or on scheduling.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "enskog/contact/normal_contact_law.hpp"
#include "enskog/core/system.hpp"
#include "enskog/neighbor/verlet_list.hpp"

namespace enskog {

struct PairSums {
  double virial_contact = 0.0;   // sum over pairs of F_contact . r_ij
  double virial_cohesive = 0.0;  // sum over pairs of F_vdW . r_ij (negative)
  double potential = 0.0;        // spring + vdW potential energy
  double max_overlap = 0.0;
  std::size_t contacts = 0;
};

class PairForces {
 public:
  explicit PairForces(int threads = 1);

  // Overwrites the forces in system.particles and returns the pair sums.
  PairSums compute(System& system, const VerletList& list, const NormalContactLaw& law);
  [[nodiscard]] int threads() const { return threads_; }

 private:
  struct InRange {
    std::uint32_t i;
    std::uint32_t entry;  // the Verlet-list entry: j and shift code
  };
  void zero_forces(Particles& p) const;
  void split_rows(const VerletList& list);
  void find_pairs_in_range(const System& system, const VerletList& list, double range);

  int threads_;
  std::vector<std::vector<InRange>> in_range_;  // one per thread, concatenated in order
  std::vector<std::size_t> row_split_;  // rows of each thread's search share
  std::size_t split_for_build_ = std::numeric_limits<std::size_t>::max();
};

}  // namespace enskog

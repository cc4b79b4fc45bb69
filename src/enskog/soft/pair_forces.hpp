// The one pair loop of the soft-sphere engine: it walks the Verlet list, evaluates the
// contact law for each pair in range, accumulates the forces and, in the same pass,
// the virial sums that the pressure observers need (eqs 27-28).
#pragma once

#include <cstddef>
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
  int threads_;
  // Per-thread force buffers for threads > 0, reduced in thread order so the result
  // does not depend on scheduling.
  std::vector<std::vector<double>> buffers_;
};

}  // namespace enskog

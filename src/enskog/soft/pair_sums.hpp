// The sums of one pass of the soft-sphere pair loop (PairForces::compute), as a plain
// type of its own so that measure/ reads them without the pair loop.
#pragma once

#include <cstddef>

#include "enskog/core/symmetric_tensor.hpp"

namespace enskog {

struct PairSums {
  double virial_contact = 0.0;   // sum over pairs of F_contact . r_ij
  double virial_cohesive = 0.0;  // sum over pairs of F_vdW . r_ij (negative)
  // The same sums as tensors, sum of r_ij,a F_ij,b: their traces are the two virials.
  SymmetricTensor stress_contact{};
  SymmetricTensor stress_cohesive{};
  double dissipation = 0.0;  // power the dashpots take from the particles (>= 0)
  double potential = 0.0;    // spring + vdW potential energy (with the stress only)
  double max_overlap = 0.0;
  std::size_t contacts = 0;
  // Sum over particles of |v + kick F|^2 with the new forces (see compute()).
  double kicked_speed2 = 0.0;
};

}  // namespace enskog

// The O(N^2) reference pair search, kept to test the cell list against (and used for
// boxes too small for a 3x3x3 cell stencil).
#pragma once

#include "enskog/core/system.hpp"
#include "enskog/neighbor/pair_visitor.hpp"

namespace enskog {

void naive_pair_search(const System& system, double cutoff, const PairVisitor& visit);

}  // namespace enskog

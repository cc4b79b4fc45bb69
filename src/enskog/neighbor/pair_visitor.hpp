// The contract shared by the pair searches: each visits every unordered pair (i, j)
// with |r_ij| < cutoff exactly once, as visit(i, j, shift_code), where
// r_ij = r_i - r_j + shift * L. Positions must be wrapped into the box.
#pragma once

#include <cstdint>
#include <functional>

namespace enskog {

using PairVisitor = std::function<void(std::uint32_t i, std::uint32_t j, std::uint32_t shift)>;

}  // namespace enskog

// Mean and standard error of a correlated time series by block averaging
// (Flyvbjerg & Petersen 1989): the series is coarse-grained by successive halving and
// the standard error read off where it stops growing; reported with its block length.
#pragma once

#include <cstddef>
#include <span>

namespace enskog {

struct BlockEstimate {
  double mean = 0.0;
  double stderr_ = 0.0;          // standard error of the mean
  std::size_t block_length = 1;  // samples per block at the chosen level
  std::size_t blocks = 0;
  std::size_t samples = 0;
};

// Levels with fewer than min_blocks blocks are not used; the estimate is the largest
// standard error among the usable levels (conservative when the plateau is noisy).
BlockEstimate block_average(std::span<const double> series, std::size_t min_blocks = 16);

}  // namespace enskog

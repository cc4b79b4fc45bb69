// How a fitted closure is graded against the points it was fitted to: its misfit relative
// to each point, and the verdict. Internal to the reproductions.
#pragma once

#include <cstddef>
#include <span>

#include "enskog/reproduce/report.hpp"

namespace enskog::reproduce::detail {

struct RelativeMisfit {
  double rms = 0.0;          // of |residual_i / y_i| over the points
  double worst = 0.0;        // the largest of them
  std::size_t worst_at = 0;  // at which point
};

// residuals[i] = y[i] - closure at point i; throws Error unless both have the same,
// nonzero size.
RelativeMisfit relative_misfit(std::span<const double> residuals, std::span<const double> y);

// Reproduced where the closure describes its points within their errors (chi^2/dof at
// most 2); partly where it misses but stays within 2 % rms, close enough for a two-fluid
// code; not otherwise.
Verdict closure_verdict(double reduced_chi_squared, double rms_relative);

}  // namespace enskog::reproduce::detail

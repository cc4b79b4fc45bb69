#include "enskog/reproduce/closure_grade.hpp"

#include <fmt/format.h>

#include <cmath>

#include "enskog/core/error.hpp"

namespace enskog::reproduce::detail {

RelativeMisfit relative_misfit(std::span<const double> residuals, std::span<const double> y) {
  if (residuals.empty() || residuals.size() != y.size()) {
    throw Error(fmt::format("relative_misfit: {} residuals for {} points (need the same, at least one)",
                            residuals.size(), y.size()));
  }
  RelativeMisfit m;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double rel = std::abs(residuals[i] / y[i]);
    sum2 += rel * rel;
    if (rel > m.worst) {
      m.worst = rel;
      m.worst_at = i;
    }
  }
  m.rms = std::sqrt(sum2 / static_cast<double>(y.size()));
  return m;
}

Verdict closure_verdict(double reduced_chi_squared, double rms_relative) {
  if (reduced_chi_squared <= 2.0) return Verdict::reproduced;
  return rms_relative <= 0.02 ? Verdict::partly : Verdict::not_reproduced;
}

}  // namespace enskog::reproduce::detail

// A fitted closure's grade: its misfit relative to each point and the verdict drawn from
// that misfit and the fit's chi^2/dof, on residuals whose answers follow by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "enskog/core/error.hpp"
#include "enskog/reproduce/closure_grade.hpp"

namespace enskog::reproduce::detail {
namespace {

TEST(ClosureGrade, MisfitIsRelativeToEachPointWithItsWorst) {
  // Relative misfits 0.01, 0.02 (at index 1, negative) and 0.005 (a point twice as large).
  const std::vector<double> residuals = {0.01, -0.02, 0.01};
  const std::vector<double> y = {1.0, 1.0, 2.0};
  const RelativeMisfit m = relative_misfit(residuals, y);
  EXPECT_DOUBLE_EQ(m.rms, std::sqrt((1e-4 + 4e-4 + 0.25e-4) / 3.0));
  EXPECT_DOUBLE_EQ(m.worst, 0.02);
  EXPECT_EQ(m.worst_at, 1U);
  // A perfect fit misfits nothing; mismatched or empty inputs are refused.
  EXPECT_DOUBLE_EQ(relative_misfit(std::vector<double>{0.0, 0.0}, std::vector<double>{1.0, 3.0}).rms, 0.0);
  EXPECT_THROW(relative_misfit(residuals, std::vector<double>{1.0}), Error);
  EXPECT_THROW(relative_misfit(std::vector<double>{}, std::vector<double>{}), Error);
}

TEST(ClosureGrade, WithinErrorsReproducedWithinTwoPercentPartlyElseNot) {
  EXPECT_EQ(closure_verdict(0.7, 0.05), Verdict::reproduced);  // chi^2 decides first
  EXPECT_EQ(closure_verdict(2.0, 0.05), Verdict::reproduced);  // the bound included
  EXPECT_EQ(closure_verdict(2.01, 0.0199), Verdict::partly);
  EXPECT_EQ(closure_verdict(6.4, 0.02), Verdict::partly);
  EXPECT_EQ(closure_verdict(2.01, 0.0201), Verdict::not_reproduced);
  // A fit without a chi^2 (NaN) is graded by its misfit alone.
  EXPECT_EQ(closure_verdict(std::numeric_limits<double>::quiet_NaN(), 0.01), Verdict::partly);
}

}  // namespace
}  // namespace enskog::reproduce::detail

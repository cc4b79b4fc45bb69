// Block averaging: exact mean, the textbook standard error for uncorrelated data,
// and a larger error for correlated data.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "enskog/measure/block_average.hpp"

namespace enskog {
namespace {

TEST(BlockAverage, UncorrelatedDataGivesSigmaOverRootN) {
  std::mt19937_64 gen(42);
  std::normal_distribution<double> g(3.0, 2.0);
  std::vector<double> x(1 << 16);
  for (auto& v : x) v = g(gen);
  const auto e = block_average(x);
  EXPECT_NEAR(e.mean, 3.0, 4 * 2.0 / std::sqrt(x.size()));
  const double expected = 2.0 / std::sqrt(static_cast<double>(x.size()));
  EXPECT_NEAR(e.stderr_, expected, 0.25 * expected);
  EXPECT_EQ(e.samples, x.size());
}

TEST(BlockAverage, CorrelatedDataHasLargerErrorAndLongerBlocks) {
  // AR(1) with correlation 0.95: the true standard error is sqrt((1+a)/(1-a)) ~ 6.2
  // times the naive one.
  std::mt19937_64 gen(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(1 << 16);
  double v = 0.0;
  for (auto& s : x) s = v = 0.95 * v + g(gen);
  const auto e = block_average(x);
  const double sigma = 1.0 / std::sqrt(1.0 - 0.95 * 0.95);
  const double naive = sigma / std::sqrt(static_cast<double>(x.size()));
  EXPECT_GT(e.stderr_, 4.5 * naive);
  EXPECT_LT(e.stderr_, 9.0 * naive);
  EXPECT_GE(e.block_length, 16U);
}

TEST(BlockAverage, EmptyAndConstant) {
  EXPECT_EQ(block_average(std::vector<double>{}).samples, 0U);
  const auto c = block_average(std::vector<double>(100, 1.5));
  EXPECT_DOUBLE_EQ(c.mean, 1.5);
  EXPECT_DOUBLE_EQ(c.stderr_, 0.0);
}

}  // namespace
}  // namespace enskog

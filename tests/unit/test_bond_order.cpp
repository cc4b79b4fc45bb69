// Bond-orientational order: a perfect FCC crystal has Q6 equal to the value of its twelve
// bond directions, computed here independently by the addition theorem
// (Q6^2 = mean over bond pairs of P6(cos angle)), and every particle crystal-like; an
// ideal gas (uniform random points) has a small Q6 and almost no crystal-like particles.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "enskog/analysis/bond_order.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/rng.hpp"
#include "enskog/init/initial_state.hpp"

namespace {

double legendre6(double x) {
  const double x2 = x * x;
  return (((231.0 * x2 - 315.0) * x2 + 105.0) * x2 - 5.0) / 16.0;
}

// Q6 of the 12 nearest-neighbour directions of FCC, (+-1, +-1, 0) and permutations.
double fcc_q6_by_addition_theorem() {
  std::vector<std::array<double, 3>> bonds;
  for (int axis = 0; axis < 3; ++axis) {
    for (const int a : {-1, 1}) {
      for (const int b : {-1, 1}) {
        std::array<double, 3> u{};
        u[(axis + 1) % 3] = a / std::sqrt(2.0);
        u[(axis + 2) % 3] = b / std::sqrt(2.0);
        bonds.push_back(u);
      }
    }
  }
  double sum = 0.0;
  for (const auto& u : bonds) {
    for (const auto& v : bonds) sum += legendre6(u[0] * v[0] + u[1] * v[1] + u[2] * v[2]);
  }
  return std::sqrt(sum) / static_cast<double>(bonds.size());
}

TEST(BondOrder, PerfectFccHasTheQ6OfItsBondsAndIsAllCrystal) {
  // phi = 0.5: nearest neighbours at 1.14 d, second at 1.61 d, the cutoff 1.4 d between.
  const enskog::System fcc = enskog::make_positions("fcc", 500, 0.5, 2.0, 1);
  const enskog::BondOrder order = enskog::bond_order(fcc);
  const double expected = fcc_q6_by_addition_theorem();
  EXPECT_NEAR(expected, 0.5745, 5e-4);  // the textbook value, as a check of the check
  EXPECT_NEAR(order.q6_global, expected, 1e-12);
  EXPECT_DOUBLE_EQ(order.mean_bonds, 12.0);
  EXPECT_DOUBLE_EQ(order.crystal_fraction, 1.0);
}

TEST(BondOrder, AnIdealGasHasNoOrder) {
  enskog::System gas = enskog::make_positions("fcc", 500, 0.5, 2.0, 1);
  auto rng = enskog::make_rng(7, enskog::RngStream::positions);
  const double length = gas.box.length();
  for (std::size_t i = 0; i < gas.size(); ++i) {
    gas.particles.set_position(
        i, {length * enskog::uniform01(rng), length * enskog::uniform01(rng), length * enskog::uniform01(rng)});
  }
  const enskog::BondOrder order = enskog::bond_order(gas);
  // Bonds per particle of a Poisson gas: n 4/3 pi (1.4 d)^3 = 8 phi 1.4^3.
  EXPECT_NEAR(order.mean_bonds, 8.0 * 0.5 * std::pow(1.4, 3), 0.6);
  EXPECT_LT(order.q6_global, 0.05);
  EXPECT_LT(order.crystal_fraction, 0.02);
}

TEST(BondOrder, ABoxShorterThanTwoCutoffsIsRefused) {
  const enskog::System tiny = enskog::make_positions("fcc", 4, 0.5, 2.0, 1);
  EXPECT_THROW((void)enskog::bond_order(tiny), enskog::Error);
}

}  // namespace

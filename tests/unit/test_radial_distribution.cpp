// The kinetic-theory closures: every g0 against reference/g0_contact.csv (to 1e-6
// relative, the precision of the table), the y of kinetic theory against
// reference/y_kinetic_theory.csv, every analytic derivative against a central finite
// difference, and g0 -> 1 as phi -> 0 for the closures that must.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "../test_support.hpp"
#include "enskog/core/error.hpp"
#include "enskog/theory/radial_distribution.hpp"
#include "enskog/theory/solid_eos.hpp"

namespace enskog::theory {
namespace {

using enskog::testing::ReferenceTable;

// closure name, phi_max used by the table, its column in g0_contact.csv
struct Column {
  std::string closure;
  double phi_max;
  std::string column;
};

const std::vector<Column>& table_columns() {
  static const std::vector<Column> columns = {{"carnahan_starling", 0.0, "g_CS"},
                                              {"hansen_goos", 0.0, "g_HG2016_from_Z"},
                                              {"ma_ahmadi", 0.0, "g_MaAhmadi"},
                                              {"lun_savage", 0.64, "g_LunSavage_pm0p64"},
                                              {"ding_gidaspow", 0.64, "g_DingGidaspow_pm0p64"},
                                              {"sinclair_jackson", 0.64, "g_SinclairJackson_pm0p64"},
                                              {"torquato", 0.0, "g_Torquato1995"}};
  return columns;
}

TEST(RadialDistribution, EveryClosureMatchesTheReferenceTable) {
  const ReferenceTable table("g0_contact.csv");
  const auto& phis = table.column("phi");
  double worst = 0.0;
  for (const auto& c : table_columns()) {
    ClosureParameters p;
    p.phi_max = c.phi_max;
    const auto& expected = table.column(c.column);
    for (std::size_t k = 0; k < phis.size(); ++k) {
      const double g = contact_value(c.closure, phis[k], p).value;
      // The table has 6 decimals: allow that rounding, and 1e-6 relative.
      EXPECT_NEAR(g, expected[k], 1e-6 * expected[k] + 5e-7) << c.closure << " at phi = " << phis[k];
      worst = std::max(worst, std::fabs(g - expected[k]) / expected[k]);
    }
  }
  RecordProperty("worst_relative_difference", ::testing::PrintToString(worst));
}

TEST(RadialDistribution, KineticTheoryYMatchesTheReferenceTable) {
  const ReferenceTable table("y_kinetic_theory.csv");
  const auto& phis = table.column("phi");
  for (std::size_t k = 0; k < phis.size(); ++k) {
    const double phi = phis[k];
    const double g_ma = contact_value("ma_ahmadi", phi).value;
    for (const auto& [e, column] : std::vector<std::pair<double, std::string>>{{1.0, "yKT_MA_e1.0"},
                                                                               {0.95, "yKT_MA_e0.95"},
                                                                               {0.9, "yKT_MA_e0.9"},
                                                                               {0.8, "yKT_MA_e0.8"},
                                                                               {0.7, "yKT_MA_e0.7"}}) {
      EXPECT_NEAR(inelastic_y(phi, g_ma, e), table.column(column)[k], 5e-6 + 1e-6 * table.column(column)[k])
          << column << " at phi = " << phi;
    }
    EXPECT_NEAR(enskog_y(phi, contact_value("carnahan_starling", phi).value), table.column("yKT_CS_e1.0")[k], 6e-6);
    EXPECT_NEAR(carnahan_starling_y(phi), table.column("yKT_CS_e1.0")[k], 6e-6);
    EXPECT_NEAR(hansen_goos_z(phi) - 1.0, table.column("y_HG_exact_e1")[k], 6e-6);
  }
}

TEST(RadialDistribution, DerivativesMatchFiniteDifferences) {
  for (const auto& name : closure_names()) {
    for (const bool mfix : {false, true}) {
      ClosureParameters p;
      p.ma_ahmadi_mfix_coefficient = mfix;
      for (const double phi : {0.05, 0.2, 0.35, 0.45, 0.5, 0.55, 0.6}) {
        const double h = 1e-6;
        const double numeric =
            (contact_value(name, phi + h, p).value - contact_value(name, phi - h, p).value) / (2.0 * h);
        const double analytic = contact_value(name, phi, p).derivative;
        EXPECT_NEAR(analytic, numeric, 1e-6 * std::fabs(numeric) + 1e-7) << name << " at phi = " << phi;
      }
    }
  }
}

TEST(RadialDistribution, DiluteLimitIsOneWhereItMustBe) {
  for (const auto& name :
       {"carnahan_starling", "hansen_goos", "ma_ahmadi", "lun_savage", "torquato", "savage", "sinclair_jackson"}) {
    const double g_small = contact_value(name, 1e-7).value;
    // The cube-root forms approach 1 only as phi^(1/3).
    const double tolerance = std::string(name) == "savage" || std::string(name) == "sinclair_jackson" ? 0.02 : 1e-5;
    EXPECT_NEAR(g_small, 1.0, tolerance) << name;
  }
  // Ding-Gidaspow is 3/5 of Savage, so it tends to 0.6, as published.
  EXPECT_NEAR(contact_value("ding_gidaspow", 1e-9).value, 0.6, 0.01);
}

TEST(RadialDistribution, MfixCoefficientLowersMaAhmadi) {
  ClosureParameters mfix;
  mfix.ma_ahmadi_mfix_coefficient = true;
  const double paper = contact_value("ma_ahmadi", 0.4).value;
  const double coded = contact_value("ma_ahmadi", 0.4, mfix).value;
  // (4.5904 - 4.5094) phi^2 / denominator
  EXPECT_NEAR(paper - coded, 0.081 * 0.16 / std::pow(1.0 - std::pow(0.4 / 0.64356, 3), 0.67802), 1e-12);
}

TEST(RadialDistribution, BadInputIsRefused) {
  EXPECT_THROW((void)contact_value("percus_yevick", 0.3), Error);
  EXPECT_THROW((void)contact_value("ma_ahmadi", 0.7), Error);  // above its phi_max 0.64356
  EXPECT_THROW((void)contact_value("carnahan_starling", 0.0), Error);
  EXPECT_THROW((void)contact_value("carnahan_starling", std::nan("")), Error);
}

}  // namespace
}  // namespace enskog::theory

TEST(SolidEquationOfState, SpeedyFccMatchesTheReferenceTable) {
  const enskog::testing::ReferenceTable table("eos_solid_speedy.csv");
  const auto& phi = table.column("phi");
  ASSERT_GT(phi.size(), 5U);
  for (std::size_t k = 0; k < phi.size(); ++k) {
    EXPECT_NEAR(enskog::theory::speedy_fcc_z(phi[k]), table.column("Z_Speedy_FCC")[k], 1e-5) << phi[k];
  }
}

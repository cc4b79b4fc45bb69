// Weighted power-law least squares (analysis/power_fit): exact recovery of noise-free
// polynomials, the textbook straight-line errors, equal weights = ordinary least squares,
// a Monte-Carlo check that the reported standard errors are the true spread, and every
// input error.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "enskog/analysis/power_fit.hpp"
#include "enskog/core/error.hpp"

namespace enskog::analysis {
namespace {

std::vector<double> linspace(double a, double b, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
  return v;
}

// The key of the enskog::Error that f throws ("" if it throws none).
template <class F>
std::string error_key(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.key();
  }
  return "";
}

TEST(PowerFit, RecoversPaperClosureExactly) {
  // y3 = C3 phi^3 + C4 phi^4 (eq 32), noise-free, non-uniform sigmas.
  const auto phi = linspace(0.05, 0.60, 12);
  std::vector<double> y, sigma;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    y.push_back(-1.7 * std::pow(phi[i], 3) + 0.9 * std::pow(phi[i], 4));
    sigma.push_back(1e-3 * (1.0 + static_cast<double>(i % 3)));
  }
  const auto fit = fit_powers(phi, y, sigma);  // default powers {3, 4}
  ASSERT_EQ(fit.powers, (std::vector<double>{3.0, 4.0}));
  EXPECT_NEAR(fit.coefficients[0], -1.7, 1e-12);
  EXPECT_NEAR(fit.coefficients[1], 0.9, 1e-12);
  for (const double r : fit.residuals) EXPECT_NEAR(r, 0.0, 1e-14);
  EXPECT_LT(fit.chi_squared, 1e-18);
  EXPECT_EQ(fit.degrees_of_freedom, 10u);
  EXPECT_NEAR(evaluate(fit, 0.3), -1.7 * 0.027 + 0.9 * 0.0081, 1e-14);
}

TEST(PowerFit, RecoversGeneralPolynomialInCallerOrder) {
  // y = 2 - 3x + 0.5 x^3 - 0.25 x^4 with the powers given out of order.
  const auto x = linspace(-1.0, 2.0, 15);
  std::vector<double> y, sigma(x.size(), 0.1);
  for (const double v : x) y.push_back(2.0 - 3.0 * v + 0.5 * v * v * v - 0.25 * v * v * v * v);
  const std::vector<double> powers = {3.0, 0.0, 4.0, 1.0};
  const auto fit = fit_powers(x, y, sigma, powers);
  EXPECT_NEAR(fit.coefficients[0], 0.5, 1e-12);
  EXPECT_NEAR(fit.coefficients[1], 2.0, 1e-12);
  EXPECT_NEAR(fit.coefficients[2], -0.25, 1e-12);
  EXPECT_NEAR(fit.coefficients[3], -3.0, 1e-12);
}

TEST(PowerFit, ReorderingPowersPermutesCoefficientsAndCovariance) {
  const auto phi = linspace(0.1, 0.55, 9);
  std::vector<double> y, sigma;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    y.push_back(-std::pow(phi[i], 3) + 0.3 * std::pow(phi[i], 4) + 1e-3 * std::sin(7.0 * i));
    sigma.push_back(1e-3 * (1.0 + 0.1 * i));
  }
  const std::vector<double> p34 = {3.0, 4.0}, p43 = {4.0, 3.0};
  const auto a = fit_powers(phi, y, sigma, p34);
  const auto b = fit_powers(phi, y, sigma, p43);
  EXPECT_NEAR(a.coefficients[0], b.coefficients[1], 1e-10 * std::abs(a.coefficients[0]));
  EXPECT_NEAR(a.coefficients[1], b.coefficients[0], 1e-10 * std::abs(a.coefficients[1]));
  EXPECT_NEAR(a.covariance[0][1], b.covariance[1][0], 1e-9 * std::abs(a.covariance[0][1]));
  EXPECT_NEAR(a.covariance[0][0], b.covariance[1][1], 1e-9 * a.covariance[0][0]);
  EXPECT_NEAR(a.chi_squared, b.chi_squared, 1e-9 * a.chi_squared);
}

TEST(PowerFit, StraightLineMatchesTextbookClosedForm) {
  // Press et al., Numerical Recipes, 3rd ed., sec 15.2, eqs 15.2.4-15.2.10 (also Bevington
  // & Robinson, eqs 6.12 and 6.21-6.22): for y = a + b x with S = sum 1/s^2, Sx = sum x/s^2,
  // Sy = sum y/s^2, Sxx = sum x^2/s^2, Sxy = sum x y/s^2 and Delta = S Sxx - Sx^2,
  //   a = (Sxx Sy - Sx Sxy)/Delta, b = (S Sxy - Sx Sy)/Delta,
  //   sigma_a^2 = Sxx/Delta, sigma_b^2 = S/Delta, Cov(a, b) = -Sx/Delta.
  const std::vector<double> x = {0.1, 0.15, 0.22, 0.3, 0.34, 0.41, 0.5, 0.58};
  const std::vector<double> y = {-0.011, -0.020, -0.034, -0.049, -0.060, -0.070, -0.091, -0.104};
  const std::vector<double> s = {0.002, 0.001, 0.003, 0.002, 0.004, 0.002, 0.005, 0.003};
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = 1.0 / (s[i] * s[i]);
    S += w;
    Sx += w * x[i];
    Sy += w * y[i];
    Sxx += w * x[i] * x[i];
    Sxy += w * x[i] * y[i];
  }
  const double delta = S * Sxx - Sx * Sx;
  const double a = (Sxx * Sy - Sx * Sxy) / delta, b = (S * Sxy - Sx * Sy) / delta;
  double chi2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) chi2 += std::pow((y[i] - a - b * x[i]) / s[i], 2);

  const std::vector<double> powers = {0.0, 1.0};
  const auto fit = fit_powers(x, y, s, powers);
  EXPECT_NEAR(fit.coefficients[0], a, 1e-12 * std::abs(a) + 1e-15);
  EXPECT_NEAR(fit.coefficients[1], b, 1e-12 * std::abs(b));
  EXPECT_NEAR(fit.standard_errors[0], std::sqrt(Sxx / delta), 1e-10 * std::sqrt(Sxx / delta));
  EXPECT_NEAR(fit.standard_errors[1], std::sqrt(S / delta), 1e-10 * std::sqrt(S / delta));
  EXPECT_NEAR(fit.covariance[0][1], -Sx / delta, 1e-10 * std::abs(Sx / delta));
  EXPECT_NEAR(fit.covariance[1][0], -Sx / delta, 1e-10 * std::abs(Sx / delta));
  EXPECT_NEAR(fit.chi_squared, chi2, 1e-9 * chi2);
  EXPECT_EQ(fit.degrees_of_freedom, 6u);
  EXPECT_NEAR(fit.reduced_chi_squared, chi2 / 6.0, 1e-9 * chi2);
  for (int j = 0; j < 2; ++j)
    EXPECT_NEAR(fit.scaled_standard_errors[j], fit.standard_errors[j] * std::sqrt(chi2 / 6.0),
                1e-9 * fit.standard_errors[j]);
}

TEST(PowerFit, EqualSigmasGiveOrdinaryLeastSquares) {
  // Ordinary LS for y = C3 x^3 + C4 x^4 from its 2x2 normal equations (Cramer's rule);
  // with every sigma equal the weighted fit must agree, for any common sigma.
  const auto phi = linspace(0.1, 0.6, 11);
  std::vector<double> y;
  for (std::size_t i = 0; i < phi.size(); ++i)
    y.push_back(-2.0 * std::pow(phi[i], 3) + 1.1 * std::pow(phi[i], 4) + 2e-3 * std::cos(3.0 * i));
  double s66 = 0, s77 = 0, s88 = 0, s3y = 0, s4y = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    const double p3 = std::pow(phi[i], 3), p4 = std::pow(phi[i], 4);
    s66 += p3 * p3;
    s77 += p3 * p4;
    s88 += p4 * p4;
    s3y += p3 * y[i];
    s4y += p4 * y[i];
  }
  const double det = s66 * s88 - s77 * s77;
  const double c3 = (s88 * s3y - s77 * s4y) / det, c4 = (s66 * s4y - s77 * s3y) / det;
  for (const double sig : {1.0, 0.37, 1e-4}) {
    const std::vector<double> sigma(phi.size(), sig);
    const auto fit = fit_powers(phi, y, sigma);
    // Cramer on this mildly ill-conditioned 2x2 loses ~cond digits; the QR fit is the more accurate.
    EXPECT_NEAR(fit.coefficients[0], c3, 1e-8 * std::abs(c3)) << "sigma " << sig;
    EXPECT_NEAR(fit.coefficients[1], c4, 1e-8 * std::abs(c4)) << "sigma " << sig;
    // Absolute errors scale with sigma; scaled errors do not.
    EXPECT_NEAR(fit.standard_errors[0], sig * std::sqrt(s88 / det), 1e-7 * sig * std::sqrt(s88 / det));
  }
  const auto f1 = fit_powers(phi, y, std::vector<double>(phi.size(), 1.0));
  const auto f2 = fit_powers(phi, y, std::vector<double>(phi.size(), 0.01));
  EXPECT_NEAR(f1.scaled_standard_errors[0], f2.scaled_standard_errors[0], 1e-10 * f1.scaled_standard_errors[0]);
  EXPECT_NEAR(f2.standard_errors[1], 0.01 * f1.standard_errors[1], 1e-10 * f2.standard_errors[1]);
}

TEST(PowerFit, WeightEqualsRepeatedPoint) {
  // A point with sigma = 1/sqrt(k) counts like k copies of it with sigma = 1: the weights
  // are 1/sigma^2, not 1/sigma, and they are used.
  const std::vector<double> x = {0.1, 0.2, 0.3, 0.4, 0.5};
  const std::vector<double> y = {0.9, 2.3, 2.8, 4.4, 4.7};
  const std::vector<double> sw = {1.0, 1.0 / std::sqrt(3.0), 1.0, 1.0, 1.0};
  const std::vector<double> xr = {0.1, 0.2, 0.2, 0.2, 0.3, 0.4, 0.5};
  const std::vector<double> yr = {0.9, 2.3, 2.3, 2.3, 2.8, 4.4, 4.7};
  const std::vector<double> powers = {0.0, 1.0};
  const auto weighted = fit_powers(x, y, sw, powers);
  const auto repeated = fit_powers(xr, yr, std::vector<double>(xr.size(), 1.0), powers);
  const auto plain = fit_powers(x, y, std::vector<double>(x.size(), 1.0), powers);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(weighted.coefficients[j], repeated.coefficients[j], 1e-12);
    EXPECT_NEAR(weighted.standard_errors[j], repeated.standard_errors[j], 1e-12);
  }
  EXPECT_NEAR(weighted.chi_squared, repeated.chi_squared, 1e-12);
  EXPECT_GT(std::abs(weighted.coefficients[0] - plain.coefficients[0]), 1e-2);
  EXPECT_GT(std::abs(weighted.coefficients[1] - plain.coefficients[1]), 1e-2);
}

TEST(PowerFit, MonteCarloSpreadMatchesStandardErrors) {
  // 2000 synthetic data sets y = C3 phi^3 + C4 phi^4 + N(0, sigma_i): the spread of the
  // fitted coefficients is the reported standard error (the sample sd of 2000 normal
  // draws has a relative error of 1/sqrt(2 * 2000) = 1.6 %, so 5 % is ~3 of those).
  const auto phi = linspace(0.05, 0.60, 12);
  std::vector<double> sigma, truth;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    sigma.push_back(2e-3 * (1.0 + 0.5 * std::sin(static_cast<double>(i))));
    truth.push_back(-1.5 * std::pow(phi[i], 3) + 0.7 * std::pow(phi[i], 4));
  }
  std::mt19937_64 gen(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  constexpr int kSets = 2000;
  double m0 = 0, m1 = 0, q00 = 0, q11 = 0, q01 = 0, chi2_sum = 0;
  PowerFit fit;
  std::vector<double> y(phi.size());
  for (int s = 0; s < kSets; ++s) {
    for (std::size_t i = 0; i < phi.size(); ++i) y[i] = truth[i] + sigma[i] * normal(gen);
    fit = fit_powers(phi, y, sigma);
    const double d0 = fit.coefficients[0] + 1.5, d1 = fit.coefficients[1] - 0.7;
    m0 += d0;
    m1 += d1;
    q00 += d0 * d0;
    q11 += d1 * d1;
    q01 += d0 * d1;
    chi2_sum += fit.chi_squared;
  }
  m0 /= kSets;
  m1 /= kSets;
  const double n = kSets;
  const double sd0 = std::sqrt((q00 - n * m0 * m0) / (n - 1)), sd1 = std::sqrt((q11 - n * m1 * m1) / (n - 1));
  const double corr = (q01 - n * m0 * m1) / (n - 1) / (sd0 * sd1);
  // The sigmas are fixed, so the reported errors are the same for every data set.
  const double se0 = fit.standard_errors[0], se1 = fit.standard_errors[1];
  EXPECT_NEAR(sd0 / se0, 1.0, 0.05);
  EXPECT_NEAR(sd1 / se1, 1.0, 0.05);
  EXPECT_NEAR(m0, 0.0, 4.0 * se0 / std::sqrt(n));  // unbiased
  EXPECT_NEAR(m1, 0.0, 4.0 * se1 / std::sqrt(n));
  const double rho = fit.covariance[0][1] / (se0 * se1);
  EXPECT_LT(rho, -0.9);  // phi^3 and phi^4 are strongly anti-correlated here
  EXPECT_NEAR(corr, rho, 5.0 * (1.0 - rho * rho) / std::sqrt(n) + 1e-3);
  // <chi^2> = n - m = 10, standard error sqrt(2 * 10 / 2000) = 0.1.
  EXPECT_NEAR(chi2_sum / n, 10.0, 0.5);
}

TEST(PowerFit, JsonHasFormAndAllFields) {
  const auto phi = linspace(0.1, 0.5, 5);
  std::vector<double> y;
  for (const double p : phi) y.push_back(-p * p * p + 0.5 * p * p * p * p);
  const auto fit = fit_powers(phi, y, std::vector<double>(phi.size(), 1e-3));
  const auto j = to_json(fit);
  EXPECT_EQ(j.at("form"), "y3 = C3 phi^3 + C4 phi^4");
  EXPECT_EQ(j.at("powers"), nlohmann::json({3.0, 4.0}));
  EXPECT_NEAR(j.at("coefficients")[0].get<double>(), -1.0, 1e-12);
  EXPECT_NEAR(j.at("coefficients")[1].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(j.at("standard_errors").size(), 2u);
  EXPECT_EQ(j.at("scaled_standard_errors").size(), 2u);
  EXPECT_EQ(j.at("covariance").size(), 2u);
  EXPECT_EQ(j.at("covariance")[0].size(), 2u);
  EXPECT_EQ(j.at("residuals").size(), 5u);
  EXPECT_EQ(j.at("degrees_of_freedom"), 3);
  EXPECT_TRUE(j.at("chi_squared").is_number());
  EXPECT_TRUE(j.at("reduced_chi_squared").is_number());

  const std::vector<double> lin2 = {0.0, 2.0}, lin1 = {0.0, 1.0}, frac = {1.5};
  EXPECT_EQ(form(fit_powers(phi, y, std::vector<double>(5, 1.0), lin2)), "y3 = C0 + C2 phi^2");
  EXPECT_EQ(form(fit_powers(phi, y, std::vector<double>(5, 1.0), lin1), "y", "x"), "y = C0 + C1 x");
  EXPECT_EQ(form(fit_powers(phi, y, std::vector<double>(5, 1.0), frac), "y", "x"), "y = C1.5 x^1.5");

  // n == m: no degrees of freedom, reduced chi^2 NaN, written as null.
  const std::vector<double> two_x = {0.2, 0.4}, two_y = {1.0, 2.0}, two_s = {0.1, 0.1};
  const auto exact = fit_powers(two_x, two_y, two_s, lin1);
  EXPECT_EQ(exact.degrees_of_freedom, 0u);
  EXPECT_TRUE(std::isnan(exact.reduced_chi_squared));
  const auto je = to_json(exact);
  EXPECT_TRUE(je.at("reduced_chi_squared").is_null());
  EXPECT_TRUE(je.at("scaled_standard_errors")[0].is_null());
  EXPECT_NO_THROW((void)je.dump());
}

TEST(PowerFit, RejectsBadInput) {
  const std::vector<double> x = {0.1, 0.2, 0.3, 0.4};
  const std::vector<double> y = {1.0, 2.0, 3.0, 4.0};
  const std::vector<double> s = {0.1, 0.1, 0.1, 0.1};
  const std::vector<double> p = {3.0, 4.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto with = [](std::vector<double> v, std::size_t i, double value) {
    v[i] = value;
    return v;
  };
  // Sanity: the unmodified input fits.
  EXPECT_EQ(error_key([&] { (void)fit_powers(x, y, s, p); }), "");

  // Sizes differ.
  const std::vector<double> y3 = {1.0, 2.0, 3.0}, s5 = {0.1, 0.1, 0.1, 0.1, 0.1};
  EXPECT_EQ(error_key([&] { (void)fit_powers(x, y3, s, p); }), "fit.y");
  EXPECT_EQ(error_key([&] { (void)fit_powers(x, y, s5, p); }), "fit.sigma");
  EXPECT_THROW((void)fit_powers(x, y3, s, p), Error);

  // Fewer points than parameters.
  const std::vector<double> p3 = {0.0, 1.0, 2.0}, x2 = {0.1, 0.2}, y2 = {1.0, 2.0}, s2 = {0.1, 0.1};
  EXPECT_EQ(error_key([&] { (void)fit_powers(x2, y2, s2, p3); }), "fit.x");
  const std::vector<double> none;
  EXPECT_EQ(error_key([&] { (void)fit_powers(none, none, none, p); }), "fit.x");

  // Sigma <= 0 or non-finite.
  for (const double bad : {0.0, -0.1, nan, inf, -inf})
    EXPECT_EQ(error_key([&] { (void)fit_powers(x, y, with(s, 2, bad), p); }), "fit.sigma[2]") << bad;

  // Non-finite data.
  EXPECT_EQ(error_key([&] { (void)fit_powers(with(x, 1, nan), y, s, p); }), "fit.x[1]");
  EXPECT_EQ(error_key([&] { (void)fit_powers(x, with(y, 3, inf), s, p); }), "fit.y[3]");

  // Powers: duplicate, non-finite, empty; x^p non-finite.
  const std::vector<double> dup = {3.0, 4.0, 3.0}, pnan = {3.0, nan}, half = {0.5}, neg = {-1.0};
  EXPECT_EQ(error_key([&] { (void)fit_powers(x, y, s, dup); }), "fit.powers[2]");
  EXPECT_EQ(error_key([&] { (void)fit_powers(x, y, s, pnan); }), "fit.powers[1]");
  EXPECT_EQ(error_key([&] { (void)fit_powers(x, y, s, none); }), "fit.powers");
  EXPECT_EQ(error_key([&] { (void)fit_powers(with(x, 0, -0.1), y, s, half); }), "fit.x[0]");
  EXPECT_EQ(error_key([&] { (void)fit_powers(with(x, 0, 0.0), y, s, neg); }), "fit.x[0]");

  // Singular design: one distinct x for two powers; phi^0 == phi^2 at x = +-1; an all-zero column.
  const std::vector<double> same(4, 0.3), pm1 = {-1.0, 1.0, -1.0, 1.0}, zeros(4, 0.0);
  const std::vector<double> p02 = {0.0, 2.0}, p01 = {0.0, 1.0};
  EXPECT_EQ(error_key([&] { (void)fit_powers(same, y, s, p); }), "fit.powers");
  EXPECT_EQ(error_key([&] { (void)fit_powers(same, y, s, p01); }), "fit.powers");
  EXPECT_EQ(error_key([&] { (void)fit_powers(pm1, y, s, p02); }), "fit.powers");
  EXPECT_EQ(error_key([&] { (void)fit_powers(zeros, y, s, p); }), "fit.powers[0]");
  // ...while two distinct x for two powers is fine.
  EXPECT_EQ(error_key([&] { (void)fit_powers(x2, y2, s2, p); }), "");

  // The message names the key, the value and what is allowed.
  try {
    (void)fit_powers(x, y, with(s, 2, -0.1), p);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fit.sigma[2]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace enskog::analysis

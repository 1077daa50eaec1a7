#include "kin/power_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "kin/error.hpp"

namespace kin {
namespace {

TEST(PowerLaw, RecoversExponentAndPrefactorFromNoisyData) {
  // y = 0.23 I^0.70 (the paper's eq. 6 constants) with 5% log-normal noise over I = 1e-3..1.
  std::mt19937_64 rng(6);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> x, y;
  for (int k = 0; k <= 30; ++k) {
    const double I = std::pow(10.0, -3.0 + 3.0 * k / 30.0);
    x.push_back(I);
    y.push_back(0.23 * std::pow(I, 0.70) * std::exp(noise(rng)));
  }
  const PowerLawFit fit = fit_power_law(x, y);
  EXPECT_NEAR(fit.exponent, 0.70, 4 * fit.exponent_error);
  EXPECT_NEAR(fit.prefactor, 0.23, 4 * fit.prefactor_error);
  // The standard error should match the noise: 0.05 / (spread of log x * sqrt(n)) ~ 0.011.
  EXPECT_GT(fit.exponent_error, 0.004);
  EXPECT_LT(fit.exponent_error, 0.02);
  EXPECT_GT(fit.r_squared, 0.99);
  EXPECT_EQ(fit.points, 31u);
}

TEST(PowerLaw, ExactDataGivesZeroErrors) {
  const std::vector<double> x{1, 2, 4, 8}, y{3, 3 * std::pow(2, -0.5), 3 * std::pow(4, -0.5), 3 * std::pow(8, -0.5)};
  const PowerLawFit fit = fit_power_law(x, y);
  EXPECT_NEAR(fit.exponent, -0.5, 1e-14);
  EXPECT_NEAR(fit.prefactor, 3.0, 1e-13);
  EXPECT_NEAR(fit.exponent_error, 0.0, 1e-12);
}

TEST(PowerLaw, RefusesNonPositiveOrTooFewPoints) {
  EXPECT_THROW(fit_power_law(std::vector<double>{1, 2}, std::vector<double>{1, 2}), Error);
  EXPECT_THROW(fit_power_law(std::vector<double>{1, 2, 3}, std::vector<double>{1, -2, 3}), Error);
}

// Worked by hand in log space: t = ln x = 0, 1, 2, ln y = 0, 1, 3, log errors 1, 1, 1/2, so
// weights 1, 1, 4. S = 6, St = 9, Stt = 17, Sy = 13, Sty = 25, D = S Stt - St^2 = 21:
// n = (S Sty - St Sy) / D = 33/21, ln a = (Stt Sy - St Sty) / D = -4/21, var n = S/D = 2/7,
// var ln a = Stt/D = 17/21; residuals 4/21, -8/21, 1/21, chi^2 = (16 + 64 + 4) / 441 = 4/21.
TEST(PowerLaw, WeightedFitEqualsTheHandComputedOne) {
  const double e = std::exp(1.0);
  const std::vector<double> x{1.0, e, e * e}, y{1.0, e, e * e * e};
  const std::vector<double> error{y[0] * 1.0, y[1] * 1.0, y[2] * 0.5};
  const PowerLawFit fit = fit_power_law(x, y, error);
  EXPECT_NEAR(fit.exponent, 33.0 / 21.0, 1e-14);
  EXPECT_NEAR(fit.prefactor, std::exp(-4.0 / 21.0), 1e-14);
  EXPECT_NEAR(fit.exponent_error, std::sqrt(2.0 / 7.0), 1e-14);
  EXPECT_NEAR(fit.prefactor_error, std::exp(-4.0 / 21.0) * std::sqrt(17.0 / 21.0), 1e-14);
  EXPECT_NEAR(fit.chi_squared, 4.0 / 21.0, 1e-14);
  EXPECT_EQ(fit.error_scale, 1.0);  // chi^2 per degree of freedom 4/21 < 1: no scaling
  EXPECT_EQ(fit.points, 3u);
}

// The same points with equal log errors of 0.1: chi^2 = (1/6) / 0.01 = 50/3 over one degree of
// freedom, so the errors are scaled by sqrt(50/3) and equal the unweighted fit's (whose errors
// come from the residuals): var n = (1/6) / 2 = 1/12.
TEST(PowerLaw, WeightedFitScatteredBeyondItsErrorsScalesThem) {
  const double e = std::exp(1.0);
  const std::vector<double> x{1.0, e, e * e}, y{1.0, e, e * e * e};
  const std::vector<double> error{0.1 * y[0], 0.1 * y[1], 0.1 * y[2]};
  const PowerLawFit w = fit_power_law(x, y, error), u = fit_power_law(x, y);
  EXPECT_NEAR(w.chi_squared, 50.0 / 3.0, 1e-12);
  EXPECT_NEAR(w.error_scale, std::sqrt(50.0 / 3.0), 1e-12);
  EXPECT_NEAR(w.exponent, 1.5, 1e-14);
  EXPECT_NEAR(w.exponent_error, std::sqrt(1.0 / 12.0), 1e-14);
  EXPECT_NEAR(w.exponent_error, u.exponent_error, 1e-14);
  EXPECT_NEAR(w.prefactor_error, u.prefactor_error, 1e-14);
  EXPECT_TRUE(std::isnan(u.chi_squared));
}

TEST(PowerLaw, WeightedFitRefusesAnErrorThatIsNotPositive) {
  const std::vector<double> x{1, 2, 3}, y{1, 2, 3};
  EXPECT_THROW(fit_power_law(x, y, std::vector<double>{0.1, 0.0, 0.1}), Error);
  EXPECT_THROW(fit_power_law(x, y, std::vector<double>{0.1, 0.1, std::nan("")}), Error);
  EXPECT_THROW(fit_power_law(x, y, std::vector<double>{0.1, 0.1}), Error);
}

}  // namespace
}  // namespace kin

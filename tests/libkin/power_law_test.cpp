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

}  // namespace
}  // namespace kin

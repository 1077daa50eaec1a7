#pragma once
// Power laws y = a x^n by least squares on log y against log x (GSL), with the standard
// errors of a and n, and R^2 in log space.
//   Unweighted: the errors from the residuals (each point's scatter taken as the residuals').
//   Weighted by the points' errors e_k: in log space a point's error is e_k / y_k (to first
//   order in e_k / y_k), its weight
//   w_k = (y_k / e_k)^2; the errors of a and n come from the weights (the covariance
//   (X^T W X)^-1), times S = sqrt(chi^2 / (N - 2)) when S > 1 (the Particle Data Group's scale
//   factor: the points scatter more than their errors say, so the law does not hold within them
//   and the weights alone would understate the errors).
#include <cstddef>
#include <limits>
#include <span>

namespace kin {

struct PowerLawFit {
  double prefactor = 0.0;        // a
  double exponent = 0.0;         // n
  double prefactor_error = 0.0;  // standard error of a (a times that of log a)
  double exponent_error = 0.0;   // standard error of n
  double r_squared = 0.0;        // of the log-log fit
  std::size_t points = 0;
  // Weighted fits only (NaN unweighted): sum of w_k residual_k^2 and the factor S applied (1
  // when chi^2 / (N - 2) <= 1).
  double chi_squared = std::numeric_limits<double>::quiet_NaN();
  double error_scale = std::numeric_limits<double>::quiet_NaN();
};

// Throws kin::Error with fewer than 3 points or a non-positive x or y.
PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y);
// The weighted fit; also throws when an error is not positive and finite.
PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y, std::span<const double> y_error);

}  // namespace kin

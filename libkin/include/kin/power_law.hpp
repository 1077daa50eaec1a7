#pragma once
// Power laws y = a x^n by least squares on log y against log x (GSL), with the standard
// errors of a and n from the residuals, and R^2 in log space.
#include <cstddef>
#include <span>

namespace kin {

struct PowerLawFit {
  double prefactor = 0.0;        // a
  double exponent = 0.0;         // n
  double prefactor_error = 0.0;  // standard error of a (a times that of log a)
  double exponent_error = 0.0;   // standard error of n
  double r_squared = 0.0;        // of the log-log fit
  std::size_t points = 0;
};

// Throws kin::Error with fewer than 3 points or a non-positive x or y.
PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y);

}  // namespace kin

#include "kin/power_law.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

struct LogPoints {
  std::vector<double> lx, ly;
};

LogPoints log_points(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw Error("power-law fit: x and y differ in length");
  if (x.size() < 3) throw Error("power-law fit needs at least 3 points, got " + std::to_string(x.size()));
  LogPoints p{std::vector<double>(x.size()), std::vector<double>(y.size())};
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!(x[k] > 0.0) || !(y[k] > 0.0) || !std::isfinite(x[k]) || !std::isfinite(y[k])) {
      throw Error("power-law fit needs positive, finite x and y; point " + std::to_string(k + 1) + " is (" +
                  format_number(x[k]) + ", " + format_number(y[k]) + ")");
    }
    p.lx[k] = std::log(x[k]);
    p.ly[k] = std::log(y[k]);
  }
  if (std::all_of(p.lx.begin(), p.lx.end(), [&](double v) { return v == p.lx[0]; })) {
    throw Error("power-law fit: every x is " + format_number(x[0]) + ": no exponent can be fitted");
  }
  return p;
}

// R^2 of a line c0 + c1 lx through the points, unweighted (how much of log y's spread it takes).
double r_squared(const LogPoints& p, double c0, double c1) {
  double mean = 0.0, total = 0.0, residual = 0.0;
  for (const double v : p.ly) mean += v;
  mean /= static_cast<double>(p.ly.size());
  for (std::size_t k = 0; k < p.ly.size(); ++k) {
    total += (p.ly[k] - mean) * (p.ly[k] - mean);
    const double r = p.ly[k] - (c0 + c1 * p.lx[k]);
    residual += r * r;
  }
  // A fit that failed (NaN coefficients) explains nothing: NaN, never the 1 of a perfect line.
  if (!std::isfinite(residual) || !std::isfinite(total)) return std::numeric_limits<double>::quiet_NaN();
  return total > 0.0 ? 1.0 - residual / total : 1.0;
}

PowerLawFit from_line(const LogPoints& p, double c0, double c1, double cov00, double cov11) {
  PowerLawFit fit;
  fit.prefactor = std::exp(c0);
  fit.exponent = c1;
  fit.prefactor_error = fit.prefactor * std::sqrt(cov00);
  fit.exponent_error = std::sqrt(cov11);
  fit.r_squared = r_squared(p, c0, c1);
  fit.points = p.lx.size();
  return fit;
}

}  // namespace

PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y) {
  const LogPoints p = log_points(x, y);
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
  if (gsl_fit_linear(p.lx.data(), 1, p.ly.data(), 1, p.lx.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq) != 0) {
    throw Error("power-law fit failed (all x equal?)");
  }
  return from_line(p, c0, c1, cov00, cov11);
}

PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y, std::span<const double> y_error) {
  const LogPoints p = log_points(x, y);
  if (y_error.size() != y.size()) throw Error("power-law fit: y and its errors differ in length");
  std::vector<double> w(y.size());
  for (std::size_t k = 0; k < y.size(); ++k) {
    if (!(y_error[k] > 0.0) || !std::isfinite(y_error[k])) {
      throw Error("weighted power-law fit needs positive, finite errors; point " + std::to_string(k + 1) +
                  " has error " + format_number(y_error[k]));
    }
    const double log_error = y_error[k] / y[k];
    w[k] = 1.0 / (log_error * log_error);
  }
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, chi2 = 0;
  if (gsl_fit_wlinear(p.lx.data(), 1, w.data(), 1, p.ly.data(), 1, p.lx.size(), &c0, &c1, &cov00, &cov01, &cov11,
                      &chi2) != 0) {
    throw Error("weighted power-law fit failed");
  }
  const double per_degree = chi2 / static_cast<double>(p.lx.size() - 2);
  const double scale = std::max(1.0, std::sqrt(per_degree));
  PowerLawFit fit = from_line(p, c0, c1, cov00 * scale * scale, cov11 * scale * scale);
  fit.chi_squared = chi2;
  fit.error_scale = scale;
  return fit;
}

}  // namespace kin

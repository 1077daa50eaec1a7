#include "kin/block_average.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "kin/error.hpp"

namespace kin {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> numbers_of(std::span<const double> values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (const double v : values) {
    if (!std::isnan(v)) out.push_back(v);
  }
  return out;
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}
}  // namespace

BlockEstimate block_estimate(std::span<const double> block_values) {
  const std::vector<double> v = numbers_of(block_values);
  BlockEstimate e;
  e.blocks = v.size();
  if (v.empty()) return {kNaN, kNaN, 0};
  e.mean = mean_of(v);
  if (v.size() < 2) {
    e.error = kNaN;
    return e;
  }
  double squares = 0.0;
  for (const double x : v) squares += (x - e.mean) * (x - e.mean);
  const double b = static_cast<double>(v.size());
  e.error = std::sqrt(squares / (b - 1.0) / b);
  return e;
}

std::vector<double> block_means(std::span<const double> series, std::size_t blocks) {
  const std::size_t n = series.size();
  if (blocks == 0 || blocks > n) {
    throw Error("cannot split " + std::to_string(n) + " values into " + std::to_string(blocks) + " blocks");
  }
  std::vector<double> means(blocks);
  for (std::size_t k = 0; k < blocks; ++k) {
    double s = 0.0;
    std::size_t count = 0;
    for (std::size_t i = n * k / blocks; i < n * (k + 1) / blocks; ++i) {
      if (std::isnan(series[i])) continue;
      s += series[i];
      ++count;
    }
    means[k] = count > 0 ? s / static_cast<double>(count) : kNaN;
  }
  return means;
}

double autocorrelation_time(std::span<const double> series) {
  const std::vector<double> v = numbers_of(series);
  const std::size_t n = v.size();
  if (n < 2) return kNaN;
  const double m = mean_of(v);
  auto covariance = [&](std::size_t t) {
    double s = 0.0;
    for (std::size_t i = 0; i + t < n; ++i) s += (v[i] - m) * (v[i + t] - m);
    return s / static_cast<double>(n);
  };
  const double c0 = covariance(0);
  if (!(c0 > 0.0)) return kNaN;
  // Sokal's window: the noise of rho(t) grows with the window, its bias falls; stopping at
  // t >= 5 tau keeps both small for a series many tau long.
  double tau = 0.5;
  for (std::size_t t = 1; t < n; ++t) {
    tau += covariance(t) / c0;
    if (static_cast<double>(t) >= 5.0 * tau) break;
  }
  return tau;
}

}  // namespace kin

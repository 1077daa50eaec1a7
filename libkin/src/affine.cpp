#include "kin/affine.hpp"

#include <cmath>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {
// The mean of the values that are not NaN (0 if there are none: every difference is NaN then).
double mean_of_numbers(std::span<const double> v) {
  double s = 0.0;
  std::size_t n = 0;
  for (const double x : v) {
    if (std::isnan(x)) continue;
    s += x;
    ++n;
  }
  return n == 0 ? 0.0 : s / static_cast<double>(n);
}
}  // namespace

double affine_shear_rate(const Frame& frame) {
  if (const auto rate = frame.meta.number(kAffineShearRateKey)) {
    if (!std::isfinite(*rate)) throw Error(std::string(kAffineShearRateKey) + " is not a finite number");
    return *rate;
  }
  return frame.box.sheared ? frame.box.shear_rate : 0.0;
}

double fit_shear_rate(const Frame& frame) {
  const auto y = frame.real("y");
  const auto vx = frame.real("vx");
  // Grains whose vx is NaN take no part.
  double ym = 0.0, vm = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::isnan(vx[i])) continue;
    ym += y[i];
    vm += vx[i];
    ++n;
  }
  if (n < 2) {
    throw Error("cannot fit a shear rate: the frame has " + std::to_string(n) + " grain" + (n == 1 ? "" : "s") +
                " with a velocity, at least 2 are needed");
  }
  ym /= static_cast<double>(n);
  vm /= static_cast<double>(n);
  double syy = 0.0, syv = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::isnan(vx[i])) continue;
    syy += (y[i] - ym) * (y[i] - ym);
    syv += (y[i] - ym) * (vx[i] - vm);
  }
  if (!(syy > 0.0)) throw Error("cannot fit a shear rate: the grains' y has no spread");
  return syv / syy;
}

void add_nonaffine_velocities(Frame& frame, double shear_rate) {
  frame.box.require_xy_shear();
  const std::size_t n = frame.size();
  const double yc = frame.box.centre()[1];
  const auto vx = frame.real("vx");
  const auto y = frame.real("y");
  // dvx is formed about u0 = 0 first, then its mean (the streaming velocity) taken out.
  auto dvx = frame.add_real("dvx");
  for (std::size_t i = 0; i < n; ++i) dvx[i] = vx[i] - shear_rate * (y[i] - yc);
  const double u0 = mean_of_numbers(dvx);
  for (std::size_t i = 0; i < n; ++i) dvx[i] -= u0;
  const char* names[2][2] = {{"vy", "dvy"}, {"vz", "dvz"}};
  for (int k = 0; k + 1 < frame.dim; ++k) {
    const auto v = frame.real(names[k][0]);
    const double m = mean_of_numbers(v);
    auto d = frame.add_real(names[k][1]);
    for (std::size_t i = 0; i < n; ++i) d[i] = v[i] - m;
  }
}

}  // namespace kin

#include "box_codec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kin::formats {

double encode_exactly(double start, double target, const std::function<double(double)>& decode) {
  if (decode(start) == target) return start;
  double up = start;
  double down = start;
  for (int i = 0; i < 8; ++i) {
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    if (decode(up) == target) return up;
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    if (decode(down) == target) return down;
  }
  return start;
}

double edge_length(double lo, double hi) {
  return encode_exactly(hi - lo, hi, [lo](double length) { return lo + length; });
}

void normalise_2d(Box& box) {
  box.lo[2] = -0.5;
  box.lengths[2] = 1.0;
  box.xz = 0.0;
  box.yz = 0.0;
  box.periodic[2] = true;
}

void box_around_points(Frame& frame) {
  Box& b = frame.box;
  const bool sheared = b.sheared;  // a Lees-Edwards rate the file gave still drives the affine flow
  const double rate = b.shear_rate;
  b = Box{};
  b.periodic = {false, false, false};
  if (sheared) b.set_shear(rate);
  const std::size_t n = frame.size();
  for (int a = 0; a < 3; ++a) {
    const std::string axis(1, "xyz"[a]);
    if (!frame.has(axis)) continue;
    const auto v = frame.real(axis);
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    b.lo[a] = n ? *lo : 0.0;
    b.lengths[a] = n && *hi > *lo ? *hi - *lo : 1.0;
  }
}

}  // namespace kin::formats

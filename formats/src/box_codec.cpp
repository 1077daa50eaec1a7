#include "box_codec.hpp"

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

}  // namespace kin::formats

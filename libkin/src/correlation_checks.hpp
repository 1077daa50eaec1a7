#pragma once
// What both correlations (along y and the map) do to a frame's values before anything else.
#include <span>
#include <string>

#include "kin/box.hpp"
#include "kin/error.hpp"
#include "kin/moments.hpp"

namespace kin {

inline double frame_mean(std::span<const double> v) {
  Moments m;  // skips NaN
  for (const double x : v) m.add(x);
  return m.count() ? m.mean() : 0.0;
}

// The checks both correlations make of their arguments; `what` names them in the message.
// Both sum over periodic and Lees-Edwards images: a box that is not periodic along an axis
// (VTK files without a box get one around the points) is refused rather than wrapped.
inline void require_points(const Box& box, int dim, std::span<const double> x, std::span<const double> y,
                           std::span<const double> z, std::span<const double> values, const char* what) {
  const std::size_t n = x.size();
  if (dim != 2 && dim != 3) throw Error(std::string(what) + " are of 2D or 3D frames");
  for (int a = 0; a < dim; ++a) {
    if (!box.periodic[a]) {
      throw Error(std::string(what) + " need a box periodic along every axis: this one is not along " +
                  std::string(1, "xyz"[a]) + " (a file without a box gets one around the points)");
    }
  }
  if (y.size() != n || values.size() != n || (dim == 3 && z.size() != n)) {
    throw Error("position and value columns differ in length");
  }
}

}  // namespace kin

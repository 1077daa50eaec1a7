#include "kin/grains.hpp"

#include "kin/neighbours.hpp"

namespace kin {

std::optional<double> mean_diameter(const Frame& frame) {
  if (frame.has("radius") && frame.size() > 0) {
    double sum = 0.0;
    for (const double r : frame.real("radius")) sum += r;
    return 2.0 * sum / static_cast<double>(frame.size());
  }
  return frame.meta.number("mean_diameter");
}

Vec3 pair_velocity(const Frame& frame, const NeighbourPair& p) {
  const char* names[3] = {"vx", "vy", "vz"};
  Vec3 dv{0.0, 0.0, 0.0};
  for (int a = 0; a < frame.dim; ++a) {
    const auto v = frame.real(names[a]);
    dv[a] = v[p.j] - v[p.i];
  }
  dv[0] += image_velocity(frame.box, p);
  return dv;
}

}  // namespace kin

#pragma once
// Grain-level facts a frame may hold or imply.
#include <array>
#include <optional>
#include <span>

#include "kin/frame.hpp"
#include "kin/neighbours.hpp"

namespace kin {

// The mean diameter d: twice the mean radius column, else the mean_diameter metadata;
// nullopt when the frame says neither.
std::optional<double> mean_diameter(const Frame& frame);

// Pair relative velocities v^ij = v_j - v_i with the Lees-Edwards image velocity of j, the
// velocity columns looked up once per frame (the frame must outlive it).
class PairVelocities {
 public:
  explicit PairVelocities(const Frame& frame);
  // Inline: it runs once per pair in the inner loops.
  Vec3 operator()(const NeighbourPair& p) const {
    Vec3 dv{0.0, 0.0, 0.0};
    for (int a = 0; a < dim_; ++a) dv[a] = v_[a][p.j] - v_[a][p.i];
    dv[0] += p.image_b * image_vx_;
    return dv;
  }

 private:
  std::array<std::span<const double>, 3> v_;
  int dim_;
  double image_vx_;
};

}  // namespace kin

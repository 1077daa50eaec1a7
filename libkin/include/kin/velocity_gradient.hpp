#pragma once
// Per-grain velocity gradient by least squares over neighbours, the paper's eq. (4):
//   F^i = <r^ij (x) r^ij>^-1 . <r^ij (x) v^ij>,   L = F^T,   L(a,b) = dv_a / dx_b,
// with r^ij = r_j - r_i and v^ij = v_j - v_i (Lees-Edwards image velocity included), over the
// neighbours j closer than the cutoff (2d by default). Simple shear vx = gdot * y gives
// Lxy = gdot. Decomposition (2D, and the xy plane in 3D):
//   eps_s = (Lxy + Lyx) / 2,  w = (Lxy - Lyx) / 2,  eps_v = trace L,
// so that eps_s and w both average gdot / 2 in plane shear. 3D frames also get the symmetric
// part D = (L + L^T) / 2 (Dxx Dyy Dzz Dxy Dxz Dyz) and the antisymmetric W = (L - L^T) / 2
// (Wxy Wxz Wyz).
//
// A grain gets NaN (counted, not dropped) when it has fewer than min_neighbours neighbours or
// when <r r> is near singular: its smallest eigenvalue below min_eigen_ratio times its largest
// (collinear neighbours), where a few grains would otherwise dominate kurtosis and REV curves.
#include <cstddef>
#include <memory>

#include "kin/frame.hpp"

namespace kin {

struct VelocityGradientOptions {
  double cutoff = 0.0;  // neighbour distance; 0 means 2 * mean diameter
  int min_neighbours = 3;
  double min_eigen_ratio = 1e-3;
};

struct VelocityGradientCounts {
  std::size_t grains = 0;
  std::size_t too_few_neighbours = 0;  // NaN: fewer than min_neighbours
  std::size_t near_singular = 0;       // NaN: <r r> near singular
  std::size_t nan_velocities = 0;      // NaN: a NaN velocity of the grain or a neighbour
  double cutoff = 0.0;                 // the cutoff used
};

class VelocityGradient {
 public:
  // Throws kin::Error on a meaningless option (min_neighbours < 1, ratio outside [0, 1)).
  explicit VelocityGradient(VelocityGradientOptions options = {});
  ~VelocityGradient();
  VelocityGradient(VelocityGradient&&) noexcept;
  VelocityGradient& operator=(VelocityGradient&&) noexcept;

  // Adds Lxx Lxy Lyx Lyy (3D: all nine), eps_s w eps_v (3D: D.. and W.. too) and neighbours.
  // cutoff > 0 overrides the options' one for this frame. Throws when no cutoff is given and
  // the frame has no mean diameter. Keeps its buffers from frame to frame (one object per
  // thread).
  VelocityGradientCounts apply(Frame& frame, double cutoff = 0.0);

 private:
  struct Workspace;
  VelocityGradientOptions options_;
  std::unique_ptr<Workspace> work_;
};

}  // namespace kin

#include "kin/velocity_gradient.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "kin/error.hpp"
#include "kin/grains.hpp"
#include "kin/neighbours.hpp"

namespace kin {

namespace {

constexpr const char* kAxes = "xyz";

// Smallest and largest eigenvalues of a symmetric matrix, in closed form.
std::pair<double, double> eigen_range(const Eigen::Matrix2d& R) {
  const double half_trace = 0.5 * (R(0, 0) + R(1, 1));
  const double half_difference = 0.5 * (R(0, 0) - R(1, 1));
  const double spread = std::sqrt(half_difference * half_difference + R(0, 1) * R(0, 1));
  return {half_trace - spread, half_trace + spread};
}

std::pair<double, double> eigen_range(const Eigen::Matrix3d& R) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(R, Eigen::EigenvaluesOnly);
  return {eig.eigenvalues()[0], eig.eigenvalues()[2]};
}

template <int D>
void gradients(Frame& frame, std::span<const NeighbourPair> pairs, const VelocityGradientOptions& o,
               VelocityGradientCounts& counts, std::vector<Eigen::Matrix<double, D, D>>& R,
               std::vector<Eigen::Matrix<double, D, D>>& L, std::vector<std::int64_t>& count) {
  using Matrix = Eigen::Matrix<double, D, D>;
  const std::size_t n = frame.size();
  const PairVelocities pair_velocity(frame);

  // Sums over each grain's pairs, in the pair list's order (one pass, not threaded, so the
  // bits do not depend on the thread count). r (x) r and v (x) r do not change when both
  // vectors flip, so a pair adds the same to both of its grains. L holds sum v r^T for now.
  R.assign(n, Matrix::Zero());
  L.assign(n, Matrix::Zero());
  count.assign(n, 0);
  for (const NeighbourPair& p : pairs) {
    const Vec3 u = pair_velocity(p);
    Eigen::Matrix<double, D, 1> r, dv;
    for (int a = 0; a < D; ++a) {
      r[a] = p.dr[a];
      dv[a] = u[a];
    }
    const Matrix rr = r * r.transpose();
    const Matrix vr = dv * r.transpose();
    R[p.i] += rr;
    R[p.j] += rr;
    L[p.i] += vr;
    L[p.j] += vr;
    ++count[p.i];
    ++count[p.j];
  }

  std::size_t too_few = 0, singular = 0, nan_velocities = 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
#pragma omp parallel for schedule(static) reduction(+ : too_few, singular, nan_velocities)
  for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(n); ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (count[i] < o.min_neighbours) {
      L[i].setConstant(nan);
      ++too_few;
      continue;
    }
    const auto [smallest, largest] = eigen_range(R[i]);
    if (!(smallest > o.min_eigen_ratio * largest)) {
      L[i].setConstant(nan);
      ++singular;
      continue;
    }
    L[i] = (L[i] * R[i].inverse()).eval();  // L = (sum v r^T)(sum r r^T)^-1 = F^T of eq. (4)
    // The other NaNs written: a NaN velocity reaches the grain and its neighbours.
    if (L[i].hasNaN()) ++nan_velocities;
  }
  counts.too_few_neighbours = too_few;
  counts.near_singular = singular;
  counts.nan_velocities = nan_velocities;

  // Columns.
  for (int a = 0; a < D; ++a) {
    for (int b = 0; b < D; ++b) {
      auto col = frame.add_real(std::string("L") + kAxes[a] + kAxes[b]);
      for (std::size_t i = 0; i < n; ++i) col[i] = L[i](a, b);
    }
  }
  auto eps_s = frame.add_real("eps_s");
  auto w = frame.add_real("w");
  auto eps_v = frame.add_real("eps_v");
  for (std::size_t i = 0; i < n; ++i) {
    eps_s[i] = 0.5 * (L[i](0, 1) + L[i](1, 0));
    w[i] = 0.5 * (L[i](0, 1) - L[i](1, 0));
    eps_v[i] = L[i].trace();
  }
  if constexpr (D == 3) {
    for (int a = 0; a < 3; ++a) {
      for (int b = a; b < 3; ++b) {
        auto d = frame.add_real(std::string("D") + kAxes[a] + kAxes[b]);
        for (std::size_t i = 0; i < n; ++i) d[i] = 0.5 * (L[i](a, b) + L[i](b, a));
      }
    }
    for (int a = 0; a < 3; ++a) {
      for (int b = a + 1; b < 3; ++b) {
        auto ws = frame.add_real(std::string("W") + kAxes[a] + kAxes[b]);
        for (std::size_t i = 0; i < n; ++i) ws[i] = 0.5 * (L[i](a, b) - L[i](b, a));
      }
    }
  }
  auto neighbours = frame.add_integer("neighbours");
  for (std::size_t i = 0; i < n; ++i) neighbours[i] = count[i];
}

}  // namespace

struct VelocityGradient::Workspace {
  NeighbourSearch search;
  std::vector<Eigen::Matrix2d> R2, L2;
  std::vector<Eigen::Matrix3d> R3, L3;
  std::vector<std::int64_t> count;
};

VelocityGradient::~VelocityGradient() = default;
VelocityGradient::VelocityGradient(VelocityGradient&&) noexcept = default;
VelocityGradient& VelocityGradient::operator=(VelocityGradient&&) noexcept = default;

VelocityGradient::VelocityGradient(VelocityGradientOptions options)
    : options_(options), work_(std::make_unique<Workspace>()) {
  if (options_.min_neighbours < 1) throw Error("min_neighbours must be at least 1");
  if (!(options_.min_eigen_ratio >= 0.0 && options_.min_eigen_ratio < 1.0)) {
    throw Error("min_eigen_ratio must be in [0, 1)");
  }
  if (options_.cutoff < 0.0) throw Error("the neighbour cutoff must be positive");
}

VelocityGradientCounts VelocityGradient::apply(Frame& frame, double cutoff_override) {
  frame.box.require_xy_shear();  // the image velocities are those of an xy shear
  VelocityGradientCounts counts;
  counts.grains = frame.size();
  double cutoff = cutoff_override > 0.0 ? cutoff_override : options_.cutoff;
  if (cutoff == 0.0) {
    const auto d = mean_diameter(frame);
    if (!d) throw Error("the frame has no radius column nor mean_diameter metadata: give the cutoff or the diameter");
    cutoff = 2.0 * *d;
  }
  counts.cutoff = cutoff;
  const auto z = frame.dim == 3 ? frame.real("z") : std::span<const double>();
  Workspace& w = *work_;
  const auto pairs = w.search.find(frame.box, frame.dim, frame.real("x"), frame.real("y"), z, cutoff);
  if (frame.dim == 2) {
    gradients<2>(frame, pairs, options_, counts, w.R2, w.L2, w.count);
  } else {
    gradients<3>(frame, pairs, options_, counts, w.R3, w.L3, w.count);
  }
  return counts;
}

}  // namespace kin

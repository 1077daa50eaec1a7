#pragma once
// Spatial correlation of a per-grain quantity (the paper's appendix B, and a map by FFT), of
// 2D and 3D frames.
//
// Along the gradient direction y, the paper's way: C(D) = <v_i v(r_i + D y)> / <v_i^2>, the
// average over grains (and frames) with v(p) the Gaussian coarse-grained field at p,
//   v(p) = sum_j v_j w(p - r_j) / sum_j w(p - r_j),  w(r) = exp(-|r|^2 / l^2),
// over the periodic and Lees-Edwards images of the grains (in 3D, p = (x_i, y_i + D, z_i) and
// |r| the 3D distance); the correlation length is the integral of C from 0 to the largest D
// (trapezoids). Values are taken about their frame mean; grains with a NaN value take no part.
// Grains count within reach 3l (weights down to exp(-9)), strictly: at D = 3l a grain's own
// image is left out. All separations of a grain are gathered at once from columns along y
// (correlation_columns.hpp) in a box tilted at most in xy and xz; otherwise each on its own.
// (kin-corr, 10^4 grains x 20 frames, 41 separations, 2 threads, best of 3 on a quiet machine:
// 2D 1.66 s -> 1.20 s, 3D 9.66 s -> 4.25 s; bench/README.md.)
//
// The map: the same coarse-grained field on a grid over the box (in the box's own coordinates,
// so that it is periodic across Lees-Edwards images too; 3D frames: a 3D grid), and its
// autocorrelation by FFT, normalised to 1 at zero offset and averaged over frames, with the
// correlation lengths along lab x, y (and z).
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "kin/box.hpp"
#include "kin/frame.hpp"

namespace kin {

class CorrelationAlongY {
 public:
  CorrelationAlongY(std::vector<double> deltas, double coarse_width);
  // One frame's real column over its grains (x, y and, in 3D, z). Grains are processed in
  // parallel and their sums added in a fixed order.
  void add(const Frame& frame, std::string_view column);
  // The same from arrays (z empty in 2D).
  void add(const Box& box, int dim, std::span<const double> x, std::span<const double> y, std::span<const double> z,
           std::span<const double> values);
  const std::vector<double>& deltas() const { return deltas_; }
  double coarse_width() const { return width_; }
  std::vector<double> correlation() const;
  std::int64_t frames() const { return frames_; }
  std::int64_t grains() const { return grains_; }

  // The exact sums (numerator per separation, sum of v_i^2): what a table holds.
  const std::vector<double>& numerator() const { return numerator_; }
  double denominator() const { return denominator_; }
  static CorrelationAlongY from_sums(std::vector<double> deltas, double coarse_width, std::vector<double> numerator,
                                     double denominator, std::int64_t frames, std::int64_t grains);
  // Adds another run's sums; throws unless the separations and the width are the same.
  void merge(const CorrelationAlongY& other);
  void reset();

 private:
  void add_by_separation(const Box& box, int dim, const std::vector<Vec3>& r, const std::vector<double>& v,
                         double reach, std::vector<double>& contribution) const;
  std::vector<double> deltas_;
  double width_;
  std::vector<double> numerator_;
  double denominator_ = 0.0;
  std::int64_t frames_ = 0, grains_ = 0;
};

// The integral of c over x from x[0] to x.back() by trapezoids.
double integrate(const std::vector<double>& x, const std::vector<double>& c);

class FftGrid;  // its FFT plans (libkin/src/fft_grid.hpp)

class CorrelationMap {
 public:
  // A grid of about `spacing` across (fixed by the first frame's box: n_a = round(L_a/spacing)
  // along each edge, at least 4), or of `cells` along each edge when they are given (> 0):
  // parts of a run whose first frames differ in size then still fall on one grid.
  CorrelationMap(double spacing, double coarse_width, std::array<int, 3> cells = {0, 0, 0});
  ~CorrelationMap();
  CorrelationMap(const CorrelationMap&) = delete;
  CorrelationMap& operator=(const CorrelationMap&) = delete;
  void add(const Frame& frame, std::string_view column);
  void add(const Box& box, int dim, std::span<const double> x, std::span<const double> y, std::span<const double> z,
           std::span<const double> values);

  int dim() const { return dim_; }
  int nx() const { return n_[0]; }
  int ny() const { return n_[1]; }
  int nz() const { return n_[2]; }  // 1 in 2D
  // The frame-averaged correlation at grid offset (i, j, k) (periodic in each) and that
  // offset's lab displacement averaged over the frames.
  double at(int i, int j, int k = 0) const;
  Vec3 offset(int i, int j, int k = 0) const;
  std::int64_t frames() const { return frames_; }
  // Integrals of C along lab x, y and z from 0 to max (at most half the box): along x the
  // offsets (i, 0, 0); along y and z the lab line through the origin, between grid points in a
  // tilted box linearly interpolated along a (and b).
  double length_x(double max) const;
  double length_y(double max) const;
  double length_z(double max) const;

  // The exact state: the grid, the per-frame normalised autocorrelations summed (row-major,
  // [k][j][i]) and the frames' edge vectors summed (rows a, b, c). A map from a state has no
  // FFT plans until a frame is added.
  struct State {
    int dim = 0;
    int n[3] = {0, 0, 1};
    std::vector<double> sum;
    double edges[3][3] = {};
    std::int64_t frames = 0;
  };
  State state() const;
  static std::unique_ptr<CorrelationMap> from_state(double spacing, double coarse_width, State state);
  double spacing() const { return spacing_; }
  double coarse_width() const { return width_; }
  // Adds another run's sums; throws unless the grid and settings are the same.
  void merge(const CorrelationMap& other);

 private:
  double interpolated(double i, double j, int k) const;
  double spacing_, width_;
  std::array<int, 3> cells_;
  int dim_ = 0;
  int n_[3] = {0, 0, 1};
  std::vector<double> sum_;
  // Sums over frames of the edge vectors (rows a, b, c).
  double edges_[3][3] = {};
  std::int64_t frames_ = 0;
  std::unique_ptr<FftGrid> plans_;  // made by the first frame
};

}  // namespace kin

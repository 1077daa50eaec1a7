#include "kin/correlation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "correlation_checks.hpp"
#include "correlation_columns.hpp"
#include "kin/error.hpp"
#include "kin/memory.hpp"
#include "kin/moments.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

// Grains binned into cells at least reach / R across (face distances), R = 1 in 2D and 2 in
// 3D, so that every point within reach of p lies in the (2R + 1)^dim cells about p's cell; the
// grains' positions and values copied in cell order, so that a cell's grains are read in a row.
// In 3D the finer cells hold 125/8 = 16 reach^3 of grains about p instead of 27 (kin-corr on
// 10^4 grains x 20 frames: 13.0 s with R = 1, 10.6 s with R = 2; in 2D R = 2 gains nothing).
struct Grid {
  int n[3] = {1, 1, 1};
  int radius = 1;  // R
  std::vector<std::uint32_t> start;
  std::vector<double> x, y, z, v;  // in cell order

  Grid(const Box& box, int dim, double reach, const std::vector<Vec3>& s, const std::vector<Vec3>& r,
       const std::vector<double>& values)
      : radius(dim == 3 ? 2 : 1) {
    const Vec3 widths = box.face_distances(dim);
    for (int a = 0; a < dim; ++a) n[a] = std::max(1, static_cast<int>(widths[a] * radius / reach));
    const std::size_t cells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
    start.assign(cells + 1, 0);
    std::vector<std::uint32_t> cell(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      cell[i] = index(cell_of(s[i][0], 0), cell_of(s[i][1], 1), cell_of(s[i][2], 2));
      ++start[cell[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
    x.resize(s.size()), y.resize(s.size()), z.resize(s.size()), v.resize(s.size());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::uint32_t e = fill[cell[i]]++;
      x[e] = r[i][0], y[e] = r[i][1], z[e] = r[i][2], v[e] = values[i];
    }
  }
  int cell_of(double s, int axis) const { return std::clamp(static_cast<int>(s * n[axis]), 0, n[axis] - 1); }
  std::uint32_t index(int a, int b, int c) const { return static_cast<std::uint32_t>((c * n[1] + b) * n[0] + a); }
};

// The coarse-grained field at p: sum w v / sum w over the grains within reach, through their
// images. With 2R + 1 cells or more along every axis of the grid, each neighbour cell is
// reached through one known image (the box vectors it was wrapped by); on a narrower grid the
// cells of a narrow axis are each visited once and every grain through its nearest image.
// Scratch for coarse_field: the squared distances and values of the grains within reach. The
// grains are gathered without a branch (each written, the count advanced by d2 < reach2), then
// weighted: the in-or-out test of a candidate is a coin toss the branch predictor loses, and
// cost more than the exponentials (kin-corr, 10^4 grains x 20 frames: 2D 3.1 s -> 1.7 s, 3D
// 16.4 s -> 10.6 s; the same candidates in the same order, so the same sums).
struct Scratch {
  std::vector<double> d2, v;
};

template <int D>
double coarse_field(const Box& box, const Grid& grid, const Vec3& p, const Vec3& s, double inv_l2, double reach2,
                    Scratch& scratch) {
  const int R = grid.radius;
  const int cell[3] = {grid.cell_of(s[0], 0), grid.cell_of(s[1], 1), D == 3 ? grid.cell_of(s[2], 2) : 0};
  bool wide = true;
  int span[3] = {1, 1, 1}, first[3] = {cell[0], cell[1], cell[2]};
  for (int a = 0; a < D; ++a) {
    const bool stencil = grid.n[a] >= 2 * R + 1;
    span[a] = stencil ? 2 * R + 1 : grid.n[a];
    first[a] = stencil ? cell[a] - R : cell[a];
    wide = wide && stencil;
  }
  auto wrap = [&grid](int a, int axis, int& shift) {
    shift = 0;
    if (a < 0) a += grid.n[axis], shift = -1;
    if (a >= grid.n[axis]) a -= grid.n[axis], shift = 1;
    return a;
  };
  std::size_t kept = 0;
  for (int oc = 0; oc < span[2]; ++oc) {
    int shift_c;
    const int c = wrap(first[2] + oc, 2, shift_c);
    for (int ob = 0; ob < span[1]; ++ob) {
      int shift_b;
      const int b = wrap(first[1] + ob, 1, shift_b);
      for (int oa = 0; oa < span[0]; ++oa) {
        int shift_a;
        const int a = wrap(first[0] + oa, 0, shift_a);
        double ox, oy, oz = 0.0;
        if constexpr (D == 3) {
          const Vec3 shift = box.image_shift(shift_a, shift_b, shift_c);
          ox = shift[0] - p[0], oy = shift[1] - p[1], oz = shift[2] - p[2];
        } else {
          ox = box.image_shift_x(shift_a, shift_b) - p[0];
          oy = box.image_shift_y(shift_b) - p[1];
        }
        const std::uint32_t index = grid.index(a, b, c);
        const std::uint32_t begin = grid.start[index], end = grid.start[index + 1];
        if (scratch.d2.size() < kept + (end - begin)) {
          scratch.d2.resize(2 * (kept + (end - begin)));
          scratch.v.resize(scratch.d2.size());
        }
        // Plain restrict pointers: stores through the scratch could otherwise alias the grid's
        // arrays, and the loop would reload them at every grain.
        double* __restrict d2s = scratch.d2.data();
        double* __restrict vs = scratch.v.data();
        const double* __restrict gx = grid.x.data();
        const double* __restrict gy = grid.y.data();
        const double* __restrict gz = grid.z.data();
        const double* __restrict gv = grid.v.data();
        if (wide) {
          for (std::uint32_t e = begin; e < end; ++e) {
            const double dx = gx[e] + ox, dy = gy[e] + oy, dz = D == 3 ? gz[e] + oz : 0.0;
            const double d2 = D == 3 ? dx * dx + dy * dy + dz * dz : dx * dx + dy * dy;
            d2s[kept] = d2;
            vs[kept] = gv[e];
            kept += d2 < reach2;
          }
          continue;
        }
        for (std::uint32_t e = begin; e < end; ++e) {
          const auto image = box.minimum_image({gx[e] - p[0], gy[e] - p[1], D == 3 ? gz[e] - p[2] : 0.0});
          const double d2 = D == 3 ? image.dr[0] * image.dr[0] + image.dr[1] * image.dr[1] + image.dr[2] * image.dr[2]
                                   : image.dr[0] * image.dr[0] + image.dr[1] * image.dr[1];
          d2s[kept] = d2;
          vs[kept] = gv[e];
          kept += d2 < reach2;
        }
      }
    }
  }
  double sum_w = 0.0, sum_wv = 0.0;
  for (std::size_t m = 0; m < kept; ++m) {
    const double w = std::exp(-scratch.d2[m] * inv_l2);
    sum_w += w;
    sum_wv += w * scratch.v[m];
  }
  return sum_w > 0.0 ? sum_wv / sum_w : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

CorrelationAlongY::CorrelationAlongY(std::vector<double> deltas, double coarse_width)
    : deltas_(std::move(deltas)), width_(coarse_width), numerator_(deltas_.size(), 0.0) {
  if (deltas_.empty()) throw Error("no separations for the correlation");
  if (!(width_ > 0.0)) throw Error("the coarse-graining width must be positive");
}

void CorrelationAlongY::add(const Frame& frame, std::string_view column) {
  std::vector<double> converted;
  add(frame.box, frame.dim, frame.real("x"), frame.real("y"),
      frame.dim == 3 ? frame.real("z") : std::span<const double>(), frame.numbers(column, converted));
}

void CorrelationAlongY::add(const Box& box, int dim, std::span<const double> x, std::span<const double> y,
                            std::span<const double> z, std::span<const double> values) {
  require_points(box, dim, x, y, z, values, "correlations");
  const std::size_t n = x.size();
  const double mean = frame_mean(values);
  // Wrapped positions; NaN grains take no part.
  std::vector<Vec3> r;
  std::vector<double> v;
  const double z_centre = box.centre()[2];
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(values[i])) continue;
    Vec3 p{x[i], y[i], dim == 3 ? z[i] : z_centre};
    box.wrap(p);
    r.push_back(p);
    v.push_back(values[i] - mean);
  }
  const std::size_t m = v.size();
  const double reach = 3.0 * width_;  // weights below exp(-9) are left out
  const Vec3 faces = box.face_distances(dim);
  for (int a = 0; a < dim; ++a) {
    if (reach > 0.5 * faces[a])
      throw Error("the box is too small for a coarse-graining width of " + format_number(width_));
  }
  const std::size_t k_count = deltas_.size();
  require_memory(static_cast<double>(m) * static_cast<double>(k_count) * sizeof(double),
                 "the correlation of " + std::to_string(m) + " grains at " + std::to_string(k_count) + " separations");
  std::vector<double> contribution(m * k_count, 0.0);
  if (!detail::correlation_by_columns(box, dim, r, v, deltas_, width_, reach, contribution)) {
    add_by_separation(box, dim, r, v, reach, contribution);
  }
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t k = 0; k < k_count; ++k) numerator_[k] += contribution[i * k_count + k];
    denominator_ += v[i] * v[i];
  }
  ++frames_;
  grains_ += static_cast<std::int64_t>(m);
}

// Each separation's grains gathered on their own, from cells about its point: any periodic box.
void CorrelationAlongY::add_by_separation(const Box& box, int dim, const std::vector<Vec3>& r,
                                          const std::vector<double>& v, double reach,
                                          std::vector<double>& contribution) const {
  const std::size_t m = v.size(), k_count = deltas_.size();
  std::vector<Vec3> s(m);
  for (std::size_t i = 0; i < m; ++i) s[i] = box.to_fractional(r[i]);
  const Grid grid(box, dim, reach, s, r, v);
  const double inv_l2 = 1.0 / (width_ * width_), reach2 = reach * reach;
#pragma omp parallel
  {
    Scratch scratch;
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(m); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      for (std::size_t k = 0; k < k_count; ++k) {
        Vec3 p{r[i][0], r[i][1] + deltas_[k], r[i][2]};
        box.wrap(p);
        const Vec3 sp = box.to_fractional(p);
        const double field = dim == 3 ? coarse_field<3>(box, grid, p, sp, inv_l2, reach2, scratch)
                                      : coarse_field<2>(box, grid, p, sp, inv_l2, reach2, scratch);
        if (!std::isnan(field)) contribution[i * k_count + k] = v[i] * field;
      }
    }
  }
}

CorrelationAlongY CorrelationAlongY::from_sums(std::vector<double> deltas, double coarse_width,
                                               std::vector<double> numerator, double denominator, std::int64_t frames,
                                               std::int64_t grains) {
  CorrelationAlongY c(std::move(deltas), coarse_width);
  if (numerator.size() != c.deltas_.size()) throw Error("correlation sums for another number of separations");
  if (frames < 0 || grains < 0 || !(denominator >= 0.0)) throw Error("correlation sums with negative counts");
  c.numerator_ = std::move(numerator);
  c.denominator_ = denominator;
  c.frames_ = frames;
  c.grains_ = grains;
  return c;
}

void CorrelationAlongY::merge(const CorrelationAlongY& o) {
  if (o.deltas_ != deltas_) throw Error("correlations at other separations");
  if (o.width_ != width_) throw Error("correlations with another coarse-graining width");
  for (std::size_t k = 0; k < numerator_.size(); ++k) numerator_[k] += o.numerator_[k];
  denominator_ += o.denominator_;
  frames_ += o.frames_;
  grains_ += o.grains_;
}

void CorrelationAlongY::reset() {
  std::fill(numerator_.begin(), numerator_.end(), 0.0);
  denominator_ = 0.0;
  frames_ = grains_ = 0;
}

std::vector<double> CorrelationAlongY::correlation() const {
  std::vector<double> c(numerator_.size());
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = numerator_[k] / denominator_;
  return c;
}

double integrate(const std::vector<double>& x, const std::vector<double>& c) {
  double s = 0.0;
  for (std::size_t k = 1; k < x.size(); ++k) s += 0.5 * (c[k] + c[k - 1]) * (x[k] - x[k - 1]);
  return s;
}

}  // namespace kin

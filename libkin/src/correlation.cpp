#include "kin/correlation.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "correlation_columns.hpp"
#include "kin/error.hpp"
#include "kin/memory.hpp"
#include "kin/moments.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

// A map with more cells than this a grain is mostly empty cells: no data justifies it.
constexpr double kMaxCellsPerGrain = 1000.0;

double frame_mean(std::span<const double> v) {
  Moments m;  // skips NaN
  for (const double x : v) m.add(x);
  return m.count() ? m.mean() : 0.0;
}

// The checks both correlations make of their arguments; `what` names them in the message.
// Both sum over periodic and Lees-Edwards images: a box that is not periodic along an axis
// (VTK files without a box get one around the points) is refused rather than wrapped.
void require_points(const Box& box, int dim, std::span<const double> x, std::span<const double> y,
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

// FFTW plans and buffers for one grid size (made with FFTW_ESTIMATE: the same algorithm every
// run, so the same bits). Row-major [k][j][i]: k along c, j along b, i along a.
struct CorrelationMap::Plans {
  int dim;
  int n[3];
  std::size_t real_size, complex_size;
  double* real;
  fftw_complex* spectrum;
  fftw_plan forward, backward;

  Plans(int d, const int (&cells)[3]) : dim(d), n{cells[0], cells[1], cells[2]} {
    real_size = static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
    complex_size =
        static_cast<std::size_t>(n[2]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[0] / 2 + 1);
    real = fftw_alloc_real(real_size);
    spectrum = fftw_alloc_complex(complex_size);
    if (!real || !spectrum) throw Error("out of memory for the correlation map");
    if (dim == 3) {
      forward = fftw_plan_dft_r2c_3d(n[2], n[1], n[0], real, spectrum, FFTW_ESTIMATE);
      backward = fftw_plan_dft_c2r_3d(n[2], n[1], n[0], spectrum, real, FFTW_ESTIMATE);
    } else {
      forward = fftw_plan_dft_r2c_2d(n[1], n[0], real, spectrum, FFTW_ESTIMATE);
      backward = fftw_plan_dft_c2r_2d(n[1], n[0], spectrum, real, FFTW_ESTIMATE);
    }
  }
  ~Plans() {
    fftw_destroy_plan(forward);
    fftw_destroy_plan(backward);
    fftw_free(real);
    fftw_free(spectrum);
  }
  std::vector<std::complex<double>> transform(const std::vector<double>& in) {
    std::copy(in.begin(), in.end(), real);
    fftw_execute(forward);
    std::vector<std::complex<double>> out(complex_size);
    for (std::size_t k = 0; k < complex_size; ++k) out[k] = {spectrum[k][0], spectrum[k][1]};
    return out;
  }
  std::vector<double> inverse(const std::vector<std::complex<double>>& in) {
    for (std::size_t k = 0; k < complex_size; ++k) {
      spectrum[k][0] = in[k].real();
      spectrum[k][1] = in[k].imag();
    }
    fftw_execute(backward);  // unnormalised: n times the inverse
    std::vector<double> out(real, real + real_size);
    for (double& x : out) x /= static_cast<double>(real_size);
    return out;
  }
};

CorrelationMap::CorrelationMap(double spacing, double coarse_width, std::array<int, 3> cells)
    : spacing_(spacing), width_(coarse_width), cells_(cells) {
  if (!(spacing_ > 0.0) || !(width_ > 0.0)) throw Error("the grid spacing and coarse-graining width must be positive");
  for (int c : cells_) {
    if (c < 0 || (c > 0 && c < 4)) throw Error("a correlation map needs at least 4 cells along each edge");
  }
}

CorrelationMap::~CorrelationMap() { delete plans_; }

void CorrelationMap::add(const Frame& frame, std::string_view column) {
  std::vector<double> converted;
  add(frame.box, frame.dim, frame.real("x"), frame.real("y"),
      frame.dim == 3 ? frame.real("z") : std::span<const double>(), frame.numbers(column, converted));
}

void CorrelationMap::add(const Box& box, int dim, std::span<const double> x, std::span<const double> y,
                         std::span<const double> z, std::span<const double> values) {
  require_points(box, dim, x, y, z, values, "correlation maps");
  const std::size_t n = x.size();
  if (!plans_) {
    // Worked out before anything is allocated: a spacing far below the grains' is empty
    // space, and can ask for more memory than there is.
    double c[3] = {1.0, 1.0, 1.0};
    std::string size;
    for (int a = 0; a < dim; ++a) {
      c[a] = cells_[a] > 0 ? cells_[a] : std::max(4.0, std::round(box.length(a) / spacing_));
      size += (a ? " x " : "") + format_number(c[a]);
    }
    size += " cells";
    const double cells = c[0] * c[1] * c[2];
    if (cells > 1e6 && cells > kMaxCellsPerGrain * static_cast<double>(std::max<std::size_t>(n, 1))) {
      throw Error("a correlation map of " + size + " for " + std::to_string(n) + " grains is over " +
                  format_number(kMaxCellsPerGrain) + " cells a grain: raise the grid spacing");
    }
    require_memory(cells * 6.0 * sizeof(double), "a correlation map of " + size);
    dim_ = dim;
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(c[a]);
    plans_ = new Plans(dim, n_);
    sum_.assign(plans_->real_size, 0.0);
  }
  if (dim != dim_)
    throw Error("a " + std::to_string(dim) + "D frame in a correlation map of " + std::to_string(dim_) + "D frames");
  const std::size_t cells = plans_->real_size;
  const std::size_t nx = static_cast<std::size_t>(n_[0]), ny = static_cast<std::size_t>(n_[1]);
  auto cell_index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * ny + static_cast<std::size_t>(j)) * nx + static_cast<std::size_t>(i);
  };
  // The grains binned by grid cell: sum of values and count.
  const double mean = frame_mean(values);
  std::vector<double> sum_v(cells, 0.0), count(cells, 0.0), kernel(cells, 0.0);
  const double z_centre = box.centre()[2];
  for (std::size_t g = 0; g < n; ++g) {
    if (std::isnan(values[g])) continue;
    Vec3 p{x[g], y[g], dim == 3 ? z[g] : z_centre};
    box.wrap(p);
    const Vec3 s = box.to_fractional(p);
    const int i = std::clamp(static_cast<int>(s[0] * n_[0]), 0, n_[0] - 1);
    const int j = std::clamp(static_cast<int>(s[1] * n_[1]), 0, n_[1] - 1);
    const int k = dim == 3 ? std::clamp(static_cast<int>(s[2] * n_[2]), 0, n_[2] - 1) : 0;
    sum_v[cell_index(i, j, k)] += values[g] - mean;
    count[cell_index(i, j, k)] += 1.0;
  }
  // The coarse-graining kernel at each grid offset, through the nearest image (lab metric).
  const auto e = box.edges();
  const double ax = box.length(0) / n_[0], bx = box.xy / n_[1], by = box.length(1) / n_[1];
  const double cx = dim == 3 ? e[2][0] / n_[2] : 0.0, cy = dim == 3 ? e[2][1] / n_[2] : 0.0;
  const double cz = dim == 3 ? e[2][2] / n_[2] : 0.0;
  for (int k = 0; k < n_[2]; ++k) {
    for (int j = 0; j < n_[1]; ++j) {
      for (int i = 0; i < n_[0]; ++i) {
        const auto image = dim == 3 ? box.minimum_image({i * ax + j * bx + k * cx, j * by + k * cy, k * cz})
                                    : box.minimum_image({i * ax + j * bx, j * by, 0.0});
        const double d2 = image.dr[0] * image.dr[0] + image.dr[1] * image.dr[1] + image.dr[2] * image.dr[2];
        kernel[cell_index(i, j, k)] = std::exp(-d2 / (width_ * width_));
      }
    }
  }
  // Field = (values * kernel) / (count * kernel), convolutions by FFT.
  const auto fk = plans_->transform(kernel);
  auto fv = plans_->transform(sum_v);
  auto fn = plans_->transform(count);
  for (std::size_t q = 0; q < fk.size(); ++q) {
    fv[q] *= fk[q];
    fn[q] *= fk[q];
  }
  const auto num = plans_->inverse(fv);
  const auto den = plans_->inverse(fn);
  double peak = 0.0;
  for (const double d : den) peak = std::max(peak, d);
  std::vector<double> field(cells);
  double field_mean = 0.0;
  for (std::size_t c = 0; c < cells; ++c) {
    field[c] = den[c] > 1e-9 * peak ? num[c] / den[c] : 0.0;
    field_mean += field[c];
  }
  field_mean /= static_cast<double>(cells);
  double variance = 0.0;
  for (double& f : field) {
    f -= field_mean;
    variance += f * f;
  }
  variance /= static_cast<double>(cells);
  if (!(variance > 0.0)) throw Error("the coarse-grained field is constant: no correlation to take");
  auto spectrum = plans_->transform(field);
  for (auto& q : spectrum) q = std::norm(q);
  const auto auto_corr = plans_->inverse(spectrum);  // sum over cells of f(r) f(r + offset)
  for (std::size_t c = 0; c < cells; ++c) sum_[c] += auto_corr[c] / (static_cast<double>(cells) * variance);
  for (int v = 0; v < 3; ++v) {
    for (int a = 0; a < 3; ++a) edges_[v][a] += e[v][a];
  }
  ++frames_;
}

CorrelationMap::State CorrelationMap::state() const {
  State s;
  s.dim = dim_;
  for (int a = 0; a < 3; ++a) s.n[a] = n_[a];
  s.sum = sum_;
  for (int v = 0; v < 3; ++v) {
    for (int a = 0; a < 3; ++a) s.edges[v][a] = edges_[v][a];
  }
  s.frames = frames_;
  return s;
}

std::unique_ptr<CorrelationMap> CorrelationMap::from_state(double spacing, double coarse_width, State s) {
  auto m = std::make_unique<CorrelationMap>(spacing, coarse_width);
  if (s.dim != 2 && s.dim != 3) throw Error("a correlation map of " + std::to_string(s.dim) + " dimensions");
  if (s.dim == 2) s.n[2] = 1;
  for (int a = 0; a < 3; ++a) {
    if (s.n[a] < 1) throw Error("a correlation map grid with no cells along an axis");
  }
  const std::size_t cells = static_cast<std::size_t>(s.n[0]) * s.n[1] * s.n[2];
  if (s.sum.size() != cells) throw Error("a correlation map's sums do not fill its grid");
  if (s.frames < 1) throw Error("a correlation map of no frames");
  m->dim_ = s.dim;
  for (int a = 0; a < 3; ++a) m->n_[a] = s.n[a];
  m->sum_ = std::move(s.sum);
  for (int v = 0; v < 3; ++v) {
    for (int a = 0; a < 3; ++a) m->edges_[v][a] = s.edges[v][a];
  }
  m->frames_ = s.frames;
  return m;
}

void CorrelationMap::merge(const CorrelationMap& o) {
  if (o.spacing_ != spacing_ || o.width_ != width_) throw Error("correlation maps with other settings");
  if (o.frames_ == 0) return;
  if (frames_ == 0) {
    dim_ = o.dim_;
    for (int a = 0; a < 3; ++a) n_[a] = o.n_[a];
    sum_.assign(o.sum_.size(), 0.0);
  }
  if (o.dim_ != dim_ || o.n_[0] != n_[0] || o.n_[1] != n_[1] || o.n_[2] != n_[2]) {
    throw Error("correlation maps on other grids (" + std::to_string(n_[0]) + "x" + std::to_string(n_[1]) + "x" +
                std::to_string(n_[2]) + " and " + std::to_string(o.n_[0]) + "x" + std::to_string(o.n_[1]) + "x" +
                std::to_string(o.n_[2]) + ")");
  }
  for (std::size_t c = 0; c < sum_.size(); ++c) sum_[c] += o.sum_[c];
  for (int v = 0; v < 3; ++v) {
    for (int a = 0; a < 3; ++a) edges_[v][a] += o.edges_[v][a];
  }
  frames_ += o.frames_;
}

double CorrelationMap::at(int i, int j, int k) const {
  i = ((i % n_[0]) + n_[0]) % n_[0];
  j = ((j % n_[1]) + n_[1]) % n_[1];
  k = ((k % n_[2]) + n_[2]) % n_[2];
  const std::size_t c = (static_cast<std::size_t>(k) * static_cast<std::size_t>(n_[1]) + static_cast<std::size_t>(j)) *
                            static_cast<std::size_t>(n_[0]) +
                        static_cast<std::size_t>(i);
  return sum_[c] / static_cast<double>(frames_);
}

Vec3 CorrelationMap::offset(int i, int j, int k) const {
  const double f = static_cast<double>(frames_);
  Vec3 o{0.0, 0.0, 0.0};
  const int index[3] = {i, j, k};
  for (int a = 0; a < 3; ++a) {
    for (int v = 0; v < 3; ++v) {
      if (index[v] != 0) o[a] += index[v] * edges_[v][a] / f / n_[v];
    }
  }
  return o;
}

double CorrelationMap::interpolated(double i, double j, int k) const {
  // Bilinear in the (a, b) plane of layer k.
  const double i_lo = std::floor(i), j_lo = std::floor(j), t = i - i_lo, u = j - j_lo;
  const int i0 = static_cast<int>(i_lo), j0 = static_cast<int>(j_lo);
  const double along_a0 = (1.0 - t) * at(i0, j0, k) + t * at(i0 + 1, j0, k);
  if (u == 0.0) return along_a0;
  const double along_a1 = (1.0 - t) * at(i0, j0 + 1, k) + t * at(i0 + 1, j0 + 1, k);
  return (1.0 - u) * along_a0 + u * along_a1;
}

double CorrelationMap::length_x(double max) const {
  std::vector<double> d, c;
  for (int i = 0; i <= n_[0] / 2 && offset(i, 0)[0] <= max * (1.0 + 1e-12); ++i) {
    d.push_back(offset(i, 0)[0]);
    c.push_back(at(i, 0));
  }
  return integrate(d, c);
}

double CorrelationMap::length_y(double max) const {
  // At row j the lab offset is (i ax + j bx, j by): lab dx = 0 at i = -j bx / ax.
  const double f = static_cast<double>(frames_);
  const double ax = edges_[0][0] / f / n_[0], bx = edges_[1][0] / f / n_[1];
  std::vector<double> d, c;
  for (int j = 0; j <= n_[1] / 2 && offset(0, j)[1] <= max * (1.0 + 1e-12); ++j) {
    d.push_back(offset(0, j)[1]);
    c.push_back(interpolated(-j * bx / ax, j, 0));
  }
  return integrate(d, c);
}

double CorrelationMap::length_z(double max) const {
  if (dim_ != 3) return 0.0;
  // At layer k the lab offset is (i ax + j bx + k cx, j by + k cy, k cz): on the lab z axis
  // at j = -k cy / by, i = -(j bx + k cx) / ax.
  const double f = static_cast<double>(frames_);
  const double ax = edges_[0][0] / f / n_[0], bx = edges_[1][0] / f / n_[1], by = edges_[1][1] / f / n_[1];
  const double cx = edges_[2][0] / f / n_[2], cy = edges_[2][1] / f / n_[2], cz = edges_[2][2] / f / n_[2];
  std::vector<double> d, c;
  for (int k = 0; k <= n_[2] / 2 && k * cz <= max * (1.0 + 1e-12); ++k) {
    const double j = -k * cy / by, i = -(j * bx + k * cx) / ax;
    d.push_back(k * cz);
    c.push_back(interpolated(i, j, k));
  }
  return integrate(d, c);
}

}  // namespace kin

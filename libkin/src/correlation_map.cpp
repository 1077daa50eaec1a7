// The correlation map: the coarse-grained field on a grid in the box's own coordinates, its
// autocorrelation by FFT (FftGrid), summed over frames.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "correlation_checks.hpp"
#include "fft_grid.hpp"
#include "kin/correlation.hpp"
#include "kin/error.hpp"
#include "kin/memory.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

// A map with more cells than this a grain is mostly empty cells: no data justifies it.
constexpr double kMaxCellsPerGrain = 1000.0;

}  // namespace

CorrelationMap::CorrelationMap(double spacing, double coarse_width, std::array<int, 3> cells)
    : spacing_(spacing), width_(coarse_width), cells_(cells) {
  if (!(spacing_ > 0.0) || !(width_ > 0.0)) throw Error("the grid spacing and coarse-graining width must be positive");
  for (int c : cells_) {
    if (c < 0 || (c > 0 && c < 4)) throw Error("a correlation map needs at least 4 cells along each edge");
  }
}

CorrelationMap::~CorrelationMap() = default;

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
    plans_ = std::make_unique<FftGrid>(dim, n_);
    sum_.assign(plans_->real_size(), 0.0);
  }
  if (dim != dim_)
    throw Error("a " + std::to_string(dim) + "D frame in a correlation map of " + std::to_string(dim_) + "D frames");
  const std::size_t cells = plans_->real_size();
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

#include "kin/rev.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "kin/error.hpp"
#include "kin/memory.hpp"
#include "kin/number_format.hpp"

namespace kin {

double RevCurve::mean_sigma(std::size_t k) const {
  return cells[k] > 0 ? sigma_sum[k] / static_cast<double>(cells[k]) : std::numeric_limits<double>::quiet_NaN();
}

void RevCurve::merge(const RevCurve& other) {
  if (other.widths != widths) throw Error("cannot merge REV curves taken at different widths");
  for (std::size_t k = 0; k < widths.size(); ++k) {
    sigma_sum[k] += other.sigma_sum[k];
    cells[k] += other.cells[k];
  }
  if (other.frames > 0) {
    // Means over all the frames, weighted by each run's frames.
    const double share = static_cast<double>(other.frames) / static_cast<double>(frames + other.frames);
    for (std::size_t k = 0; k < widths.size(); ++k) {
      cell_x[k] += (other.cell_x[k] - cell_x[k]) * share;
      cell_y[k] += (other.cell_y[k] - cell_y[k]) * share;
      cell_z[k] += (other.cell_z[k] - cell_z[k]) * share;
    }
  }
  frames += other.frames;
  values += other.values;
  nan_values += other.nan_values;
}

RevAccumulator::RevAccumulator(std::vector<double> widths, RevOptions options) : options_(options) {
  if (widths.empty()) throw Error("no cell widths");
  for (const double w : widths) {
    if (!(w > 0.0) || !std::isfinite(w)) throw Error("cell widths must be positive");
  }
  if (options.ddof != 0 && options.ddof != 1) throw Error("ddof must be 0 or 1");
  const std::size_t n = widths.size();
  curve_.widths = std::move(widths);
  curve_.sigma_sum.assign(n, 0.0);
  curve_.cells.assign(n, 0);
  curve_.cell_x.assign(n, 0.0);
  curve_.cell_y.assign(n, 0.0);
  curve_.cell_z.assign(n, 0.0);
}

void RevAccumulator::add(const Frame& frame, std::string_view column) {
  std::vector<double> converted;
  const auto values = frame.numbers(column, converted);
  add(frame.box, frame.dim, frame.real("x"), frame.real("y"),
      frame.dim == 3 ? frame.real("z") : std::span<const double>(), values);
}

namespace {

// How a width lays its cells along one edge: cells of `side` (in fractional units of the edge)
// counted from 0, `count` of them (the last possibly partial), grains past `end` left out.
struct Axis {
  double inverse_side = 1.0;  // cells per unit of the fractional coordinate
  std::size_t count = 1;
  double end = 1.0;
  double side = 1.0;  // in length units, for the table
};

Axis lay_cells(double length, double w, const RevOptions& o) {
  Axis a;
  if (o.cells == RevCells::Tiled) {
    const double n = std::max(1.0, std::round(length / w));
    a.count = static_cast<std::size_t>(n);
    a.inverse_side = n;
    a.side = length / n;
    return a;
  }
  const double whole = std::floor(length / w);
  const bool partial = o.keep_partial && length - whole * w > 0.0;
  a.count = static_cast<std::size_t>(whole) + (partial ? 1 : 0);
  a.inverse_side = length / w;
  a.end = partial ? 1.0 : whole * w / length;
  a.side = w;
  return a;
}

}  // namespace

void RevAccumulator::add(const Box& box, int dim, std::span<const double> x, std::span<const double> y,
                         std::span<const double> z, std::span<const double> values) {
  const std::size_t n = x.size();
  if (dim != 2 && dim != 3) throw Error("REV curves are of 2D or 3D frames");
  if (y.size() != n || values.size() != n || (dim == 3 && z.size() != n)) {
    throw Error("position and value columns differ in length");
  }
  // Fractional coordinates in [0, 1) (those of the wrapped position: in a periodic box they
  // are independent, so each wraps on its own), and the values about their frame mean (so
  // that the sums stay of the size of the fluctuations).
  for (auto& s : s_) s.clear();
  v_.clear();
  const double z_centre = box.centre()[2];
  const double below_one = std::nextafter(1.0, 0.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(values[i])) {
      ++curve_.nan_values;
      continue;
    }
    Vec3 s = box.to_fractional({x[i], y[i], dim == 3 ? z[i] : z_centre});
    for (int a = 0; a < dim; ++a) {
      if (box.periodic[a]) s[a] -= std::floor(s[a]);
      s_[a].push_back(std::clamp(s[a], 0.0, below_one));
    }
    v_.push_back(values[i]);
    sum += values[i];
  }
  const std::size_t m = v_.size();
  curve_.values += static_cast<std::int64_t>(m);
  ++curve_.frames;
  if (m == 0) return;
  const double mean = sum / static_cast<double>(m);
  for (double& v : v_) v -= mean;

  // One pass per width. Each cell's sums are taken about its first value (the shifted-data
  // form of the variance): a cell of equal values gets exactly zero, and the squares cancel
  // no more than the spread within the cell makes them.
  struct CellSums {
    double shift = 0.0, sum = 0.0, squares = 0.0;
    std::int64_t count = 0;
  };
  // The cells of each width, checked here: nothing may be thrown out of the parallel loop,
  // and a cell's index is 32-bit (the last value, past every cell, marks a grain left out).
  constexpr auto kOut = std::numeric_limits<std::uint32_t>::max();
  const auto widths = static_cast<std::int64_t>(curve_.widths.size());
  std::vector<std::array<Axis, 3>> grid(curve_.widths.size());
  double most_cells = 0.0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double w = curve_.widths[k];
    // Counted in double first: a width of 1e-20 makes more cells along an edge than a size_t
    // holds, and the cast would wrap to a small (or zero) count.
    double cells = 1.0;
    for (int a = 0; a < dim; ++a) cells *= std::max(1.0, std::ceil(box.length(a) / w));
    if (!(cells < static_cast<double>(kOut))) {
      throw UsageError("cell width " + format_number(w) + " is too small for the box (" + format_number(cells) +
                       " cells, over 2^32)");
    }
    for (int a = 0; a < dim; ++a) grid[k][a] = lay_cells(box.length(a), w, options_);
    most_cells = std::max(most_cells, cells);
  }
  // Each thread holds the cells of one width at a time.
  const double cell_bytes = most_cells * static_cast<double>(sizeof(CellSums) * omp_get_max_threads());
  if (auto message = memory_shortfall(
          cell_bytes,
          "REV cells of side " + format_number(*std::min_element(curve_.widths.begin(), curve_.widths.end())))) {
    throw UsageError(*message + " (one width's cells a thread)");
  }
  const double ddof = options_.ddof;
  // Memory that runs out anyway (another process took it) must not leave the parallel region
  // as an exception: that ends the process.
  std::atomic<bool> out_of_memory = false;
#pragma omp parallel
  {
    std::vector<CellSums> cell;
    std::vector<std::uint32_t> cell_of;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t k = 0; k < widths; ++k) {
      try {
        const auto& axes = grid[static_cast<std::size_t>(k)];
        const std::size_t na = axes[0].count, nb = axes[1].count, nc = dim == 3 ? axes[2].count : 1;
        cell.assign(na * nb * nc, CellSums{});
        // The cells first, in a loop of their own: a tenth fewer instructions.
        cell_of.resize(m);
        for (std::size_t i = 0; i < m; ++i) {
          std::size_t index = 0, stride = 1;
          bool inside = true;
          for (int a = 0; a < dim; ++a) {
            const double s = s_[a][i];
            inside = inside && s < axes[a].end;
            index += stride * std::min(static_cast<std::size_t>(s * axes[a].inverse_side), axes[a].count - 1);
            stride *= axes[a].count;
          }
          cell_of[i] = inside ? static_cast<std::uint32_t>(index) : kOut;
        }
        for (std::size_t i = 0; i < m; ++i) {
          if (cell_of[i] == kOut) continue;
          CellSums& e = cell[cell_of[i]];
          e.shift = e.count == 0 ? v_[i] : e.shift;
          const double d = v_[i] - e.shift;
          e.sum += d;
          e.squares += d * d;
          ++e.count;
        }
        double sigma_sum = 0.0;
        std::int64_t used = 0;
        for (const CellSums& e : cell) {
          if (e.count < 2) continue;
          const double count = static_cast<double>(e.count);
          const double spread = std::max(0.0, e.squares - e.sum * e.sum / count);
          sigma_sum += std::sqrt(spread / (count - ddof));
          ++used;
        }
        const auto kk = static_cast<std::size_t>(k);
        curve_.sigma_sum[kk] += sigma_sum;
        curve_.cells[kk] += used;
        // Running means over the frames (a box whose height changes has tiled sides that do).
        const double f = static_cast<double>(curve_.frames);
        curve_.cell_x[kk] += (axes[0].side - curve_.cell_x[kk]) / f;
        curve_.cell_y[kk] += (axes[1].side - curve_.cell_y[kk]) / f;
        curve_.cell_z[kk] += ((dim == 3 ? axes[2].side : 0.0) - curve_.cell_z[kk]) / f;
      } catch (const std::bad_alloc&) {
        out_of_memory = true;
      }
    }
  }
  if (out_of_memory) throw Error("out of memory for the REV cells of " + std::to_string(widths) + " widths");
}

std::optional<double> rev_size(const std::vector<double>& widths, const std::vector<double>& mean_sigma,
                               double threshold) {
  if (widths.empty() || widths.size() != mean_sigma.size()) return std::nullopt;
  const std::size_t last = std::max_element(widths.begin(), widths.end()) - widths.begin();
  const double target = threshold * mean_sigma[last];
  if (!std::isfinite(target)) return std::nullopt;
  // Widths in increasing order.
  std::vector<std::size_t> order(widths.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return widths[a] < widths[b]; });
  for (std::size_t q = 0; q < order.size(); ++q) {
    const double s = mean_sigma[order[q]];
    if (!(s >= target)) continue;
    if (q == 0) return widths[order[0]];
    const double w0 = widths[order[q - 1]], s0 = mean_sigma[order[q - 1]];
    if (!std::isfinite(s0)) return widths[order[q]];
    return w0 + (target - s0) / (s - s0) * (widths[order[q]] - w0);
  }
  return std::nullopt;
}

}  // namespace kin

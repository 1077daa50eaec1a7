#include "kin/grid_average.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "kin/error.hpp"
#include "kin/memory.hpp"
#include "kin/number_format.hpp"

namespace kin {

double GridAverage::mean(int i, int j, int k) const {
  const std::size_t c = index(i, j, k);
  return count[c] > 0 ? sum[c] / static_cast<double>(count[c]) : std::numeric_limits<double>::quiet_NaN();
}

Vec3 GridAverage::centre(int i, int j, int k) const {
  const int index[3] = {i, j, k};
  Vec3 lab{};
  for (int g = 0; g < 3; ++g) lab[axes[g]] = origin[g] + (g < dim ? index[g] + 0.5 : 0.0) * spacing[g];
  return lab;
}

GridAverage grid_average(const Frame& frame, std::string_view column, double cell, std::optional<Slab> slab) {
  if (!(cell > 0.0) || !std::isfinite(cell)) throw Error("the grid's cell size must be positive");
  if (slab && frame.dim != 3) throw UsageError("a slab is of a 3D frame; this one is 2D");
  const Box& box = frame.box;
  GridAverage g;
  g.dim = frame.dim == 3 && !slab ? 3 : 2;
  if (slab) {
    const int s = slab->axis;
    g.axes[0] = s == 0 ? 1 : 0;
    g.axes[1] = s == 2 ? 1 : 2;
    g.axes[2] = s;
    const double lo = box.lo[s], hi = box.lo[s] + box.length(s);
    if (!(slab->hi > lo && slab->lo < hi)) {
      throw UsageError("the slab " + format_number(slab->lo) + ":" + format_number(slab->hi) + " along " +
                       std::string(1, "xyz"[s]) + " is outside the box's [" + format_number(lo) + ", " +
                       format_number(hi) + "): no grain is in it");
    }
  }
  // Worked out before anything is allocated: cells far smaller than the grains are empty.
  double cells = 1.0;
  std::string size;
  for (int a = 0; a < g.dim; ++a) {
    const double c = std::max(1.0, std::round(box.length(g.axes[a]) / cell));
    cells *= c;
    size += (a ? " x " : "") + format_number(c);
  }
  const double grains = static_cast<double>(std::max<std::size_t>(frame.size(), 1));
  if (cells > 1e6 && cells > 1000.0 * grains) {
    throw Error("a grid of " + size + " cells for " + std::to_string(frame.size()) +
                " grains is over 1000 cells a grain: raise --cell");
  }
  require_memory(cells * 16.0, "a grid of " + size + " cells");
  for (int a = 0; a < g.dim; ++a) {
    g.n[a] = static_cast<int>(std::max(1.0, std::round(box.length(g.axes[a]) / cell)));
    g.spacing[a] = box.length(g.axes[a]) / g.n[a];
  }
  for (int a = 0; a < 3; ++a) g.origin[a] = box.lo[g.axes[a]];
  if (g.dim == 2) {
    g.spacing[2] = slab ? slab->hi - slab->lo : box.length(2);
    g.origin[2] = slab ? slab->lo : box.lo[2];
  }
  g.sum.assign(static_cast<std::size_t>(cells), 0.0);
  g.count.assign(g.sum.size(), 0);
  std::vector<double> converted;
  const auto values = frame.numbers(column, converted);
  const auto x = frame.real("x"), y = frame.real("y");
  const auto z = frame.dim == 3 ? frame.real("z") : std::span<const double>();
  const double z_centre = box.centre()[2];
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const double v = values[i];
    if (std::isnan(v)) continue;
    Vec3 r{x[i], y[i], frame.dim == 3 ? z[i] : z_centre};
    box.wrap_to_cuboid(r);
    if (slab && !(r[slab->axis] >= slab->lo && r[slab->axis] < slab->hi)) continue;
    int index[3] = {0, 0, 0};
    for (int a = 0; a < g.dim; ++a) {
      index[a] = std::clamp(static_cast<int>((r[g.axes[a]] - g.origin[a]) / g.spacing[a]), 0, g.n[a] - 1);
    }
    const std::size_t at = g.index(index[0], index[1], index[2]);
    g.sum[at] += v;
    ++g.count[at];
  }
  return g;
}

}  // namespace kin

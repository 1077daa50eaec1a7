#pragma once
// A column averaged over the cells of a regular lab grid, for pictures: gnuplot's "with image"
// for a 2D grid, ParaView for a 3D one. The grid covers the box's lab cuboid [lo, lo + L), a
// unit cell of the lattice whatever the tilt, the grains taken through their periodic and
// Lees-Edwards images into it; cells of about `cell` across (n = max(1, round(L/cell)) per
// edge). A 3D frame gives a 3D grid, or with a slab along an axis (z in [z0, z1), or x or y) a
// 2D grid over the other two axes of the grains in it. NaN values are left out; an empty cell
// has count 0 (its mean is NaN).
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "kin/frame.hpp"

namespace kin {

// The grains with lo <= r[axis] < hi (lab coordinates, after wrapping into the box's cuboid).
struct Slab {
  int axis = 2;  // 0, 1 or 2: x, y or z
  double lo = 0.0, hi = 0.0;
};

struct GridAverage {
  int dim = 2;              // of the grid
  int n[3] = {1, 1, 1};     // cells along the grid's axes i, j, k (1 along k for a 2D grid)
  int axes[3] = {0, 1, 2};  // the lab axis of each grid axis (a slab along y: x, z, then y)
  Vec3 origin{};            // the lower corner, along the grid's axes
  Vec3 spacing{1, 1, 1};    // cell sides, along the grid's axes
  std::vector<double> sum;
  std::vector<std::int64_t> count;  // [k][j][i], i along x fastest

  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n[0]) +
           static_cast<std::size_t>(i);
  }
  double mean(int i, int j, int k = 0) const;
  // The cell's centre in lab coordinates (x, y, z).
  Vec3 centre(int i, int j, int k = 0) const;
};

// Throws kin::Error when the grid would have over 1000 cells a grain (and over 10^6): no data
// justifies it; or more cells than memory holds; kin::UsageError for a slab of a 2D frame or
// one outside the box (its grid would be all empty).
GridAverage grid_average(const Frame& frame, std::string_view column, double cell,
                         std::optional<Slab> slab = std::nullopt);

}  // namespace kin

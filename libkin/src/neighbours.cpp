#include "kin/neighbours.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "kin/error.hpp"

namespace kin {

std::vector<NeighbourPair> find_pairs(const Box& box, int dim, std::span<const double> x, std::span<const double> y,
                                      std::span<const double> z, double cutoff) {
  NeighbourSearch search;
  const auto pairs = search.find(box, dim, x, y, z, cutoff);
  return {pairs.begin(), pairs.end()};
}

// Half stencil: each pair of neighbouring cells (with the shift between them) is visited
// once, the home cell with itself for pairs inside a cell. Offsets are those after (0,0,0) in
// lexicographic (d2, d1, d0) order.
std::vector<NeighbourSearch::Stencil> NeighbourSearch::half_stencil(int dim) {
  std::vector<Stencil> stencil;
  const int dz = dim == 3 ? 1 : 0;
  for (int d2 = -dz; d2 <= dz; ++d2) {
    for (int d1 = -1; d1 <= 1; ++d1) {
      for (int d0 = -1; d0 <= 1; ++d0) {
        if (d2 > 0 || (d2 == 0 && (d1 > 0 || (d1 == 0 && d0 > 0)))) stencil.push_back({{d0, d1, d2}});
      }
    }
  }
  return stencil;
}

NeighbourPair* NeighbourSearch::PairList::room_for(std::size_t more) {
  if (size + more > capacity) {
    const std::size_t grown = std::max(2 * capacity, size + more);
    auto bigger = std::make_unique_for_overwrite<NeighbourPair[]>(grown);
    std::copy(data.get(), data.get() + size, bigger.get());
    data = std::move(bigger);
    capacity = grown;
  }
  return data.get() + size;
}

// The pairs between the particles of two cells, j's cell displaced by `offset` (a sum of box
// vectors, shift_b of them along b), written from out on; returns the new end. Templated on
// the dimension so that the 2D inner loop touches two coordinates only; pointers are local so
// that the loop keeps them in registers. No branch on the data: every candidate is written
// (with i < j, the mirror pair when the cell order has them the other way) and the end moves
// on only for those in reach. At granular densities a third of the candidates are, and the
// branches this replaces were mispredicted often enough to cost more than the writes.
template <int D>
NeighbourPair* NeighbourSearch::cell_pairs(NeighbourPair* out, std::uint32_t begin_i, std::uint32_t end_i,
                                           std::uint32_t begin_j, std::uint32_t end_j, const Vec3& offset, int shift_b,
                                           double cut2) const {
  const double* sx = sx_.data();
  const double* sy = sy_.data();
  const double* sz = sz_.data();
  const int* image_y = sorted_image_y_.data();
  const std::uint32_t* order = order_.data();
  const bool same_cell = begin_i == begin_j;
  for (std::uint32_t pi = begin_i; pi < end_i; ++pi) {
    const double xi = sx[pi], yi = sy[pi], zi = D == 3 ? sz[pi] : 0.0;
    const std::uint32_t oi = order[pi];
    const int image_i = shift_b + image_y[pi];
    for (std::uint32_t pj = same_cell ? pi + 1 : begin_j; pj < end_j; ++pj) {
      const double dx = sx[pj] + offset[0] - xi;
      const double dy = sy[pj] + offset[1] - yi;
      const double dz = D == 3 ? sz[pj] + offset[2] - zi : 0.0;
      const std::uint32_t oj = order[pj];
      const int image = image_i - image_y[pj];
      const bool flip = oj < oi;
      const double sign = flip ? -1.0 : 1.0;
      *out = {flip ? oj : oi, flip ? oi : oj, {sign * dx, sign * dy, sign * dz}, flip ? -image : image};
      out += dx * dx + dy * dy + dz * dz < cut2;
    }
  }
  return out;
}

void NeighbourSearch::build(const Box& box, int dim, std::span<const double> x, std::span<const double> y,
                            std::span<const double> z, double cutoff) {
  const std::size_t n = x.size();
  if (!(cutoff > 0.0)) throw Error("neighbour cutoff must be positive");
  if (y.size() != n || (dim == 3 && z.size() != n)) throw Error("position columns differ in length");
  if (n >= (std::size_t{1} << 32)) throw Error("too many particles for the neighbour list");
  const auto widths = box.face_distances(dim);

  for (int a = 0; a < dim; ++a) {
    if (box.periodic[a] && cutoff > 0.5 * widths[a]) {
      throw Error("neighbour cutoff " + std::to_string(cutoff) + " exceeds half the box width " +
                  std::to_string(widths[a]) + " along axis " + std::to_string(a));
    }
  }
  // Cells of at least the cutoff across, in fractional coordinates; on a periodic axis, at
  // least one cell. The half-width check above means no pair can see two images of the other.
  // (Cells of half the cutoff with a 5-wide stencil try fewer distances but were slower here:
  // the per-cell overhead outweighs them at granular densities, a few grains per cell.)
  dim_ = dim;
  cut2_ = cutoff * cutoff;
  periodic_ = box.periodic;
  box_ = box;
  auto& cells = cells_;
  cells = {1, 1, 1};
  for (int a = 0; a < dim; ++a) {
    const double fit = widths[a] / cutoff;  // (inf for a tiny cutoff, NaN never cast)
    cells[a] = fit >= 1.0 ? static_cast<int>(std::min(fit, double{1 << 20})) : 1;
  }
  // At most a few cells a particle: 300 grains in a box 10^5 wide made 2.5 x 10^9 cells of the
  // cutoff (4 GB of cell starts, and a 32-bit cell index past its range). Cells wider than the
  // cutoff find the same pairs; halving the finest axis keeps them near-cubic.
  const std::size_t most_cells = std::max<std::size_t>(64, 4 * n);
  while (static_cast<std::size_t>(cells[0]) * cells[1] * cells[2] > most_cells) {
    int& finest = *std::max_element(cells.begin(), cells.begin() + dim);
    finest = (finest + 1) / 2;
  }
  const std::size_t ncells = static_cast<std::size_t>(cells[0]) * cells[1] * cells[2];

  // Wrapped positions, the wrap count along b, and the cell of each particle.
  r_.resize(n);
  image_y_.resize(n);
  cell_of_.resize(n);
  const double z_centre = box.centre()[2];
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p{x[i], y[i], dim == 3 ? z[i] : z_centre};
    const Vec3 s = box.to_fractional(p);
    const auto wraps = box.wrap(p);  // the point is now wraps[a] edges back along each axis
    std::array<int, 3> c{0, 0, 0};
    for (int a = 0; a < dim; ++a) {
      const double cell = std::floor((s[a] - wraps[a]) * cells[a]);
      c[a] = cell >= 1.0 ? static_cast<int>(std::min(cell, static_cast<double>(cells[a] - 1))) : 0;
    }
    r_[i] = p;
    image_y_[i] = wraps[1];
    cell_of_[i] = static_cast<std::uint32_t>((c[2] * cells[1] + c[1]) * cells[0] + c[0]);
  }
  // Particles sorted by cell (counting sort): start[c] .. start[c+1] in `order`.
  start_.assign(ncells + 1, 0);
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) ++start_[cell_of_[i] + 1];
  for (std::size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  // Coordinates in cell order, one array each, so that the inner loops read memory in sequence.
  sx_.resize(n);
  sy_.resize(n);
  sz_.resize(n);
  sorted_image_y_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order_[k];
    sx_[k] = r_[i][0];
    sy_[k] = r_[i][1];
    sz_[k] = r_[i][2];
    sorted_image_y_[k] = image_y_[i];
  }
}

bool NeighbourSearch::stencil_cell(const std::array<int, 3>& home, const int (&d)[3], std::uint32_t& other,
                                   Vec3& offset, int& shift_b) const {
  int m[3], shift[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    const int o = home[a] + d[a];
    m[a] = o;
    if (o < 0 || o >= cells_[a]) {
      if (a >= dim_ || !periodic_[a]) return false;
      shift[a] = o < 0 ? -1 : 1;
      m[a] = o - shift[a] * cells_[a];
    }
  }
  other = static_cast<std::uint32_t>((m[2] * cells_[1] + m[1]) * cells_[0] + m[0]);
  offset = box_.image_shift(shift[0], shift[1], shift[2]);
  shift_b = shift[1];
  return true;
}

std::span<const NeighbourPair> NeighbourSearch::find(const Box& box, int dim, std::span<const double> x,
                                                     std::span<const double> y, std::span<const double> z,
                                                     double cutoff) {
  build(box, dim, x, y, z, cutoff);
  const auto& cells = cells_;
  const auto stencil = half_stencil(dim);
  const double cut2 = cut2_;
  // One slab of cells (fixed c2, c1) at a time: its pairs, home cell by home cell.
  const std::uint32_t* start = start_.data();
  auto slab_pairs = [&](int slab, PairList& out) {
    const int c1 = slab % cells[1], c2 = slab / cells[1];
    for (int c0 = 0; c0 < cells[0]; ++c0) {
      const std::uint32_t home = static_cast<std::uint32_t>((c2 * cells[1] + c1) * cells[0] + c0);
      const std::uint32_t begin_i = start[home], end_i = start[home + 1];
      if (begin_i == end_i) continue;
      // The home cell's pairs with the cell [begin_j, end_j), displaced as given.
      auto add_pairs = [&](std::uint32_t begin_j, std::uint32_t end_j, const Vec3& offset, int shift_b) {
        NeighbourPair* end = out.room_for(std::size_t{end_i - begin_i} * (end_j - begin_j));
        end = dim == 2 ? cell_pairs<2>(end, begin_i, end_i, begin_j, end_j, offset, shift_b, cut2)
                       : cell_pairs<3>(end, begin_i, end_i, begin_j, end_j, offset, shift_b, cut2);
        out.size = static_cast<std::size_t>(end - out.data.get());
      };
      add_pairs(begin_i, end_i, {0.0, 0.0, 0.0}, 0);
      for (const auto& st : stencil) {
        std::uint32_t other;
        Vec3 offset;
        int shift_b;
        if (!stencil_cell({c0, c1, c2}, st.d, other, offset, shift_b)) continue;
        if (start[other] != start[other + 1]) add_pairs(start[other], start[other + 1], offset, shift_b);
      }
    }
  };
  const int slabs = cells[1] * cells[2];
  pairs_.size = 0;
  if (omp_get_max_threads() == 1 || omp_in_parallel()) {
    // One thread (the tools run small frames one per thread): straight into the list.
    for (int slab = 0; slab < slabs; ++slab) slab_pairs(slab, pairs_);
    return {pairs_.data.get(), pairs_.size};
  }
  // Slabs in parallel, joined in order, so the pair order does not depend on the thread count.
  found_.resize(static_cast<std::size_t>(slabs));
  for (auto& f : found_) f.size = 0;
#pragma omp parallel for schedule(dynamic, 4)
  for (int slab = 0; slab < slabs; ++slab) slab_pairs(slab, found_[static_cast<std::size_t>(slab)]);
  std::size_t total = 0;
  for (const auto& f : found_) total += f.size;
  NeighbourPair* end = pairs_.room_for(total);
  for (const auto& f : found_) end = std::copy(f.data.get(), f.data.get() + f.size, end);
  pairs_.size = total;
  return {pairs_.data.get(), pairs_.size};
}

}  // namespace kin

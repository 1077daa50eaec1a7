#include "kin/neighbours.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "kin/error.hpp"

namespace kin {

namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// Distance between opposite faces of the cell along each edge direction: the volume over the
// area of the face the other edges span (in 2D, the area over the other edge's length).
std::array<double, 3> face_distances(const Box& box, int dim) {
  const auto e = box.edges();
  if (dim == 2) {
    const double area = box.length(0) * box.length(1);
    return {area / std::hypot(e[1][0], e[1][1]), area / box.length(0), 1.0};
  }
  const double volume = box.length(0) * box.length(1) * box.length(2);
  return {volume / norm(cross(e[1], e[2])), volume / norm(cross(e[0], e[2])), volume / norm(cross(e[0], e[1]))};
}

}  // namespace

std::vector<NeighbourPair> find_pairs(const Box& box, int dim, std::span<const double> x, std::span<const double> y,
                                      std::span<const double> z, double cutoff) {
  NeighbourSearch search;
  return search.find(box, dim, x, y, z, cutoff);
}

const std::vector<NeighbourPair>& NeighbourSearch::find(const Box& box, int dim, std::span<const double> x,
                                                        std::span<const double> y, std::span<const double> z,
                                                        double cutoff) {
  const std::size_t n = x.size();
  if (!(cutoff > 0.0)) throw Error("neighbour cutoff must be positive");
  if (y.size() != n || (dim == 3 && z.size() != n)) throw Error("position columns differ in length");
  if (n >= (std::size_t{1} << 32)) throw Error("too many particles for the neighbour list");
  const auto widths = face_distances(box, dim);
  const auto e = box.edges();

  // Cells of at least the cutoff across, in fractional coordinates; on a periodic axis, at
  // least one cell and no pair may see two images of the other.
  std::array<int, 3> cells{1, 1, 1};
  for (int a = 0; a < dim; ++a) {
    if (box.periodic[a] && cutoff > 0.5 * widths[a]) {
      throw Error("neighbour cutoff " + std::to_string(cutoff) + " exceeds half the box width " +
                  std::to_string(widths[a]) + " along axis " + std::to_string(a));
    }
    cells[a] = std::clamp(static_cast<int>(widths[a] / cutoff), 1, 1 << 20);
  }
  const std::size_t ncells = static_cast<std::size_t>(cells[0]) * cells[1] * cells[2];

  // Wrapped fractional positions, the wrap counts, and the cell of each particle.
  auto& r = r_;
  auto& wrapped = wrapped_;
  auto& cell_of = cell_of_;
  r.resize(n);
  wrapped.resize(n);
  cell_of.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p{x[i], y[i], dim == 3 ? z[i] : box.centre()[2]};
    wrapped[i] = box.wrap(p);
    r[i] = p;
    const Vec3 s = box.to_fractional(p);
    std::array<int, 3> c{0, 0, 0};
    for (int a = 0; a < dim; ++a) c[a] = std::clamp(static_cast<int>(std::floor(s[a] * cells[a])), 0, cells[a] - 1);
    cell_of[i] = static_cast<std::uint32_t>((c[2] * cells[1] + c[1]) * cells[0] + c[0]);
  }
  // Particles sorted by cell (counting sort): start[c] .. start[c+1] in `order`.
  auto& start = start_;
  auto& order = order_;
  start.assign(ncells + 1, 0);
  order.resize(n);
  for (std::size_t i = 0; i < n; ++i) ++start[cell_of[i] + 1];
  for (std::size_t c = 0; c < ncells; ++c) start[c + 1] += start[c];
  fill_.assign(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill_[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  // Positions in cell order, so that the inner loops read memory in sequence.
  auto& sorted = sorted_;
  sorted.resize(n);
  for (std::size_t k = 0; k < n; ++k) sorted[k] = r[order[k]];

  // Half stencil: each pair of cells (with the shift between them) is visited once, the home
  // cell with itself for pairs inside a cell. Offsets are those after (0,0,0) in
  // lexicographic (d2, d1, d0) order.
  struct Offset {
    int d[3];
  };
  std::vector<Offset> stencil;
  const int dz = dim == 3 ? 1 : 0;
  for (int d2 = -dz; d2 <= dz; ++d2) {
    for (int d1 = -1; d1 <= 1; ++d1) {
      for (int d0 = -1; d0 <= 1; ++d0) {
        if (d2 > 0 || (d2 == 0 && (d1 > 0 || (d1 == 0 && d0 > 0)))) stencil.push_back({{d0, d1, d2}});
      }
    }
  }
  const double cut2 = cutoff * cutoff;
  // One slab of cells (fixed c2, c1) per task; slabs are joined in order, so the pair order
  // does not depend on the thread count.
  const int slabs = cells[1] * cells[2];
  auto& found = found_;
  found.resize(static_cast<std::size_t>(slabs));
  for (auto& f : found) f.clear();
  // pi, pj: places in cell order.
  auto add_pair = [&](std::vector<NeighbourPair>& out, std::uint32_t pi, std::uint32_t pj, const Vec3& offset, int shift_b) {
    const Vec3& ri = sorted[pi];
    const Vec3& rj = sorted[pj];
    Vec3 dr{rj[0] + offset[0] - ri[0], rj[1] + offset[1] - ri[1], rj[2] + offset[2] - ri[2]};
    if (dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2] >= cut2) return;
    std::uint32_t i = order[pi], j = order[pj];
    int image = shift_b - wrapped[j][1] + wrapped[i][1];
    if (j < i) {  // report with i < j: the mirror pair
      std::swap(i, j);
      dr = {-dr[0], -dr[1], -dr[2]};
      image = -image;
    }
    out.push_back({i, j, dr, image});
  };
#pragma omp parallel for schedule(dynamic, 4)
  for (int slab = 0; slab < slabs; ++slab) {
    const int c1 = slab % cells[1], c2 = slab / cells[1];
    auto& out = found[static_cast<std::size_t>(slab)];
    for (int c0 = 0; c0 < cells[0]; ++c0) {
      const std::uint32_t home = static_cast<std::uint32_t>((c2 * cells[1] + c1) * cells[0] + c0);
      for (std::uint32_t pi = start[home]; pi < start[home + 1]; ++pi) {
        for (std::uint32_t pj = pi + 1; pj < start[home + 1]; ++pj) add_pair(out, pi, pj, {0, 0, 0}, 0);
      }
      for (const Offset& st : stencil) {
        const int o[3] = {c0 + st.d[0], c1 + st.d[1], c2 + st.d[2]};
        int m[3], shift[3] = {0, 0, 0};
        bool outside = false;
        for (int a = 0; a < 3; ++a) {
          m[a] = o[a];
          if (o[a] < 0 || o[a] >= cells[a]) {
            if (a >= dim || !box.periodic[a]) {
              outside = true;
              break;
            }
            shift[a] = o[a] < 0 ? -1 : 1;
            m[a] = o[a] - shift[a] * cells[a];
          }
        }
        if (outside) continue;
        const std::uint32_t other = static_cast<std::uint32_t>((m[2] * cells[1] + m[1]) * cells[0] + m[0]);
        Vec3 offset{0.0, 0.0, 0.0};
        for (int a = 0; a < 3; ++a) {
          for (int k = 0; k < 3; ++k) offset[k] += shift[a] * e[a][k];
        }
        for (std::uint32_t pi = start[home]; pi < start[home + 1]; ++pi) {
          for (std::uint32_t pj = start[other]; pj < start[other + 1]; ++pj) add_pair(out, pi, pj, offset, shift[1]);
        }
      }
    }
  }
  std::size_t total = 0;
  for (const auto& f : found) total += f.size();
  auto& pairs = pairs_;
  pairs.clear();
  pairs.reserve(total);
  for (const auto& f : found) pairs.insert(pairs.end(), f.begin(), f.end());
  return pairs;
}

}  // namespace kin

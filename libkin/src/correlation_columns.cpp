#include "correlation_columns.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kin::detail {

namespace {

// Columns at least reach / 2 across: the grains within reach of a point lie in the 5 columns
// (5 x 5 in 3D) about its own. Finer columns gather fewer grains beyond reach but cost more
// searches along y.
constexpr int kStencil = 2;
// Weights computed afresh every this many steps along a run, so that the products of the
// recurrence (each a rounding) stay within 16 roundings of the exponential.
constexpr int kReseed = 16;

int floor_div(int a, int n) { return a >= 0 ? a / n : -((-a + n - 1) / n); }

// The grains binned by their place across the line, (x, z) in the lattice of the box's edges
// a and c (2D: x along a), y ascending in each column; positions moved to the image whose
// lattice coordinates lie in [0, 1), so that a column's image shift is whole edges.
struct Columns {
  int n[2] = {1, 1};  // columns along a (x) and c (z)
  double lo_x, lo_z, lx, lz, xz;
  std::vector<std::uint32_t> start;
  std::vector<double> x, y, z, v;

  Columns(const Box& box, int d, double reach, const std::vector<Vec3>& r, const std::vector<double>& values)
      : lo_x(box.lo[0]), lo_z(box.lo[2]), lx(box.length(0)), lz(box.length(2)), xz(d == 3 ? box.xz : 0.0) {
    // The distance between lines of equal coordinate along a, and along c.
    const double across_a = d == 3 ? lx * lz / std::hypot(xz, lz) : lx;
    n[0] = static_cast<int>(across_a * kStencil / reach);
    n[1] = d == 3 ? static_cast<int>(lz * kStencil / reach) : 1;
    const std::size_t count = r.size();
    // A few grains in a large box: no more columns than a few per grain (wider columns still
    // hold every grain within reach in the stencil, only more beyond it).
    const double most = 4.0 * static_cast<double>(count) + 64.0;
    if (static_cast<double>(n[0]) * n[1] > most) {
      const double shrink = std::sqrt(static_cast<double>(n[0]) * n[1] / most);
      n[0] = std::max(2 * kStencil + 1, static_cast<int>(n[0] / (d == 3 ? shrink : shrink * shrink)));
      if (d == 3) n[1] = std::max(2 * kStencil + 1, static_cast<int>(n[1] / shrink));
    }
    std::vector<std::uint32_t> cell(count);
    std::vector<Vec3> moved(r);
    start.assign(static_cast<std::size_t>(n[0]) * n[1] + 1, 0);
    for (std::size_t i = 0; i < count; ++i) {
      Vec3& p = moved[i];
      double w = d == 3 ? (p[2] - lo_z) / lz : 0.0;
      const double fw = std::floor(w);
      p[2] -= fw * lz, p[0] -= fw * xz, w -= fw;
      double u = (p[0] - lo_x - w * xz) / lx;
      const double fu = std::floor(u);
      p[0] -= fu * lx, u -= fu;
      const int iu = std::clamp(static_cast<int>(u * n[0]), 0, n[0] - 1);
      const int iw = std::clamp(static_cast<int>(w * n[1]), 0, n[1] - 1);
      cell[i] = static_cast<std::uint32_t>(iw * n[0] + iu);
      ++start[cell[i] + 1];
    }
    for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
    std::vector<std::uint32_t> order(count), fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < count; ++i) order[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
    for (std::size_t c = 0; c + 1 < start.size(); ++c) {  // y ascending, ties in grain order
      std::sort(order.begin() + start[c], order.begin() + start[c + 1], [&](std::uint32_t a, std::uint32_t b) {
        return moved[a][1] < moved[b][1] || (moved[a][1] == moved[b][1] && a < b);
      });
    }
    x.resize(count), y.resize(count), z.resize(count), v.resize(count);
    for (std::size_t e = 0; e < count; ++e) {
      const Vec3& p = moved[order[e]];
      x[e] = p[0], y[e] = p[1], z[e] = p[2], v[e] = values[order[e]];
    }
  }
};

// The separations' layout: ascending, and whether in equal steps (to 1e-9 of a step).
struct Separations {
  std::span<const double> d;
  bool ascending = true, uniform = false;
  double step = 0.0, inv_step = 0.0;

  explicit Separations(std::span<const double> deltas) : d(deltas) {
    for (std::size_t k = 1; k < d.size(); ++k) ascending = ascending && d[k] > d[k - 1];
    if (!ascending || d.size() < 2) return;
    step = (d.back() - d.front()) / static_cast<double>(d.size() - 1);
    uniform = true;
    for (std::size_t k = 0; k < d.size(); ++k)
      uniform = uniform && std::abs(d[k] - (d.front() + static_cast<double>(k) * step)) <= 1e-9 * step;
    inv_step = 1.0 / step;
  }
  // The separations k0..k1 whose points a grain at (dxz^2, dy) may be within reach of: a
  // superset by one each side of |dy - D_k| < half, made exact by the caller.
  void window(double dy, double half, int& k0, int& k1) const {
    const int last = static_cast<int>(d.size()) - 1;
    if (uniform) {
      const double a = std::ceil((dy - half - d.front()) * inv_step) - 1.0;
      const double b = std::floor((dy + half - d.front()) * inv_step) + 1.0;
      k0 = static_cast<int>(std::clamp(a, 0.0, static_cast<double>(last) + 1.0));
      k1 = static_cast<int>(std::clamp(b, -1.0, static_cast<double>(last)));
      return;
    }
    k0 = std::max(0, static_cast<int>(std::lower_bound(d.begin(), d.end(), dy - half) - d.begin()) - 1);
    k1 = std::min(last, static_cast<int>(std::upper_bound(d.begin(), d.end(), dy + half) - d.begin()));
  }
};

struct Scratch {
  std::vector<double> dxz2, dy, v;
  std::vector<double> sum_w, sum_wv;
};

}  // namespace

bool correlation_by_columns(const Box& box, int dim, const std::vector<Vec3>& r, const std::vector<double>& v,
                            std::span<const double> deltas, double width, double reach,
                            std::vector<double>& contribution) {
  if (dim == 3 && box.yz != 0.0) return false;
  const Separations sep(deltas);
  if (!sep.ascending || r.empty()) return false;
  const Columns columns(box, dim, reach, r, v);
  for (int a = 0; a < (dim == 3 ? 2 : 1); ++a) {
    if (columns.n[a] < 2 * kStencil + 1) return false;  // a column would be visited twice
  }

  const std::size_t m = r.size(), k_count = deltas.size();
  const double reach2 = reach * reach, inv_l2 = 1.0 / (width * width);
  const double ly = box.length(1), xy = box.xy;
  const double decay = std::exp(-2.0 * sep.step * sep.step * inv_l2);
  const auto [y_min, y_max] = std::minmax_element(columns.y.begin(), columns.y.end());
  const double grains_low = *y_min, grains_high = *y_max;
  const int nu = columns.n[0], nw = columns.n[1];
  const int w_span = dim == 3 ? 2 * kStencil + 1 : 1;
#pragma omp parallel
  {
    Scratch s;
    s.sum_w.resize(k_count), s.sum_wv.resize(k_count);
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t ii = 0; ii < static_cast<std::int64_t>(m); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const Vec3& p = r[i];
      const double line_low = p[1] + deltas.front() - reach, line_high = p[1] + deltas.back() + reach;
      // The images along b (across y) with grains on the line's stretch of y.
      const int b_first = static_cast<int>(std::ceil((line_low - grains_high) / ly));
      const int b_last = static_cast<int>(std::floor((line_high - grains_low) / ly));
      std::size_t kept = 0;
      for (int b = b_first; b <= b_last; ++b) {
        // Grains whose image across b (and whole a, c) lies near the line: near x - b xy.
        const double qx = p[0] - b * xy, qw = dim == 3 ? (p[2] - columns.lo_z) / columns.lz : 0.0;
        const double qu = (qx - columns.lo_x - qw * columns.xz) / columns.lx;
        const int iu = static_cast<int>(std::floor(qu * nu)), iw = static_cast<int>(std::floor(qw * nw));
        for (int ow = 0; ow < w_span; ++ow) {
          const int cw = dim == 3 ? iw - kStencil + ow : 0;
          const int c = floor_div(cw, nw);
          const int jw = cw - c * nw;
          for (int ou = -kStencil; ou <= kStencil; ++ou) {
            const int cu = iu + ou;
            const int a = floor_div(cu, nu);
            const int ju = cu - a * nu;
            const double ox = a * columns.lx + c * columns.xz + b * xy - p[0];
            const double oy = b * ly - p[1];
            const double oz = dim == 3 ? c * columns.lz - p[2] : 0.0;
            const std::size_t column = static_cast<std::size_t>(jw) * nu + ju;
            const double* gy = columns.y.data();
            const double* begin =
                std::lower_bound(gy + columns.start[column], gy + columns.start[column + 1], line_low - b * ly);
            const double* end = std::upper_bound(begin, gy + columns.start[column + 1], line_high - b * ly);
            const std::size_t e0 = static_cast<std::size_t>(begin - gy), e1 = static_cast<std::size_t>(end - gy);
            if (s.dxz2.size() < kept + (e1 - e0)) {
              s.dxz2.resize(2 * (kept + (e1 - e0)));
              s.dy.resize(s.dxz2.size()), s.v.resize(s.dxz2.size());
            }
            double* __restrict dxz2s = s.dxz2.data();
            double* __restrict dys = s.dy.data();
            double* __restrict vs = s.v.data();
            const double* __restrict gx = columns.x.data();
            const double* __restrict gz = columns.z.data();
            const double* __restrict gv = columns.v.data();
            for (std::size_t e = e0; e < e1; ++e) {  // branch-free, as CorrelationAlongY's other path
              const double dx = gx[e] + ox, dz = dim == 3 ? gz[e] + oz : 0.0;
              const double d2 = dx * dx + dz * dz;
              dxz2s[kept] = d2;
              dys[kept] = gy[e] + oy;
              vs[kept] = gv[e];
              kept += d2 < reach2;
            }
          }
        }
      }
      std::fill(s.sum_w.begin(), s.sum_w.end(), 0.0);
      std::fill(s.sum_wv.begin(), s.sum_wv.end(), 0.0);
      for (std::size_t g = 0; g < kept; ++g) {
        const double dxz2 = s.dxz2[g], dy = s.dy[g], vg = s.v[g];
        int k0, k1;
        sep.window(dy, std::sqrt(reach2 - dxz2), k0, k1);
        auto d2_at = [&](int k) {
          const double t = dy - deltas[static_cast<std::size_t>(k)];
          return dxz2 + t * t;
        };
        while (k0 <= k1 && !(d2_at(k0) < reach2)) ++k0;
        while (k1 >= k0 && !(d2_at(k1) < reach2)) --k1;
        if (!sep.uniform) {
          for (int k = k0; k <= k1; ++k) {
            const double w = std::exp(-d2_at(k) * inv_l2);
            s.sum_w[static_cast<std::size_t>(k)] += w;
            s.sum_wv[static_cast<std::size_t>(k)] += w * vg;
          }
          continue;
        }
        double w = 0.0, rho = 0.0;
        for (int k = k0; k <= k1; ++k) {
          if ((k - k0) % kReseed == 0) {
            const double t = dy - deltas[static_cast<std::size_t>(k)];
            w = std::exp(-(dxz2 + t * t) * inv_l2);
            rho = std::exp((2.0 * sep.step * t - sep.step * sep.step) * inv_l2);
          }
          s.sum_w[static_cast<std::size_t>(k)] += w;
          s.sum_wv[static_cast<std::size_t>(k)] += w * vg;
          w *= rho;
          rho *= decay;
        }
      }
      for (std::size_t k = 0; k < k_count; ++k) {
        contribution[i * k_count + k] = s.sum_w[k] > 0.0 ? v[i] * (s.sum_wv[k] / s.sum_w[k]) : 0.0;
      }
    }
  }
  return true;
}

}  // namespace kin::detail

#include "kin/rev.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "kin/error.hpp"

namespace kin {
namespace {

// c4(n): E[s] / sigma for the ddof-1 standard deviation s of n normal samples.
double c4(double n) {
  return std::sqrt(2.0 / (n - 1.0)) * std::exp(std::lgamma(n / 2.0) - std::lgamma((n - 1.0) / 2.0));
}

struct Field {
  Box box;
  std::vector<double> x, y, v;
};

// Grains on a square lattice of spacing 1 (offset by half a spacing), the value constant over
// square blocks of side b (b an integer: b^2 grains per block) and independent N(0,1) between
// blocks; optionally tilted (a Lees-Edwards box: blocks are taken in fractional coordinates).
Field block_field(int blocks, int b, double tilt, std::uint64_t seed) {
  Field f;
  const double l = blocks * b;
  f.box.lengths = {l, l, 1.0};
  f.box.xy = tilt * l;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> block(static_cast<std::size_t>(blocks * blocks));
  for (double& v : block) v = g(rng);
  for (int j = 0; j < blocks * b; ++j) {
    for (int i = 0; i < blocks * b; ++i) {
      const Vec3 r = f.box.from_fractional({(i + 0.5) / l, (j + 0.5) / l, 0.5});
      f.x.push_back(r[0]);
      f.y.push_back(r[1]);
      f.v.push_back(block[static_cast<std::size_t>((j / b) * blocks + i / b)]);
    }
  }
  return f;
}

TEST(Rev, BlockFieldFollowsTheAnalyticCurve) {
  const int b = 4, blocks = 24;
  // W = b/2 (cells inside blocks), then k b for k dividing the 24 blocks of an edge: a cell of
  // side k b holds k^2 whole blocks of b^2 grains each, so its ddof-0 sigma is that of k^2
  // normal values.
  const std::vector<int> ks{0, 1, 2, 3, 4, 6, 8, 12};
  std::vector<double> widths;
  for (const int k : ks) widths.push_back(k == 0 ? 0.5 * b : k * b);
  RevAccumulator rev(widths, {.ddof = 0});
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Field f = block_field(blocks, b, seed % 2 ? 0.3 : 0.0, seed);
    rev.add(f.box, 2, f.x, f.y, {}, f.v);
  }
  const RevCurve& c = rev.curve();
  std::vector<double> measured, analytic;
  for (std::size_t k = 0; k < widths.size(); ++k) {
    const double m = ks[k] == 0 ? 1.0 : static_cast<double>(ks[k] * ks[k]);  // blocks per cell
    const double expected = m == 1.0 ? 0.0 : std::sqrt((m - 1.0) / m) * c4(m);
    measured.push_back(c.mean_sigma(k));
    analytic.push_back(expected);
    // Sampling error of a mean over cells: sigma of s over sqrt(cells).
    const double spread = std::sqrt(std::max(0.0, (m - 1.0) / m - expected * expected));
    EXPECT_NEAR(measured.back(), expected, 4.0 * spread / std::sqrt(static_cast<double>(c.cells[k])) + 1e-12)
        << "W=" << widths[k];
  }
  EXPECT_LT(measured[0], 1e-14);  // zero but for the rounding of a cell's mean
  EXPECT_LT(measured[1], 1e-14);
  const auto w0 = rev_size(widths, measured, 0.95);
  const auto w0_analytic = rev_size(widths, analytic, 0.95);
  ASSERT_TRUE(w0 && w0_analytic);
  EXPECT_GT(*w0_analytic, 3.0 * b);
  EXPECT_LT(*w0_analytic, 4.0 * b);
  EXPECT_NEAR(*w0, *w0_analytic, 0.15 * b);
}

// The same in 3D: grains on a cubic lattice, the value constant over cubes of side b.
struct Field3 {
  Box box;
  std::vector<double> x, y, z, v;
};

Field3 block_field_3d(int blocks, int b, double tilt, std::uint64_t seed) {
  Field3 f;
  const double l = blocks * b;
  f.box.lengths = {l, l, l};
  f.box.xy = tilt * l;
  f.box.xz = -0.5 * tilt * l;
  f.box.yz = 0.25 * tilt * l;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> block(static_cast<std::size_t>(blocks * blocks * blocks));
  for (double& v : block) v = g(rng);
  for (int k = 0; k < blocks * b; ++k) {
    for (int j = 0; j < blocks * b; ++j) {
      for (int i = 0; i < blocks * b; ++i) {
        const Vec3 r = f.box.from_fractional({(i + 0.5) / l, (j + 0.5) / l, (k + 0.5) / l});
        f.x.push_back(r[0]);
        f.y.push_back(r[1]);
        f.z.push_back(r[2]);
        f.v.push_back(block[static_cast<std::size_t>(((k / b) * blocks + j / b) * blocks + i / b)]);
      }
    }
  }
  return f;
}

TEST(Rev, CubicCellsOfA3DBlockFieldFollowTheAnalyticCurveInAnyTilt) {
  const int b = 3, blocks = 12;
  // A cubic cell of side k b holds k^3 whole blocks: its ddof-0 sigma is that of k^3 normals.
  const std::vector<int> ks{1, 2, 3, 4, 6};
  std::vector<double> widths;
  for (const int k : ks) widths.push_back(k * b);
  RevAccumulator straight(widths, {.ddof = 0}), tilted(widths, {.ddof = 0});
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Field3 f = block_field_3d(blocks, b, 0.0, seed);
    straight.add(f.box, 3, f.x, f.y, f.z, f.v);
    const Field3 t = block_field_3d(blocks, b, 0.3, seed);
    tilted.add(t.box, 3, t.x, t.y, t.z, t.v);
  }
  const RevCurve& c = straight.curve();
  std::vector<double> measured, analytic;
  for (std::size_t k = 0; k < widths.size(); ++k) {
    const double m = static_cast<double>(ks[k] * ks[k] * ks[k]);
    const double expected = m == 1.0 ? 0.0 : std::sqrt((m - 1.0) / m) * c4(m);
    const double spread = std::sqrt(std::max(0.0, (m - 1.0) / m - expected * expected));
    measured.push_back(c.mean_sigma(k));
    analytic.push_back(expected);
    EXPECT_NEAR(measured.back(), expected, 4.0 * spread / std::sqrt(static_cast<double>(c.cells[k])) + 1e-12)
        << "W=" << widths[k];
    EXPECT_EQ(c.cell_z[k], widths[k]);
  }
  EXPECT_LT(measured[0], 1e-14);
  const auto w0 = rev_size(widths, measured, 0.95), w0_analytic = rev_size(widths, analytic, 0.95);
  ASSERT_TRUE(w0 && w0_analytic);
  EXPECT_NEAR(*w0, *w0_analytic, 0.1 * b);
  // The same field in a box tilted in xy, xz and yz: cells in the box's own coordinates hold
  // the same grains, so the curve is the same, bit for bit.
  EXPECT_EQ(tilted.curve().sigma_sum, c.sigma_sum);
  EXPECT_EQ(tilted.curve().cells, c.cells);
}

TEST(Rev, TheDefaultExactCellsOfBlocksThatDoNotDivideTheBoxFollowTheAnalyticCurve) {
  // Blocks of side 4 from the lower corner of a 30 x 30 box: 7 whole blocks and a strip of 2
  // per edge. Exact cells of side 4k from the same corner, the remainder dropped, hold k^2 whole
  // blocks each (W = 8: 3 cells per edge, 24 of 30); tiled cells (30/round(30/W)) straddle them.
  const double l = 30.0;
  const int b = 4;
  auto field = [&](std::uint64_t seed) {
    Field f;
    f.box.lengths = {l, l, 1.0};
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    const int per_edge = 8;  // the eighth block is the strip
    std::vector<double> block(per_edge * per_edge);
    for (double& v : block) v = g(rng);
    for (int j = 0; j < 30; ++j) {
      for (int i = 0; i < 30; ++i) {
        f.x.push_back(i + 0.5);
        f.y.push_back(j + 0.5);
        f.v.push_back(block[static_cast<std::size_t>((j / b) * per_edge + i / b)]);
      }
    }
    return f;
  };
  const std::vector<double> widths{4, 8, 12};
  RevAccumulator exact(widths);  // the default: exact cells, the strip dropped, ddof 0
  RevAccumulator partial(widths, {.ddof = 0, .cells = RevCells::Exact, .keep_partial = true});
  RevAccumulator tiled(widths, {.ddof = 0, .cells = RevCells::Tiled});
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Field f = field(seed);
    exact.add(f.box, 2, f.x, f.y, {}, f.v);
    partial.add(f.box, 2, f.x, f.y, {}, f.v);
    tiled.add(f.box, 2, f.x, f.y, {}, f.v);
  }
  const RevCurve& c = exact.curve();
  for (std::size_t k = 0; k < widths.size(); ++k) {
    const double m = (widths[k] / b) * (widths[k] / b);
    const double expected = m == 1.0 ? 0.0 : std::sqrt((m - 1.0) / m) * c4(m);
    const double spread = std::sqrt(std::max(0.0, (m - 1.0) / m - expected * expected));
    EXPECT_NEAR(c.mean_sigma(k), expected, 4.0 * spread / std::sqrt(static_cast<double>(c.cells[k])) + 1e-12)
        << "W=" << widths[k];
    EXPECT_EQ(c.cell_x[k], widths[k]);
    const double whole = std::floor(l / widths[k]);
    EXPECT_EQ(c.cells[k], static_cast<std::int64_t>(40 * whole * whole));
    // Partial cells add the strip: (whole + 1)^2 cells a frame.
    EXPECT_EQ(partial.curve().cells[k], static_cast<std::int64_t>(40 * (whole + 1) * (whole + 1)));
  }
  EXPECT_LT(c.mean_sigma(0), 1e-14);            // one block a cell: no spread
  EXPECT_GT(tiled.curve().mean_sigma(0), 0.2);  // 30/8 = 3.75: cells straddle the blocks
  EXPECT_EQ(tiled.curve().cell_x[0], 30.0 / 8.0);
}

TEST(Rev, WhiteNoiseIsFlatUpToTheSmallCellBias) {
  // Random positions, iid values: a cell of n grains has E[sigma] = c4(n) for ddof 1; cells of
  // 16 grains and more sit within 2% of the plateau.
  Field f;
  f.box.lengths = {60.0, 60.0, 1.0};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 60.0);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 3600; ++i) {
    f.x.push_back(u(rng));
    f.y.push_back(u(rng));
    f.v.push_back(g(rng));
  }
  const std::vector<double> widths{4, 6, 10, 15, 20, 30};
  RevAccumulator rev(widths, {.ddof = 1});
  for (int frame = 0; frame < 20; ++frame) {
    for (double& v : f.v) v = g(rng);
    rev.add(f.box, 2, f.x, f.y, {}, f.v);
  }
  for (std::size_t k = 0; k < widths.size(); ++k) {
    EXPECT_NEAR(rev.curve().mean_sigma(k), c4(widths[k] * widths[k]), 0.02) << "W=" << widths[k];
  }
}

TEST(Rev, SameForOneAndTwoThreadsAndForSplitRuns) {
  std::vector<double> widths;
  for (int w = 2; w <= 20; ++w) widths.push_back(w);
  std::vector<Field> frames;
  for (std::uint64_t s = 1; s <= 6; ++s) frames.push_back(block_field(16, 3, 0.1 * static_cast<double>(s), s));
  auto run = [&](std::size_t first, std::size_t last) {
    RevAccumulator rev(widths, {.ddof = 0});
    for (std::size_t k = first; k < last; ++k) rev.add(frames[k].box, 2, frames[k].x, frames[k].y, {}, frames[k].v);
    return rev.curve();
  };
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const RevCurve one = run(0, 6);
  omp_set_num_threads(2);
  const RevCurve two = run(0, 6);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.sigma_sum, two.sigma_sum);
  EXPECT_EQ(one.cells, two.cells);
  RevCurve merged = run(0, 2);
  merged.merge(run(2, 6));
  EXPECT_EQ(merged.cells, one.cells);
  EXPECT_EQ(merged.frames, 6);
  for (std::size_t k = 0; k < widths.size(); ++k) EXPECT_NEAR(merged.mean_sigma(k), one.mean_sigma(k), 1e-12);
}

TEST(Rev, NaNValuesAreSkippedAndCounted) {
  Field f = block_field(8, 2, 0.0, 3);
  f.v[0] = f.v[5] = std::nan("");
  RevAccumulator rev({2.0, 4.0}, {.ddof = 0});
  rev.add(f.box, 2, f.x, f.y, {}, f.v);
  EXPECT_EQ(rev.curve().nan_values, 2);
  EXPECT_EQ(rev.curve().values, static_cast<std::int64_t>(f.v.size()) - 2);
  EXPECT_TRUE(std::isfinite(rev.curve().mean_sigma(1)));
}

TEST(Rev, TooManyCellsIsAnErrorNotAnOverflow) {
  Field f = block_field(8, 2, 0.0, 3);
  f.box.lengths = {1e6, 1e6, 1.0};  // 10^12 cells of width 1: past the 32-bit cell index
  RevAccumulator rev({1.0, 4.0}, {.ddof = 0});
  EXPECT_THROW(rev.add(f.box, 2, f.x, f.y, {}, f.v), Error);
  RevAccumulator fine({1e3}, {.ddof = 0});  // 10^6 cells
  EXPECT_NO_THROW(fine.add(f.box, 2, f.x, f.y, {}, f.v));
}

TEST(Rev, SizeInterpolatesLinearly) {
  const std::vector<double> w{1, 2, 3, 4}, s{0.0, 0.5, 0.9, 1.0};
  EXPECT_DOUBLE_EQ(*rev_size(w, s, 0.95), 3.5);
  EXPECT_DOUBLE_EQ(*rev_size(w, s, 0.5), 2.0);
  EXPECT_FALSE(rev_size(w, {0, 0, 0, std::nan("")}, 0.95));
}

}  // namespace
}  // namespace kin

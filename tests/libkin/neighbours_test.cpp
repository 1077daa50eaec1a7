#include "kin/neighbours.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <tuple>

#include "kin/error.hpp"
#include "support/random_field.hpp"

namespace kin {
namespace {

// Every pair within the cutoff by trying every image within two box vectors: the oracle.
std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<Vec3, int>> brute_force(const Frame& f, double cutoff) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<Vec3, int>> out;
  const auto e = f.box.edges();
  const auto x = f.real("x"), y = f.real("y");
  const auto z = f.dim == 3 ? f.real("z") : std::span<const double>();
  const int kz = f.dim == 3 ? 2 : 0;
  for (std::uint32_t i = 0; i < f.size(); ++i) {
    for (std::uint32_t j = i + 1; j < f.size(); ++j) {
      for (int ka = -2; ka <= 2; ++ka) {
        for (int kb = -2; kb <= 2; ++kb) {
          for (int kc = -kz; kc <= kz; ++kc) {
            Vec3 d{x[j] - x[i], y[j] - y[i], f.dim == 3 ? z[j] - z[i] : 0.0};
            for (int c = 0; c < 3; ++c) d[c] += ka * e[0][c] + kb * e[1][c] + (f.dim == 3 ? kc * e[2][c] : 0.0);
            if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < cutoff * cutoff) {
              EXPECT_EQ(out.count({i, j}), 0u) << "two images in range";
              out[{i, j}] = {d, kb};
            }
          }
        }
      }
    }
  }
  return out;
}

struct Case {
  int dim;
  double tilt;    // xy as a fraction of Lx
  double cutoff;  // as a fraction of the smallest face distance
};

class Neighbours : public ::testing::TestWithParam<Case> {};

TEST_P(Neighbours, CellListEqualsBruteForce) {
  const Case c = GetParam();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Frame f = test::random_grains(c.dim, c.dim == 2 ? 400 : 300, c.tilt, seed);
    const double width =
        std::min(f.box.length(1), f.box.length(0) * f.box.length(1) / std::hypot(f.box.xy, f.box.length(1)));
    const double cutoff = c.dim == 2 ? c.cutoff * width : 2.0;
    const auto z = c.dim == 3 ? f.real("z") : std::span<const double>();
    const auto pairs = find_pairs(f.box, c.dim, f.real("x"), f.real("y"), z, cutoff);
    const auto expected = brute_force(f, cutoff);
    ASSERT_EQ(pairs.size(), expected.size());
    for (const auto& p : pairs) {
      ASSERT_LT(p.i, p.j);
      const auto it = expected.find({p.i, p.j});
      ASSERT_NE(it, expected.end()) << p.i << " " << p.j;
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(p.dr[a], it->second.first[a], 1e-12);
      EXPECT_EQ(p.image_b, it->second.second);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Boxes, Neighbours,
                         ::testing::Values(Case{2, 0.0, 0.1}, Case{2, 0.0, 1.0 / 3.0}, Case{2, 0.25, 0.2},
                                           Case{2, 0.499, 1.0 / 3.0}, Case{2, -0.499, 0.3}, Case{2, -0.2, 0.05},
                                           Case{2, 0.3, 0.45}, Case{2, -0.45, 0.49}, Case{3, 0.0, 0.0},
                                           Case{3, 0.45, 0.0}, Case{3, -0.3, 0.0}));

// A few grains in a box of many cutoffs: the cells are coarsened to a few per grain (issue 22,
// item 30), and must find the same pairs.
TEST(Neighbours, SparseFramesWithCoarsenedCellsEqualBruteForce) {
  for (const int dim : {2, 3}) {
    for (const double tilt : {0.0, 0.4, -0.3}) {
      Frame f = test::random_grains(dim, dim == 2 ? 400 : 300, tilt, 7);
      f.resize(20);  // the box stays: 20 grains where 300 or 400 were
      const double cutoff = 0.2 * std::min(f.box.length(1), f.box.length(2 - (dim == 2)));
      const double coarse = dim == 2 ? cutoff / 4 : cutoff / 2;  // cells of the cutoff would be many
      const auto z = dim == 3 ? f.real("z") : std::span<const double>();
      for (const double c : {coarse, cutoff}) {
        const auto pairs = find_pairs(f.box, dim, f.real("x"), f.real("y"), z, c);
        const auto expected = brute_force(f, c);
        ASSERT_EQ(pairs.size(), expected.size()) << dim << "D tilt " << tilt << " cutoff " << c;
        if (c == cutoff) EXPECT_GT(expected.size(), 0u) << "no pair to find: the test tests nothing";
        for (const auto& p : pairs) {
          const auto it = expected.find({p.i, p.j});
          ASSERT_NE(it, expected.end());
          for (int a = 0; a < 3; ++a) EXPECT_NEAR(p.dr[a], it->second.first[a], 1e-12);
          EXPECT_EQ(p.image_b, it->second.second);
        }
      }
    }
  }
}

TEST(NeighboursWrap, PositionsOutsideTheCellCountTheirImages) {
  // j sits one box height above the cell: its image in range is one b below, so image_b is -1
  // relative to where it was given.
  Frame f = test::random_grains(2, 100, 0.2, 1);
  f.resize(2);
  f.real("x")[0] = 1.0;
  f.real("y")[0] = f.box.lo[1] + 0.1;
  f.real("x")[1] = 1.0 + 0.3 + f.box.xy;
  f.real("y")[1] = f.box.lo[1] + 0.1 + 0.4 + f.box.length(1);
  const auto pairs = find_pairs(f.box, 2, f.real("x"), f.real("y"), {}, 1.0);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_NEAR(pairs[0].dr[0], 0.3, 1e-12);
  EXPECT_NEAR(pairs[0].dr[1], 0.4, 1e-12);
  EXPECT_EQ(pairs[0].image_b, -1);
}

TEST(NeighboursWrap, CutoffAboveHalfTheBoxIsRefused) {
  const Frame f = test::random_grains(2, 10, 0.0, 1);
  EXPECT_THROW(find_pairs(f.box, 2, f.real("x"), f.real("y"), {}, 0.6 * f.box.length(1)), Error);
}

TEST(NeighboursWrap, ATinyCutoffAndAGrainFarOffFindTheirPairs) {
  // (Cell counts and image counts past int's range, found by the kin-stream fuzzer: UB before.)
  Frame f = test::random_grains(2, 10, 0.0, 1);
  f.real("x")[0] = 1e25;
  EXPECT_TRUE(find_pairs(f.box, 2, f.real("x"), f.real("y"), {}, 1e-300).empty());
  // The far grain's pairs aside, the others' are the pairs of the frame without it.
  const Frame near = test::random_grains(2, 10, 0.0, 1);
  const auto others = [](const std::vector<NeighbourPair>& pairs) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (const auto& p : pairs) {
      if (p.i != 0 && p.j != 0) out.emplace_back(std::min(p.i, p.j), std::max(p.i, p.j));
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const double cut = 0.3 * near.box.length(1);
  EXPECT_EQ(others(find_pairs(f.box, 2, f.real("x"), f.real("y"), {}, cut)),
            others(find_pairs(near.box, 2, near.real("x"), near.real("y"), {}, cut)));
}

}  // namespace
}  // namespace kin

#include "kin/moments.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "kin/histogram.hpp"

namespace kin {
namespace {

// Standard errors of the sample kurtosis for n draws: sqrt(24/n) for a normal distribution,
// larger for heavy tails; the tolerances below are 4 such errors.
TEST(Moments, GaussianHasKurtosisThreeAndLaplaceSix) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(2.0, 0.5);
  std::exponential_distribution<double> ex(1.0);
  const int n = 400000;
  Moments normal, laplace;
  for (int k = 0; k < n; ++k) {
    normal.add(g(rng));
    laplace.add((rng() % 2 ? 1.0 : -1.0) * ex(rng));
  }
  EXPECT_NEAR(normal.mean(), 2.0, 4 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(normal.stddev(), 0.5, 4 * 0.5 / std::sqrt(2.0 * n));
  EXPECT_NEAR(normal.skewness(), 0.0, 4 * std::sqrt(6.0 / n));
  EXPECT_NEAR(normal.kurtosis(), 3.0, 4 * std::sqrt(24.0 / n));
  // Laplace: kurtosis 6; the sampling error of the kurtosis is about sqrt(n) times smaller
  // than its fourth-moment spread, about 0.06 here.
  EXPECT_NEAR(laplace.kurtosis(), 6.0, 0.25);
  EXPECT_NEAR(laplace.stddev(), std::sqrt(2.0), 0.01);
}

TEST(Moments, PairDifferencesOfIndependentGaussiansHaveSqrt2TimesTheSpread) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 1.3);
  std::vector<double> v(2000);
  for (auto& x : v) x = g(rng);
  Moments grains, pairs;
  grains.add(v);
  for (std::size_t i = 0; i < v.size(); i += 2) pairs.add(v[i + 1] - v[i]);
  const double ratio = pairs.stddev() / grains.stddev();
  // ~1000 pairs: the ratio's standard error is about sqrt(1/(2*1000) + 1/(2*2000)) ~ 0.027.
  EXPECT_NEAR(ratio, std::sqrt(2.0), 4 * 0.027);
  EXPECT_NEAR(pairs.kurtosis(), 3.0, 4 * std::sqrt(24.0 / 1000));
}

TEST(Moments, MergedChunksEqualOnePass) {
  std::mt19937_64 rng(3);
  std::lognormal_distribution<double> d(0.0, 0.7);
  std::vector<double> v(100001);
  for (auto& x : v) x = d(rng) + 1e3;  // a large mean tests the update's cancellation
  v[500] = std::nan("");
  Moments whole;
  whole.add(v);
  Moments merged;
  for (std::size_t start = 0; start < v.size(); start += 7919) {
    Moments chunk;
    chunk.add(std::span<const double>(v).subspan(start, std::min<std::size_t>(7919, v.size() - start)));
    merged.merge(chunk);
  }
  EXPECT_EQ(merged.count(), whole.count());
  EXPECT_EQ(merged.nan_count(), 1);
  EXPECT_NEAR(merged.mean(), whole.mean(), 1e-12 * std::abs(whole.mean()));
  EXPECT_NEAR(merged.variance(1), whole.variance(1), 1e-12 * whole.variance(1));
  EXPECT_NEAR(merged.skewness(), whole.skewness(), 1e-12 * std::abs(whole.skewness()));
  EXPECT_NEAR(merged.kurtosis(), whole.kurtosis(), 1e-12 * whole.kurtosis());
  EXPECT_EQ(merged.min(), whole.min());
  EXPECT_EQ(merged.max(), whole.max());
}

TEST(Histogram, DensityIntegratesToTheFractionInRange) {
  Histogram h(-1.0, 1.0, 20);
  for (double x : {-2.0, -1.0, -0.05, 0.0, 0.95, 1.0, 3.0}) h.add(x);
  h.add(std::nan(""));
  EXPECT_EQ(h.below(), 1);
  EXPECT_EQ(h.above(), 1);
  EXPECT_EQ(h.nan_count(), 1);
  EXPECT_EQ(h.count(0), 1);   // -1
  EXPECT_EQ(h.count(9), 1);   // -0.05
  EXPECT_EQ(h.count(10), 1);  // 0
  EXPECT_EQ(h.count(19), 2);  // 0.95 and 1 (hi is in the last bin)
  double integral = 0.0;
  for (int b = 0; b < h.bins(); ++b) integral += h.density(b) * h.width();
  EXPECT_NEAR(integral, 5.0 / 7.0, 1e-15);
}

}  // namespace
}  // namespace kin

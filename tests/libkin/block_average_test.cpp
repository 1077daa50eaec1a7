#include "kin/block_average.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "kin/error.hpp"

namespace kin {
namespace {

// x_t = a x_{t-1} + sqrt(1 - a^2) g_t: unit variance, correlation a^t, integrated
// autocorrelation time (1 + a) / (2 (1 - a)), and the error of the mean of n values
// sqrt((1 + a) / ((1 - a) n)) for n much longer than that.
std::vector<double> ar1(std::size_t n, double a, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(n);
  double v = g(rng);
  for (double& e : x) e = v = a * v + std::sqrt(1.0 - a * a) * g(rng);
  return x;
}

TEST(BlockAverage, LongBlocksOfACorrelatedSeriesGiveTheKnownErrorOfItsMean) {
  const std::size_t n = 200000;
  const double a = 0.9;
  const auto x = ar1(n, a, 11);
  const double known = std::sqrt((1.0 + a) / ((1.0 - a) * static_cast<double>(n)));
  // 50 blocks of 4000 values, 400 correlation times each: the estimate's own relative spread
  // is 1/sqrt(2 (B - 1)) = 10%.
  const BlockEstimate e = block_estimate(block_means(x, 50));
  EXPECT_EQ(e.blocks, 50u);
  EXPECT_NEAR(e.error / known, 1.0, 0.3);
  // The naive error, as if the values were independent, is sqrt(2 tau) = 4.4 times too small.
  double mean = 0.0, squares = 0.0;
  for (const double v : x) mean += v / static_cast<double>(n);
  for (const double v : x) squares += (v - mean) * (v - mean);
  const double naive = std::sqrt(squares / static_cast<double>(n - 1) / static_cast<double>(n));
  EXPECT_LT(naive, known / 3.0);
}

TEST(BlockAverage, BlocksShorterThanTheCorrelationTimeUnderestimateTheError) {
  const std::size_t n = 200000;
  const double a = 0.9;
  const auto x = ar1(n, a, 12);
  const double known = std::sqrt((1.0 + a) / ((1.0 - a) * static_cast<double>(n)));
  // Blocks of 2 values: the error comes out sqrt((1 + a) / n), sqrt(10) times too small.
  const BlockEstimate e = block_estimate(block_means(x, n / 2));
  EXPECT_LT(e.error, known / 2.0);
}

TEST(BlockAverage, AutocorrelationTimeOfAnAR1SeriesIsOnePlusAOverTwiceOneMinusA) {
  for (const double a : {0.0, 0.5, 0.9}) {
    const auto x = ar1(200000, a, 13);
    EXPECT_NEAR(autocorrelation_time(x) / ((1.0 + a) / (2.0 * (1.0 - a))), 1.0, 0.1) << a;
  }
  EXPECT_TRUE(std::isnan(autocorrelation_time(std::vector<double>{1.0, 1.0, 1.0})));
}

TEST(BlockAverage, BlocksSplitAsShardsByBlockDoAndSkipNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, nan, 10};
  // Blocks [0, 3), [3, 6), [6, 10): as --shard K/3 --shard-by block takes 10 frames.
  const auto m = block_means(x, 3);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_DOUBLE_EQ(m[0], 2.0);
  EXPECT_DOUBLE_EQ(m[1], 5.0);
  EXPECT_DOUBLE_EQ(m[2], 25.0 / 3.0);
  // Block values 1, 2, 3 (and a NaN that takes no part): mean 2, sd 1, error 1/sqrt(3).
  const BlockEstimate e = block_estimate(std::vector<double>{1.0, nan, 2.0, 3.0});
  EXPECT_EQ(e.blocks, 3u);
  EXPECT_DOUBLE_EQ(e.mean, 2.0);
  EXPECT_NEAR(e.error, 1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_TRUE(std::isnan(block_estimate(std::vector<double>{4.0}).error));
  EXPECT_THROW(block_means(x, 11), Error);
  EXPECT_THROW(block_means(x, 0), Error);
}

}  // namespace
}  // namespace kin

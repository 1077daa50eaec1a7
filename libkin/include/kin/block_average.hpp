#pragma once
// The statistical error of a quantity measured over a run of correlated frames, by block
// averages (Flyvbjerg & Petersen 1989, J. Chem. Phys. 91, 461): split the frames into B runs
// of consecutive frames, measure the quantity in each, and take
//   error = sd(block values) / sqrt(B)   (sd with B - 1),
// which is the standard error of the whole run's value when the blocks are longer than the
// correlation time (then the block values are nearly independent). Blocks shorter than that
// underestimate the error. autocorrelation_time() tells how long that is for a per-frame
// series, so that a block length can be checked against it.
// NaN rule: NaN values take no part; fewer than two blocks give a NaN error.
#include <cstddef>
#include <span>
#include <vector>

namespace kin {

struct BlockEstimate {
  double mean = 0.0;   // of the block values
  double error = 0.0;  // sd / sqrt(B)
  std::size_t blocks = 0;
};

// Mean and standard error from one value per block.
BlockEstimate block_estimate(std::span<const double> block_values);

// The means of B runs of consecutive values, split as --shard-by block splits frames: block k
// (from 0) holds values [n k / B, n (k + 1) / B). Throws kin::Error if B is 0 or over n.
std::vector<double> block_means(std::span<const double> series, std::size_t blocks);

// The integrated autocorrelation time tau = 1/2 + sum_{t >= 1} rho(t), in samples, with Sokal's
// window (the sum stops at the first t >= 5 tau(t)): the error of the series' mean is then
// sd sqrt(2 tau / n). 0.5 for uncorrelated values, (1 + a) / (2 (1 - a)) for AR(1) with
// coefficient a. NaN for fewer than 2 values or no spread.
double autocorrelation_time(std::span<const double> series);

}  // namespace kin

#pragma once
// The settings every statistic over lags of time shares (MsdStatistic, VacfStatistic): the
// lags, the run they come from, the blocks of origins for the errors, the part of the origins
// a shard takes, and the time between frames where the frames carry none.
#include <cstdint>
#include <optional>

namespace kin {

inline constexpr int kDefaultBlocks = 5;

struct LagSettings {
  std::int64_t max_lag = 1;               // in frames
  std::int64_t run_frames = 0;            // the run's frame count (the origins' blocks), > max_lag
  // Blocks of origins, for the errors (1: no error); 0, the default: kDefaultBlocks, or one an
  // origin when the run has fewer (a run of F frames has F - 1 origins). More are refused.
  int blocks = 0;
  // The part of the origins a shard owns: shard_k of shard_n by stride (o % shard_n == shard_k - 1)
  // or, shard_blocks, the shard_k-th block of consecutive origins (kin/partition.hpp).
  std::int64_t shard_k = 1, shard_n = 1;
  bool shard_blocks = false;
  std::optional<double> dt;  // the time between frames, for frames that carry none; it wins over theirs

  // Whether origin o (from 0) of the run's run_frames is this shard's.
  bool owns(std::int64_t origin) const;
};

// The longest lag of a run of `frames` frames: the one asked for (0: half the frames, the
// default of kin-msd and kin-vacf). Throws kin::UsageError "--max-lag N is not shorter than the
// run (F frames)" when it is not.
std::int64_t run_max_lag(std::int64_t asked, std::int64_t frames);

}  // namespace kin

#pragma once
// What the statistics over lags (msd, vacf) share: their settings' checks, the blocks of
// origins, and the frames' even spacing in time.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/partition.hpp"
#include "kin/statistics/lag_settings.hpp"

namespace kin {

// Checks the settings, and resolves the default count of blocks (0) against the run's origins.
inline void check_lag_settings(LagSettings& s) {
  if (s.blocks == 0) s.blocks = static_cast<int>(std::clamp<std::int64_t>(s.run_frames - 1, 1, kDefaultBlocks));
  const auto [max_lag, run_frames, blocks, shard_k, shard_n, shard_blocks, dt] = s;
  if (max_lag < 1) throw UsageError("--max-lag must be at least 1 frame");
  if (blocks < 1) throw UsageError("--blocks must be at least 1");
  if (run_frames <= max_lag) {
    throw UsageError("a lag of " + std::to_string(max_lag) + " frames needs a run longer than that (it has " +
                     std::to_string(run_frames) + " frames)");
  }
  // (Every frame but the last is the origin of a lag of 1; a block without one has no slope.)
  if (blocks > run_frames - 1) {
    throw UsageError("blocks: " + std::to_string(blocks) + " blocks of origins, but the run of " +
                     std::to_string(run_frames) + " frames has " + std::to_string(run_frames - 1) + " origins");
  }
  if (shard_n < 1 || shard_k < 1 || shard_k > shard_n) {
    throw UsageError("the origins' shard must be K/N with 1 <= K <= N");
  }
}

// As --shard-by block splits frames (kin/partition.hpp): block b holds origins
// [n b / B, n (b + 1) / B) of the run's n frames.
inline int origin_block(std::int64_t origin, int blocks, std::int64_t run_frames) {
  return static_cast<int>(block_of(origin, run_frames, blocks));
}

}  // namespace kin

#include "kin/statistics/lag_settings.hpp"

#include <string>

#include "kin/error.hpp"
#include "kin/partition.hpp"

namespace kin {

bool LagSettings::owns(std::int64_t origin) const {
  if (shard_n == 1) return true;
  if (!shard_blocks) return origin % shard_n == shard_k - 1;
  const auto [first, end] = block_range(run_frames, shard_k - 1, shard_n);
  return origin >= first && origin < end;
}

std::int64_t run_max_lag(std::int64_t asked, std::int64_t frames) {
  const std::int64_t max_lag = asked > 0 ? asked : frames / 2;
  if (max_lag >= frames) {
    throw UsageError("--max-lag " + std::to_string(max_lag) + " is not shorter than the run (" +
                     std::to_string(frames) + " frames)");
  }
  return max_lag;
}

}  // namespace kin

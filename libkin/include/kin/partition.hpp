#pragma once
// How kin splits a run of n things (frames, time origins) into B blocks of consecutive ones, in
// one place: --shard K/N --shard-by block, kin-stats's {block} outputs and the blocks of origins of
// the statistics over lags all use it, so that a block means the same frames everywhere. Block b
// (from 0) holds [floor(n b / B), floor(n (b + 1) / B)): sizes differ by one at most.
#include <cstdint>
#include <utility>

namespace kin {

// Block b's first and end (one past its last) of n things in `blocks` blocks.
inline std::pair<std::int64_t, std::int64_t> block_range(std::int64_t n, std::int64_t b, std::int64_t blocks) {
  return {n * b / blocks, n * (b + 1) / blocks};
}

// The block holding thing i (0 <= i < n): the largest b with floor(n b / B) <= i.
inline std::int64_t block_of(std::int64_t i, std::int64_t n, std::int64_t blocks) { return ((i + 1) * blocks - 1) / n; }

}  // namespace kin

#pragma once
// The settings every statistic over lags of time shares (MsdStatistic, VacfStatistic): the
// lags, the run they come from, the blocks of origins for the errors, the part of the origins
// a shard takes, and the time between frames where the frames carry none.
#include <cstdint>
#include <optional>
#include <string>

namespace kin {

inline constexpr int kDefaultBlocks = 5;

struct LagSettings {
  std::int64_t max_lag = 1;     // in frames
  std::int64_t run_frames = 0;  // the run's frame count (the origins' blocks), > max_lag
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

// The frames' even spacing, checked as they come: in steps (a snapshot missing from a series,
// dump1000 dump2000 dump4000, is refused, whatever the times say), and in time to the precision
// text holds (each interval within 1e-6 of the mean so far: times of 100 + k/3 written to 10
// digits are even). The spacing dt is the mean interval, (t_last - t_first) / (frames - 1).
class EvenSpacing {
 public:
  // Frame k (from 0) at its step and time (the tracker's: k dt when dt was given), and the time
  // the frame carries (NaN: none). Throws kin::Error for a frame off the spacing of the ones
  // before, and, when dt was given, for a gap in the frames' own times (an interval over 1.5
  // times their mean: a snapshot missing from frames without steps) while they increase.
  void add(std::int64_t k, std::int64_t step, double t, double own_time);
  double dt() const { return dt_; }
  // The run's steps, "FIRST:LAST": parts of one run (split by their origins) have the same.
  // "" for a table from before the steps were said.
  std::string steps() const {
    return read_back_ ? steps_ : std::to_string(first_step_) + ":" + std::to_string(last_step_);
  }
  // (A statistic read back from its table.)
  void set(double dt, std::string steps) { dt_ = dt, steps_ = std::move(steps), read_back_ = true; }
  // Another part's, for a merge: throws kin::Error when it is of another run, or spaced otherwise.
  void require_same(const EvenSpacing& other) const;

 private:
  std::int64_t first_step_ = 0, last_step_ = 0, step_ = 0;
  std::string steps_;  // of a table read back
  bool read_back_ = false;
  double first_time_ = 0.0, last_time_ = 0.0, dt_ = 0.0;
  double first_own_ = 0.0, last_own_ = 0.0;  // the frames' own times (dt given)
  bool own_times_increase_ = true;
};

// The longest lag of a run of `frames` frames: the one asked for (0: half the frames, the
// default of kin-msd and kin-vacf). Throws kin::UsageError "--max-lag N is not shorter than the
// run (F frames)" when it is not.
std::int64_t run_max_lag(std::int64_t asked, std::int64_t frames);

}  // namespace kin

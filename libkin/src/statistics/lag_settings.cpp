#include "kin/statistics/lag_settings.hpp"

#include <cmath>
#include <string>

#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/partition.hpp"
#include "kin/statistic.hpp"

namespace kin {

bool LagSettings::owns(std::int64_t origin) const {
  if (shard_n == 1) return true;
  if (!shard_blocks) return origin % shard_n == shard_k - 1;
  const auto [first, end] = block_range(run_frames, shard_k - 1, shard_n);
  return origin >= first && origin < end;
}

void EvenSpacing::add(std::int64_t k, std::int64_t step, double t, double own_time) {
  last_step_ = step;
  if (k == 0) {
    first_step_ = step, first_time_ = last_time_ = t;
    first_own_ = last_own_ = own_time;
    own_times_increase_ = true;
    return;
  }
  // With dt given, the frames' own times may be rounded or reset (it wins over them), but a gap
  // of a frame or more is a snapshot missing all the same.
  // Times that stand still or go back (rounded to fewer digits than dt, reset by a restart) say
  // nothing of gaps from then on.
  const double own_interval = own_time - last_own_;
  if (!(own_interval > 0.0)) own_times_increase_ = false;
  if (t != own_time && own_times_increase_ && std::isfinite(own_time) && std::isfinite(last_own_) && k >= 2) {
    const double mean = (last_own_ - first_own_) / static_cast<double>(k - 1);
    if (mean > 0.0 && own_interval > 1.5 * mean) {
      throw Error("frame " + std::to_string(k) + " is at time " + format_number(own_time) + ", " +
                  format_number(own_interval) + " after the last frame, where the frames before are " +
                  format_number(mean) + " apart: is a snapshot missing?");
    }
  }
  last_own_ = own_time;
  if (k == 1) step_ = step - first_step_;
  if (step_ < 0) throw Error("the frame's step " + std::to_string(step) + " is before the first frame's");
  // (Frames whose steps do not advance say nothing of their spacing in steps.)
  if (step_ > 0 && step != first_step_ + k * step_) {
    throw Error("the frames are not evenly spaced in steps: frame " + std::to_string(k) + " is at step " +
                std::to_string(step) + ", " + std::to_string(first_step_ + k * step_) + " expected (every " +
                std::to_string(step_) + " from the first two): is a snapshot missing?");
  }
  const double interval = t - last_time_, mean = k == 1 ? interval : dt_;
  if (!(interval > 0.0)) {
    throw Error("the frame's time " + format_number(t) + " is not after the last frame's (" +
                format_number(last_time_) + ")");
  }
  if (std::abs(interval - mean) > 1e-6 * mean + 1e-12 * std::abs(t)) {
    throw Error("the frames are not evenly spaced in time: frame " + std::to_string(k) + " is at " + format_number(t) +
                ", " + format_number(last_time_ + mean) + " expected (dt " + format_number(mean) +
                "); give the time between frames (--dt), which wins over the frames' times");
  }
  last_time_ = t;
  dt_ = (t - first_time_) / static_cast<double>(k);
}

void EvenSpacing::require_same(const EvenSpacing& other) const {
  const std::string theirs = other.steps(), mine = steps();
  if (!theirs.empty() && !mine.empty() && theirs != mine) {
    throw Error("it is of other frames (steps " + theirs + " here, " + mine +
                " in the first table): parts of one run split its origins (shard), each reading every frame");
  }
  kin::require_same("dt", format_number(other.dt_), format_number(dt_));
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

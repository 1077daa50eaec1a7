#include "common/time_options.hpp"

#include <string>

#include "kin/error.hpp"
#include "kin/statistics/lag_settings.hpp"

namespace kin::tools {

void add_time_options(CLI::App& app, TimeOptions& o) {
  app.add_option("--max-lag", o.max_lag, "The longest lag, in frames (default: half the frames)")
      ->check(integer_range(1, 1 << 30));
  app.add_option("--blocks", o.blocks,
                 "Blocks of consecutive origins for the errors (default 5, or one an origin in a run of fewer; "
                 "at most the run's origins, its frames less one)")
      ->check(integer_range(1, 1000));
  add_dt_option(app, o.dt);
}

void add_dt_option(CLI::App& app, std::optional<double>& dt) {
  app.add_option("--dt", dt, "The time between frames, for frames that carry no time")->check(positive());
}

TimeRun open_time_run(const CLI::App& app, FrameInput& input, const TimeOptions& o) {
  const Shard origins = input.shard;
  input.shard = {};
  FrameSource source = open_frames(app, input);
  const std::int64_t frames = source.count_selected("the run's frames (its longest lag and blocks of origins)");
  return {std::move(source), origins, frames, run_max_lag(o.max_lag, frames)};
}

}  // namespace kin::tools

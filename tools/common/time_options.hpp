#pragma once
// The options of the statistics over time (kin-msd, kin-vacf): the longest lag, blocks of
// origins for the errors, the time between frames; and --shard read as a part of the origins.
#include <cstdint>
#include <optional>

#include "common/cli.hpp"
#include "common/frame_loop.hpp"
#include "common/input_options.hpp"

namespace kin::tools {

struct TimeOptions {
  std::int64_t max_lag = 0;  // 0: half the frames
  int blocks = 0;            // kin::LagSettings's default
  std::optional<double> dt;
};
void add_time_options(CLI::App& app, TimeOptions& options);
// --dt alone, for the tools that follow grains without lags (kin-strain).
void add_dt_option(CLI::App& app, std::optional<double>& dt);

// The frames of a run followed through time: every frame is read (a part of the origins needs
// the lags after them), the --shard given is returned as the part of the origins, the frames
// are counted first (not stdin), and the longest lag checked against them.
struct TimeRun {
  FrameSource source;
  Shard origins;
  std::int64_t frames = 0, max_lag = 0;
};
TimeRun open_time_run(const CLI::App& app, FrameInput& input, const TimeOptions& options);

}  // namespace kin::tools

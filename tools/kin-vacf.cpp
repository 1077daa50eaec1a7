// kin-vacf: the Lagrangian velocity autocorrelation of grains followed through time, its
// integral (Green-Kubo's D) and integral time.
#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistics.hpp"
#include "common/time_options.hpp"
#include "kin/statistics/vacf.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Lagrangian autocorrelation of columns (default the velocity fluctuations dvx,dvy of kin-nonaffine) of "
      "grains followed by id: per lag (frames) and tau, <v(t0) v(t0 + tau)> over every time origin (vacf_COL) "
      "and normalised by its value at 0 (C_COL), with the pairs and the exact sums per block of origins; the "
      "header: COL.integral, the trapezoid integral of vacf_COL from 0 to --max-lag (Green-Kubo: that "
      "component's diffusion coefficient, kin-msd's D), its error from --blocks blocks of origins, and "
      "COL.integral_time, that of C; a grain pair with a NaN value of a column takes no part, counted as COL.nan. "
      "Frames evenly spaced in steps and time (their time, or --dt, which wins over it). --shard K/N takes the "
      "K-th of N parts of the origins (every frame is read); kin-merge adds them up.",
      "kin-vacf"};
  kin::tools::FrameInput input;
  kin::tools::TimeOptions time;
  kin::tools::Verbosity verbosity;
  std::string columns = "dvx,dvy";
  kin::tools::add_frame_input(app, input);
  app.add_option("-c,--columns", columns, "Columns to correlate (comma-separated)")->capture_default_str();
  kin::tools::add_time_options(app, time);
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    kin::VacfSettings settings;
    settings.columns = kin::tools::column_list("--columns", columns);
    input.columns = settings.columns;
    input.columns.push_back("id");
    auto run = kin::tools::open_time_run(app, input, time);
    settings.max_lag = run.max_lag, settings.run_frames = run.frames, settings.blocks = time.blocks;
    settings.shard_k = run.origins.k, settings.shard_n = run.origins.n, settings.shard_blocks = run.origins.blocks;
    settings.dt = time.dt;
    kin::VacfStatistic vacf(settings);
    kin::Frame frame;
    while (run.source.next(frame)) {
      kin::tools::in_context_of(run.source.where(), [&] { vacf.add(frame); });
    }
    kin::tools::write_statistic(vacf, "kin-vacf", kin::tools::inputs_text(input.paths));
    return 0;
  });
}

// kin-msd: the mean-square nonaffine displacement of grains followed through time, and the
// diffusion coefficients from it.
#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistics.hpp"
#include "common/time_options.hpp"
#include "kin/statistics/msd.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Mean-square nonaffine displacement per component and lag: grains followed by id through periodic and "
      "Lees-Edwards images, the affine shear flow taken off each step (the trapezoid integral of gdot (y - y_c) "
      "dt, gdot from --gdot or the frames' Lees-Edwards shear rate) and the height's rescaling about the centre "
      "(constant-pressure runs). "
      "Rows: lag (frames), tau, msd_x, msd_y (msd_z), the non-Gaussian alpha2 per component, the origins and "
      "grain pairs, and the exact sums per block of origins; the header: D_x, D_y (D_z), half the least-squares "
      "slope of msd over the lags from --fit-from of --max-lag on, with errors from --blocks blocks of origins. "
      "Over every time origin, or --origin first (LAMMPS's compute msd). The flow's drift (each step's mean nonaffine "
      "displacement) is taken off unless --drift keep. Frames must be evenly spaced in steps and time "
      "(their time, or --dt, which wins over it). --shard K/N takes the K-th of N parts of the origins (every frame is "
      "read): "
      "kin-merge adds the parts up into the whole run's table.",
      "kin-msd"};
  kin::tools::FrameInput input;
  kin::tools::TimeOptions time;
  kin::tools::ShearRateOption gdot;
  kin::tools::Verbosity verbosity;
  std::string origin = "all";
  double fit_from = 0.5;
  std::string drift = "remove";
  kin::tools::add_frame_input(app, input);
  kin::tools::add_time_options(app, time);
  kin::tools::add_shear_rate_option(app, gdot);
  app.add_option("--origin", origin, "Time origins: all, or first (every lag from the first frame)")
      ->capture_default_str()
      ->check(CLI::IsMember({"all", "first"}));
  app.add_option(
         "--drift", drift,
         "remove: each step's mean nonaffine displacement (the flow's drift: a LAMMPS shear streams at gdot Ly/2) "
         "is taken off every grain's; keep: not (LAMMPS's compute msd, MDAnalysis)")
      ->capture_default_str()
      ->check(CLI::IsMember({"remove", "keep"}));
  app.add_option("--fit-from", fit_from, "D fits msd over the lags from this fraction of --max-lag on")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    input.columns = {"id"};
    if (gdot.value == "auto") input.columns.push_back("vx");  // the fit of vx against y
    auto run = kin::tools::open_time_run(app, input, time);
    kin::MsdSettings settings;
    settings.max_lag = run.max_lag, settings.run_frames = run.frames, settings.blocks = time.blocks;
    settings.first_origin_only = origin == "first";
    settings.fit_from = fit_from;
    settings.shard_k = run.origins.k, settings.shard_n = run.origins.n, settings.shard_blocks = run.origins.blocks;
    settings.dt = time.dt;
    settings.remove_drift = drift == "remove";
    kin::MsdStatistic msd(settings);
    kin::Frame frame;
    while (run.source.next(frame)) {
      kin::tools::in_context_of(run.source.where(), [&] {
        // A tilted box with no shear rate (a LAMMPS dump) is refused: its
        // affine motion would count as nonaffine.
        kin::tools::resolve_shear_rate(frame, gdot, false, kin::ShearRateUse::Flow);
        msd.add(frame);
      });
    }
    for (const auto& note : msd.notes()) kin::tools::info(note);
    kin::tools::write_statistic(msd, "kin-msd", kin::tools::inputs_text(input.paths));
    return 0;
  });
}

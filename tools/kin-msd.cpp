// kin-msd: the mean-square nonaffine displacement of grains followed through time, and the
// diffusion coefficients from it.
#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistics.hpp"
#include "kin/statistics/msd.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Mean-square nonaffine displacement per component and lag: grains followed by id through periodic and "
      "Lees-Edwards images, the affine shear flow taken off each step (the trapezoid integral of gdot (y - y_c) "
      "dt, gdot the frames' shear rate) and the height's rescaling about the centre (constant-pressure runs). "
      "Rows: lag (frames), tau, msd_x, msd_y (msd_z), the non-Gaussian alpha2 per component, the origins and "
      "grain pairs, and the exact sums per block of origins; the header: D_x, D_y (D_z), half the least-squares "
      "slope of msd over the lags from --fit-from of --max-lag on, with errors from --blocks blocks of origins. "
      "Over every time origin, or --origin first (LAMMPS's compute msd). Frames must be evenly spaced in time "
      "(their time, else --dt). --shard K/N takes the K-th of N parts of the origins (every frame is read): "
      "kin-merge adds the parts up into the whole run's table.",
      "kin-msd"};
  kin::tools::FrameInput input;
  kin::tools::Verbosity verbosity;
  std::int64_t max_lag = 0;
  std::string origin = "all";
  int blocks = 5;
  double fit_from = 0.5;
  std::optional<double> dt;
  kin::tools::add_frame_input(app, input);
  app.add_option("--max-lag", max_lag, "The longest lag, in frames (default: half the frames)")
      ->check(kin::tools::integer_range(1, 1 << 30));
  app.add_option("--origin", origin, "Time origins: all, or first (every lag from the first frame)")
      ->capture_default_str()
      ->check(CLI::IsMember({"all", "first"}));
  app.add_option("--blocks", blocks, "Blocks of consecutive origins for D's error")
      ->capture_default_str()
      ->check(kin::tools::integer_range(1, 1000));
  app.add_option("--fit-from", fit_from, "D fits msd over the lags from this fraction of --max-lag on")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
  app.add_option("--dt", dt, "The time between frames, for frames that carry no time")->check(kin::tools::positive());
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    // --shard parts the origins, not the frames: each part reads every frame.
    const kin::tools::Shard origins = input.shard;
    input.shard = {};
    input.columns = {"id"};
    kin::tools::FrameSource source = kin::tools::open_frames(app, input);
    kin::MsdSettings settings;
    settings.run_frames = source.count_selected();
    settings.max_lag = max_lag > 0 ? max_lag : settings.run_frames / 2;
    if (settings.max_lag >= settings.run_frames) {
      throw kin::UsageError("--max-lag " + std::to_string(settings.max_lag) + " is not shorter than the run (" +
                            std::to_string(settings.run_frames) + " frames)");
    }
    settings.first_origin_only = origin == "first";
    settings.blocks = blocks;
    settings.fit_from = fit_from;
    settings.shard_k = origins.k, settings.shard_n = origins.n;
    settings.dt = dt;
    kin::MsdStatistic msd(settings);
    kin::Frame frame;
    while (source.next(frame)) {
      kin::tools::in_context_of(source.where(), [&] { msd.add(frame, source.identity(), source.file_index()); });
    }
    for (const auto& note : msd.notes()) kin::tools::info(note);
    kin::tools::write_statistic(msd, "kin-msd", kin::tools::inputs_text(input.paths));
    return 0;
  });
}

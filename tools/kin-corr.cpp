// kin-corr: spatial correlation of a column, C(Delta) along y (the paper's appendix B) or the
// map by FFT (2D or 3D), with the correlation lengths; its table holds the exact sums (kin-merge).
#include <unistd.h>

#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistic_options.hpp"
#include "common/statistics.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Spatial correlation of a column (Shekari et al. 2023, appendix B): C(D) = <v_i v(x_i, y_i + D)> / "
      "<v_i^2> over grains and frames (3D frames: v at (x_i, y_i + D, z_i), D along the gradient y), "
      "v(p) the Gaussian coarse-grained field at p (weights exp(-r^2/l^2) of the 2D or 3D distance, over "
      "periodic and Lees-Edwards images), values taken about each frame's mean, NaN values left out; the "
      "correlation length ell = integral of C from 0 to --max is in the header. With --map: the "
      "autocorrelation map C(dx, dy) (3D: C(dx, dy, dz), a 3D FFT) of the coarse-grained field on a grid "
      "in the box's own coordinates, normalised to 1 at zero offset and averaged over frames, with the "
      "lengths along x, y (and z), integrals to --max. Lengths are in d. Use nonaffine velocities (dvx, "
      "dvy) rather than vx: a lab vx is not continuous across Lees-Edwards images.",
      "kin-corr"};
  kin::tools::FrameInput input;
  kin::tools::CorrelationOptions options;
  kin::tools::Verbosity verbosity;
  kin::tools::add_frame_input(app, input);
  kin::tools::add_correlation_options(app, options);
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    const kin::CorrelationSettings settings = kin::tools::correlation_settings(app, options, !input.shard.whole());
    kin::CorrelationStatistic corr(settings);
    kin::tools::Progress progress(!verbosity.quiet && isatty(2));
    std::int64_t frames = 0;
    input.columns = {settings.column, "radius"};  // (positions are always read, z of 3D frames too)
    corr.set_part(kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t) {
      corr.add(frame);
      if (frames == 0 && !corr.max_cut().empty()) kin::tools::info("--max: " + corr.max_cut());
      progress.update("frame " + std::to_string(++frames));
    }));
    kin::tools::write_statistic(corr, "kin-corr", kin::tools::inputs_text(input.paths));
    return 0;
  });
}

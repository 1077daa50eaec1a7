// kin-corr: spatial correlation of a column, C(Delta) along y (the paper's appendix B) or the
// map by FFT (2D or 3D), with the correlation lengths; its table holds the exact sums (kin-merge).
#include <unistd.h>

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistics.hpp"
#include "kin/correlation.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace {

// Past half the box height a periodic box's C along y is that of the image coming back
// (C(19.5 d) = -0.02 in a box 12.6 d high) and ell would integrate it. A --max asked for past it
// is refused; the default 20 d is cut to it, said, and in the table. (The map's lengths stop at
// half of each edge by themselves: its grid holds one box.)
void cap_at_half_box(const kin::Frame& frame, double d, bool asked, bool sharded, double step, double& max,
                     std::string& cut) {
  if (!frame.box.periodic[1]) return;
  const double half = frame.box.length(1) / 2.0 / d;
  const char* edge = "Ly";
  if (!(max > half)) return;
  if (asked) {
    throw kin::UsageError("--max " + kin::tools::readable(max) + " d is past half the box (" + edge +
                          "/2 = " + kin::tools::readable(half) + " d): beyond it C is that of the periodic image");
  }
  if (sharded) {
    // Each part would cut it to its own first frame's height, and the parts would not merge.
    throw kin::UsageError("--max: the default " + kin::tools::readable(max) + " d is past half this part's box (" +
                          edge + "/2 = " + kin::tools::readable(half) +
                          " d): give every part of a --shard run the same --max");
  }
  const double last = std::floor(half / step * (1.0 + 1e-12)) * step;  // on the steps' grid
  cut = "the default " + kin::tools::readable(max) + " d cut to " + kin::tools::readable(last) + " d, within " + edge +
        "/2 = " + kin::tools::readable(half) + " d (ell integrates C from 0 to it)";
  kin::tools::info("--max: " + cut);
  max = last;
}

}  // namespace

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
  kin::tools::Verbosity verbosity;
  std::string column;
  double width = 1.0, max = 20.0, step = 0.5, spacing = 0.5;
  bool map = false;
  std::string cells_text;
  std::optional<double> diameter;
  kin::tools::add_frame_input(app, input);
  app.add_option("-c,--column", column, "The column to correlate (e.g. dvy)")->required();
  app.add_option("--width", width, "Coarse-graining length l, in d")
      ->capture_default_str()
      ->check(kin::tools::positive());
  app.add_option("--max", max,
                 "Largest separation D, in d: past half the box height (C of the periodic image) refused; the "
                 "default is cut to it (said, and max_cut= in the table)")
      ->capture_default_str()
      ->check(kin::tools::positive());
  app.add_option("--step", step, "Step of D, in d")->capture_default_str()->check(kin::tools::positive());
  app.add_flag("--map", map, "Write the correlation map (3D for 3D frames) instead of C(D) along y");
  app.add_option("--grid", spacing, "Grid spacing of the map, in d")
      ->capture_default_str()
      ->check(kin::tools::positive());
  app.add_option("--grid-cells", cells_text,
                 "NX,NY (3D: NX,NY,NZ): the map's cells along the box edges instead of --grid's count on the "
                 "first frame: give it to every part of a run split by --shard whose box changes size (the "
                 "parts' first frames differ, and so would their grids)");
  kin::tools::add_diameter_option(app, diameter);
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    std::vector<int> cells;
    for (const auto& item : kin::tools::split_list(cells_text)) {
      const auto n = kin::parse_int(item);
      if (!n || *n < 4 || *n > (1 << 16)) {
        throw CLI::ValidationError("--grid-cells", "'" + item + "' is not a cell count from 4 to 65536");
      }
      cells.push_back(static_cast<int>(*n));
    }
    if (!cells.empty() && !map) throw CLI::ValidationError("--grid-cells", "is for --map");
    // Worked out before anything is read: more separations than this are no curve anyone draws.
    constexpr double kMaxSeparations = 1e5;
    if (max / step > kMaxSeparations) {
      throw CLI::ValidationError("--step", "--max " + kin::tools::readable(max) + " in steps of " +
                                               kin::tools::readable(step) + " is over " +
                                               kin::tools::readable(kMaxSeparations) + " separations");
    }
    double d = 0.0;
    std::string max_cut;
    std::optional<kin::CorrelationAlongY> along;
    std::shared_ptr<kin::CorrelationMap> grid;
    std::vector<double> deltas_d;
    kin::tools::Progress progress(!verbosity.quiet && isatty(2));
    std::int64_t frames = 0;
    int dim = 0;
    input.columns = {column, "radius"};  // (positions are always read, z of 3D frames too)
    const kin::PartRecord part = kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t) {
      kin::tools::require_column(frame, column, input);  // before the notes of the first frame
      if (d == 0.0) {
        d = kin::tools::resolve_diameter(frame, diameter);
        frame.box.require_shear_axes();
        if (!map) cap_at_half_box(frame, d, app.count("--max") > 0, !input.shard.whole(), step, max, max_cut);
        if (map) {
          if (!cells.empty() && static_cast<int>(cells.size()) != frame.dim) {
            throw CLI::ValidationError("--grid-cells", "gives " + std::to_string(cells.size()) + " counts for " +
                                                           std::to_string(frame.dim) + "D frames");
          }
          std::array<int, 3> n = {0, 0, 0};
          for (std::size_t a = 0; a < cells.size(); ++a) n[a] = cells[a];
          grid = std::make_shared<kin::CorrelationMap>(spacing * d, width * d, n);
        } else {
          std::vector<double> deltas;
          for (double x = 0.0; x <= max * (1.0 + 1e-12); x += step) {
            deltas_d.push_back(x);
            deltas.push_back(x * d);
          }
          if (deltas.size() < 2) throw CLI::ValidationError("--step", "is larger than --max: one separation only");
          along.emplace(deltas, width * d);
        }
      }
      if (dim == 0) dim = frame.dim;
      if (frame.dim != dim) {
        throw kin::Error("the frame is " + std::to_string(frame.dim) + "D, the first was " + std::to_string(dim) + "D");
      }
      frame.box.require_shear_axes();  // C along y is along the gradient of kin's shear
      if (grid) {
        grid->add(frame, column);
      } else {
        along->add(frame, column);
      }
      progress.update("frame " + std::to_string(++frames));
    });
    kin::tools::CorrResult result;
    result.column = column;
    result.diameter = d;
    result.width = width;
    result.max = max;
    result.max_cut = max_cut;
    result.part = part;
    result.spacing = spacing;
    result.frames = frames;
    if (grid) {
      result.map = std::move(grid);
    } else {
      // Separations and the width in d from here on (the requested ones, exactly).
      result.along = kin::CorrelationAlongY::from_sums(deltas_d, width, along->numerator(), along->denominator(),
                                                       along->frames(), along->grains());
    }
    kin::tools::TableWriter table("kin-corr");
    table.meta("inputs", kin::tools::inputs_text(input.paths));
    result.write(table);
    table.close();
    return 0;
  });
}

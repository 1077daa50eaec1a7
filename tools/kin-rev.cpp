// kin-rev: REV curves <sigma>(W) and the REV size W0 (the paper's section V).
#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistic_options.hpp"
#include "common/statistics.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "REV curves (Shekari et al. 2023, section V): split the box into square cells of side W (3D frames: "
      "cubic cells), take the standard deviation of a column over the grains of each cell holding at least "
      "two (NaN values skipped), and average over cells and frames. Cells are taken in the box's own "
      "coordinates (in a Lees-Edwards box they lean with the tilt), a side along an edge measured as a "
      "fraction of its length Lx, Ly (Lz). --cells exact (the default, the paper's words): cells of side "
      "exactly W from the box's lower corner, the strip left at the upper edges dropped (or, with --partial, "
      "kept as partial cells); --cells tiled: n = max(1, round(L/W)) cells of side L/n per edge. The sides used are "
      "cell_x, cell_y (cell_z) "
      "in the table. Output: one row per column and W (in d), with <sigma>, the number of cells, "
      "<sigma>/<sigma>(W_max) and the exact sums; the header gives W0, the W at which the "
      "curve reaches THRESHOLD times its value at the largest W (linear interpolation), for each "
      "threshold. kin-merge adds tables of parts of the frames into the table of all of them.",
      "kin-rev"};
  kin::tools::FrameInput input;
  kin::tools::RevOptions options;
  kin::tools::Verbosity verbosity;
  kin::tools::add_frame_input(app, input);
  kin::tools::add_rev_options(app, options);
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    const kin::RevSettings settings = kin::tools::rev_settings(app, options, !input.shard.whole());
    input.columns = settings.columns;
    input.columns.push_back("radius");
    kin::RevStatistic rev(settings);
    bool said = false;
    rev.set_part(kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t) {
      rev.add(frame);
      if (!said && !rev.widths_cut().empty()) {
        kin::tools::info("widths: " + rev.widths_cut() + " (the normalisation is <sigma> at the largest width kept)");
      }
      said = true;
    }));
    kin::tools::write_statistic(rev, "kin-rev", kin::tools::inputs_text(input.paths));
    return 0;
  });
}

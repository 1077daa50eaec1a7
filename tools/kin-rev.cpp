// kin-rev: REV curves <sigma>(W) and the REV size W0 (the paper's section V).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/rev.hpp"

namespace {

// More widths than any REV curve needs (the paper's has 39).
constexpr int kMaxValues = 100000;

std::vector<double> parse_numbers(const std::string& option, const std::string& text) {
  std::vector<double> out;
  for (const auto& item : kin::tools::split_list(text)) {
    // FIRST:LAST:STEP expands to a range (inclusive).
    if (item.find(':') != std::string::npos) {
      std::vector<double> parts;
      std::stringstream s(item);
      std::string p;
      while (std::getline(s, p, ':')) {
        const auto v = kin::parse_double(p);
        if (!v || !std::isfinite(*v)) throw CLI::ValidationError(option, "'" + item + "' is not FIRST:LAST:STEP");
        parts.push_back(*v);
      }
      if (parts.size() != 3 || !(parts[0] > 0.0) || !(parts[2] > 0.0) || parts[1] < parts[0]) {
        throw CLI::ValidationError(option, "'" + item + "' is not FIRST:LAST:STEP with 0 < FIRST <= LAST, STEP > 0");
      }
      if ((parts[1] - parts[0]) / parts[2] > kMaxValues) {
        throw CLI::ValidationError(option, "'" + item + "' makes over " + std::to_string(kMaxValues) + " values");
      }
      for (double w = parts[0]; w <= parts[1] * (1.0 + 1e-12); w += parts[2]) out.push_back(w);
      continue;
    }
    const auto v = kin::parse_double(item);
    if (!v || !(*v > 0.0) || !std::isfinite(*v)) {
      throw CLI::ValidationError(option, "'" + item + "' is not a positive number");
    }
    out.push_back(*v);
  }
  if (out.empty()) throw CLI::ValidationError(option, "no values");
  return out;
}

// Exact cells of side W need W <= every edge of the box: a width past that has no whole cell and
// its curve is NaN (and W0, normalised by the largest width, with it). Asked for: refused with
// the box's size; the default 2:40:1 on a smaller box (a 12.6 d 3D box): cut to what fits, said.
void fit_widths_to_box(const kin::Frame& frame, kin::tools::RevResult& result, std::vector<double>& widths_d,
                       bool default_widths, const std::string& width_list, bool sharded) {
  double fits = std::numeric_limits<double>::infinity();
  std::string size;
  for (int a = 0; a < frame.dim; ++a) {
    const double edge = frame.box.length(a) / result.diameter;
    fits = std::min(fits, edge);
    size += (a ? " x " : "") + kin::tools::readable(edge);
  }
  size += " d";
  std::vector<double> kept;
  for (const double w : widths_d) {
    if (w <= fits) kept.push_back(w);
  }
  if (kept.size() == widths_d.size()) return;
  const double too_big = *std::max_element(widths_d.begin(), widths_d.end());
  if (sharded && default_widths && !kept.empty()) {
    // Each part would cut them to its own first frame's box, and the parts would not merge.
    throw kin::UsageError("--widths: the default " + width_list + " reaches past this part's box (" + size +
                          "): give every part of a --shard run the same --widths (at most " +
                          kin::tools::readable(fits) + " d here)");
  }
  if (!default_widths || kept.empty()) {
    throw kin::UsageError("--widths: W = " + kin::tools::readable(too_big) + " d has no whole cell in the box (" +
                          size + "): the largest width that fits is " + kin::tools::readable(fits) +
                          " d (or --partial, or --cells tiled)");
  }
  result.widths_cut =
      "the default " + width_list + " cut to W <= " + kin::tools::readable(kept.back()) + " d: the box is " + size;
  kin::tools::info("widths: " + result.widths_cut + " (the normalisation is <sigma> at the largest width kept)");
  widths_d = kept;
}

}  // namespace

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
  kin::tools::Verbosity verbosity;
  std::string column_list, width_list = "2:40:1", threshold_list = "0.95";
  int ddof = 0;
  std::optional<double> diameter;
  bool partial = false;
  std::string cells = "exact";
  kin::tools::add_frame_input(app, input);
  app.add_option("-c,--columns", column_list, "Columns (comma-separated), e.g. eps_s,w,eps_v");
  app.add_option("--widths", width_list,
                 "Cell widths in d: a list and/or FIRST:LAST:STEP ranges. With exact cells, a width past the box's "
                 "shortest edge is refused; the default is cut to it (said, and widths_cut= in the table)")
      ->capture_default_str();
  app.add_option("--threshold", threshold_list, "Thresholds for W0 (comma-separated)")->capture_default_str();
  app.add_option("--ddof", ddof, "Delta degrees of freedom of a cell's standard deviation")
      ->capture_default_str()
      ->check(CLI::IsMember({0, 1}));
  app.add_option("--cells", cells, "How cells of size W are laid: tiled (round(L/W) per edge) or exact (side W)")
      ->capture_default_str()
      ->check(CLI::IsMember({"tiled", "exact"}));
  app.add_flag("--partial", partial, "With --cells exact: keep the strip at the upper edges as partial cells");
  kin::tools::add_diameter_option(app, diameter);
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    const auto thresholds = parse_numbers("--threshold", threshold_list);
    for (const double t : thresholds) {
      if (!(t > 0.0 && t <= 1.0)) throw CLI::ValidationError("--threshold", "thresholds must be in (0, 1]");
    }
    if (partial && cells != "exact") throw CLI::ValidationError("--partial", "needs --cells exact");
    const kin::RevOptions options{
        .ddof = ddof, .cells = cells == "exact" ? kin::RevCells::Exact : kin::RevCells::Tiled, .keep_partial = partial};
    kin::tools::RevResult result;
    result.ddof = ddof;
    result.threshold_text = threshold_list;
    result.thresholds = thresholds;
    result.cells = cells == "tiled" ? "tiled: n = max(1, round(L/W)) per edge, those with >= 2 grains"
                   : partial        ? "exact: side W from the lower corner, the strip kept as partial cells, those "
                                      "with >= 2 grains"
                                    : "exact: side W from the lower corner, the strip dropped, those with >= 2 grains";
    if (column_list.empty()) throw CLI::ValidationError("--columns", "give the columns to take the REV curves of");
    auto widths_d = parse_numbers("--widths", width_list);
    const bool default_widths = app.count("--widths") == 0;
    std::vector<kin::RevAccumulator> acc;
    std::vector<std::string> names = kin::tools::column_list("--columns", column_list);
    input.columns = names;
    input.columns.push_back("radius");
    int dim = 0;
    result.part = kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t) {
      for (const auto& name : names) kin::tools::require_column(frame, name, input);  // before the notes
      if (acc.empty()) {
        result.diameter = kin::tools::resolve_diameter(frame, diameter);
        dim = frame.dim;
        if (options.cells == kin::RevCells::Exact && !options.keep_partial) {
          fit_widths_to_box(frame, result, widths_d, default_widths, width_list, !input.shard.whole());
        }
        std::vector<double> widths;
        for (const double w : widths_d) widths.push_back(w * result.diameter);
        for (std::size_t k = 0; k < names.size(); ++k) acc.emplace_back(widths, options);
      }
      if (frame.dim != dim) {
        throw kin::Error("the frame is " + std::to_string(frame.dim) + "D, the first was " + std::to_string(dim) + "D");
      }
      for (std::size_t k = 0; k < names.size(); ++k) {
        kin::tools::require_column(frame, names[k], input);
        acc[k].add(frame, names[k]);
      }
    });
    result.dimension = dim;
    for (std::size_t k = 0; k < names.size(); ++k) {
      result.entries.push_back({names[k], acc[k].curve()});
      // Widths in d from here on (the requested ones, exactly).
      auto& curve = result.entries.back().curve;
      curve.widths = widths_d;
      for (auto* v : {&curve.cell_x, &curve.cell_y, &curve.cell_z}) {
        for (double& w : *v) w /= result.diameter;
      }
    }
    kin::tools::TableWriter table("kin-rev");
    table.meta("inputs", kin::tools::inputs_text(input.paths));
    result.write(table);
    table.close();
    return 0;
  });
}

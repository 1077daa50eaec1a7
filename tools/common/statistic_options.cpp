#include "common/statistic_options.hpp"

#include <cmath>
#include <vector>

#include "common/physics_options.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

namespace {

std::pair<double, double> parse_range(const std::string& text) {
  const auto colon = text.find(':');
  const auto lo = parse_double(text.substr(0, colon));
  const auto hi = colon == std::string::npos ? std::nullopt : parse_double(text.substr(colon + 1));
  if (!lo || !hi || !std::isfinite(*lo) || !std::isfinite(*hi) || !(*lo < *hi)) {
    throw CLI::ValidationError("--range", "expected LO:HI, finite numbers with LO < HI, got '" + text + "'");
  }
  return {*lo, *hi};
}

}  // namespace

void add_pdf_options(CLI::App& app, PdfOptions& o) {
  app.add_option("-c,--columns", o.columns, "Columns to histogram (comma-separated)")->required();
  app.add_option("--bins", o.bins, "Number of bins")->capture_default_str()->check(integer_range(1, 1 << 24));
  app.add_option("--range", o.range, "Histogram range LO:HI for every column (default: each column's min:max)");
  app.add_flag("--fits", o.fits, "Add the normal and Laplace densities of the same mean and standard deviation");
  add_unit_options(app, o.units);
}

PdfSettings pdf_settings(const PdfOptions& o) {
  PdfSettings settings{.columns = column_list("--columns", o.columns),
                       .bins = o.bins,
                       .range = std::nullopt,
                       .fits = o.fits,
                       .units = o.units};
  if (!o.range.empty()) settings.range = parse_range(o.range);
  return settings;
}

void add_rev_options(CLI::App& app, RevOptions& o) {
  app.add_option("-c,--columns", o.columns, "Columns (comma-separated), e.g. eps_s,w,eps_v");
  app.add_option("--widths", o.widths,
                 "Cell widths in d: a list and/or FIRST:LAST:STEP ranges. With exact cells, a width past the box's "
                 "shortest edge is refused; the default is cut to it (said, and widths_cut= in the table)")
      ->capture_default_str();
  app.add_option("--threshold", o.thresholds, "Thresholds for W0 (comma-separated)")->capture_default_str();
  app.add_option("--ddof", o.ddof, "Delta degrees of freedom of a cell's standard deviation")
      ->capture_default_str()
      ->check(CLI::IsMember({0, 1}));
  app.add_option("--cells", o.cells, "How cells of size W are laid: tiled (round(L/W) per edge) or exact (side W)")
      ->capture_default_str()
      ->check(CLI::IsMember({"tiled", "exact"}));
  app.add_flag("--partial", o.partial, "With --cells exact: keep the strip at the upper edges as partial cells");
  add_diameter_option(app, o.diameter);
}

RevSettings rev_settings(const CLI::App& app, const RevOptions& o, bool part_of_split_run) {
  const auto thresholds = number_list("--threshold", o.thresholds);
  for (const double t : thresholds) {
    if (!(t > 0.0 && t <= 1.0)) throw CLI::ValidationError("--threshold", "thresholds must be in (0, 1]");
  }
  if (o.partial && o.cells != "exact") throw CLI::ValidationError("--partial", "needs --cells exact");
  if (o.columns.empty()) throw CLI::ValidationError("--columns", "give the columns to take the REV curves of");
  return {.columns = column_list("--columns", o.columns),
          .widths = number_list("--widths", o.widths),
          .default_widths = app.count("--widths") == 0,
          .width_text = o.widths,
          .part_of_split_run = part_of_split_run,
          .options = {.ddof = o.ddof,
                      .cells = o.cells == "exact" ? RevCells::Exact : RevCells::Tiled,
                      .keep_partial = o.partial},
          .thresholds = thresholds,
          .threshold_text = o.thresholds,
          .diameter = o.diameter};
}

void add_correlation_options(CLI::App& app, CorrelationOptions& o) {
  app.add_option("-c,--column", o.column, "The column to correlate (e.g. dvy)")->required();
  app.add_option("--width", o.width, "Coarse-graining length l, in d")->capture_default_str()->check(positive());
  app.add_option("--max", o.max,
                 "Largest separation D, in d: past half the box height (C of the periodic image) refused; the "
                 "default is cut to it (said, and max_cut= in the table)")
      ->capture_default_str()
      ->check(positive());
  app.add_option("--step", o.step, "Step of D, in d")->capture_default_str()->check(positive());
  app.add_flag("--map", o.map, "Write the correlation map (3D for 3D frames) instead of C(D) along y");
  app.add_option("--grid", o.spacing, "Grid spacing of the map, in d")->capture_default_str()->check(positive());
  app.add_option("--grid-cells", o.cells,
                 "NX,NY (3D: NX,NY,NZ): the map's cells along the box edges instead of --grid's count on the "
                 "first frame: give it to every part of a run split by --shard whose box changes size (the "
                 "parts' first frames differ, and so would their grids)");
  add_diameter_option(app, o.diameter);
}

CorrelationSettings correlation_settings(const CLI::App& app, const CorrelationOptions& o, bool part_of_split_run) {
  std::vector<int> cells;
  for (const auto& item : split_list(o.cells)) {
    const auto n = parse_int(item);
    if (!n || *n < 4 || *n > (1 << 16)) {
      throw CLI::ValidationError("--grid-cells", "'" + item + "' is not a cell count from 4 to 65536");
    }
    cells.push_back(static_cast<int>(*n));
  }
  if (!cells.empty() && !o.map) throw CLI::ValidationError("--grid-cells", "is for --map");
  if (cells.size() > 3) throw CLI::ValidationError("--grid-cells", "gives more than 3 counts");
  // Worked out before anything is read: more separations than this are no curve anyone draws.
  constexpr double kMaxSeparations = 1e5;
  if (o.max / o.step > kMaxSeparations) {
    throw CLI::ValidationError("--step", "--max " + readable(o.max) + " in steps of " + readable(o.step) + " is over " +
                                             readable(kMaxSeparations) + " separations");
  }
  CorrelationSettings settings{.column = o.column,
                               .width = o.width,
                               .max = o.max,
                               .default_max = app.count("--max") == 0,
                               .part_of_split_run = part_of_split_run,
                               .step = o.step,
                               .map = o.map,
                               .spacing = o.spacing,
                               .grid_cells = {},
                               .diameter = o.diameter};
  for (std::size_t a = 0; a < cells.size(); ++a) settings.grid_cells[a] = cells[a];
  return settings;
}

void add_zones_options(CLI::App& app, ZonesOptions& o) {
  app.add_option("-c,--columns", o.columns, "Columns (comma-separated), e.g. eps_s,w,eps_v")->required();
  app.add_option("-k", o.k, "Outliers lie beyond K standard deviations")->capture_default_str()->check(positive());
}

ZonesSettings zones_settings(const ZonesOptions& o) {
  return {.columns = column_list("--columns", o.columns), .k = o.k};
}

}  // namespace kin::tools

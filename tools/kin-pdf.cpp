// kin-pdf: PDFs and moments of columns of frame streams or TSV tables.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistics.hpp"
#include "common/units.hpp"
#include "kin/error.hpp"
#include "kin/histogram.hpp"
#include "kin/moments.hpp"
#include "kin/number_format.hpp"

namespace {

struct Column {
  std::string name;
  kin::Moments moments;
  std::vector<double> values;  // kept only when the range is automatic
  std::optional<kin::Histogram> histogram;
};

std::pair<double, double> parse_range(const std::string& text) {
  const auto colon = text.find(':');
  const auto lo = kin::parse_double(text.substr(0, colon));
  const auto hi = colon == std::string::npos ? std::nullopt : kin::parse_double(text.substr(colon + 1));
  if (!lo || !hi || !std::isfinite(*lo) || !std::isfinite(*hi) || !(*lo < *hi)) {
    throw CLI::ValidationError("--range", "expected LO:HI, finite numbers with LO < HI, got '" + text + "'");
  }
  return {*lo, *hi};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Histogram PDFs of columns, with their count, NaN count, mean, standard deviation (ddof 0), "
      "skewness and Pearson kurtosis (normal = 3) in the '#' header as <column>.<stat>=value. Reads "
      "frame streams and TSV tables (kin-pairs ... | kin-pdf -c dvy). Output: one row per bin, "
      "columns: column, x (bin centre), pdf, count, and with --fits the normal and Laplace "
      "(exponential) densities of the same mean and standard deviation, as in the paper's Fig. 2. "
      "Without --range, the range is each column's [min, max] and the values are held in memory. The header "
      "holds the exact state (<column>.m2, .m3, .m4, .lo, .hi, .below, .above): kin-merge adds tables of "
      "parts of the frames (made with the same --range) into the table of all of them.",
      "kin-pdf"};
  kin::tools::FrameInput input;
  kin::tools::UnitOptions units;
  kin::tools::Verbosity verbosity;
  std::string column_list;
  int bins = 100;
  std::string range;
  bool fits = false;
  kin::tools::add_frame_input(app, input);
  app.add_option("-c,--columns", column_list, "Columns to histogram (comma-separated)")->required();
  app.add_option("--bins", bins, "Number of bins")->capture_default_str()->check(kin::tools::integer_range(1, 1 << 24));
  app.add_option("--range", range, "Histogram range LO:HI for every column (default: each column's min:max)");
  app.add_flag("--fits", fits, "Add the normal and Laplace densities of the same mean and standard deviation");
  kin::tools::add_unit_options(app, units);
  kin::tools::add_verbosity(app, verbosity);
  kin::tools::declare_stdout(app);
  return kin::tools::run(app, argc, argv, [&] {
    std::optional<std::pair<double, double>> fixed;
    if (!range.empty()) fixed = parse_range(range);
    std::vector<Column> columns;
    for (const auto& n : kin::tools::column_list("--columns", column_list)) columns.push_back({n, {}, {}, {}});
    if (fixed) {
      for (auto& c : columns) c.histogram.emplace(fixed->first, fixed->second, bins);
    }
    std::int64_t frames = 0;
    for (const auto& c : columns) input.columns.push_back(c.name);
    input.columns.push_back("radius");  // --units inertial may take d from it
    const kin::PartRecord part = kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t) {
      ++frames;
      for (auto& c : columns) {
        kin::tools::require_column(frame, c.name, input);
        const double factor = kin::tools::unit_factor(units, frame, c.name);
        const auto& col = frame.column(c.name);
        const auto* integers = std::get_if<std::vector<std::int64_t>>(&col.data);
        const auto reals = integers ? std::span<const double>() : frame.real(c.name);
        for (std::size_t i = 0; i < frame.size(); ++i) {
          const double v = factor * (integers ? static_cast<double>((*integers)[i]) : reals[i]);
          c.moments.add(v);
          if (c.histogram) {
            c.histogram->add(v);
          } else if (!std::isnan(v)) {
            c.values.push_back(v);
          }
        }
      }
    });
    for (const auto& c : columns) {
      if (c.moments.count() > 0) continue;
      const std::string why = c.moments.nan_count() > 0
                                  ? "all " + std::to_string(c.moments.nan_count()) + " of its values are NaN"
                                  : "the frames have no grains";
      throw kin::Error("column '" + c.name + "' has nothing to histogram: " + why);
    }
    for (const auto& c : columns) {
      if (fits && !(c.moments.stddev() > 0.0)) {
        kin::tools::warn("--fits: column '" + c.name +
                         "' has standard deviation 0 (every value equal): its normal and Laplace densities are nan");
      }
    }
    kin::tools::PdfResult result;
    result.units = units.system;
    result.unit_scales = kin::tools::unit_scales(units);
    result.part = part;
    result.bins = bins;
    result.range = fixed;
    result.fits = fits;
    result.frames = frames;
    for (auto& c : columns) {
      if (!c.histogram) {
        const double lo = c.moments.count() ? c.moments.min() : 0.0;
        double hi = c.moments.count() ? c.moments.max() : 1.0;
        if (!(hi > lo)) hi = lo + 1.0;
        c.histogram.emplace(lo, hi, bins);
        for (const double v : c.values) c.histogram->add(v);
      }
      result.entries.push_back({c.name, c.moments, *c.histogram});
    }
    kin::tools::TableWriter table("kin-pdf");
    table.meta("inputs", kin::tools::inputs_text(input.paths));
    result.write(table);
    table.close();
    return 0;
  });
}

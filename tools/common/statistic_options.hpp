#pragma once
// The options of each statistic (kin/statistics/*.hpp), declared once: the statistics tools
// (kin-pdf, kin-rev, kin-corr, kin-zones) take them on their command line, and kin-stats in
// each statistic's own option list. Each gives the statistic's settings once parsed,
// throwing CLI::ValidationError (exit 2) for settings that do not go together.
#include <optional>
#include <string>

#include "common/cli.hpp"
#include "common/units.hpp"
#include "kin/statistics/correlation.hpp"
#include "kin/statistics/pdf.hpp"
#include "kin/statistics/rev.hpp"
#include "kin/statistics/zones.hpp"

namespace kin::tools {

// -c, --bins, --range, --fits and the unit options.
struct PdfOptions {
  std::string columns;
  int bins = 100;
  std::string range;
  bool fits = false;
  UnitOptions units;
};
void add_pdf_options(CLI::App& app, PdfOptions& options);
PdfSettings pdf_settings(const PdfOptions& options);

// -c, --widths, --threshold, --ddof, --cells, --partial, --diameter.
struct RevOptions {
  std::string columns, widths = kRevDefaultWidths, thresholds = kRevDefaultThresholds, cells = "exact";
  int ddof = 0;
  bool partial = false;
  std::optional<double> diameter;
};
void add_rev_options(CLI::App& app, RevOptions& options);
// part_of_split_run: the frames are a part of a run (--shard, a block), whose default widths
// must not be cut to its own box.
RevSettings rev_settings(const CLI::App& app, const RevOptions& options, bool part_of_split_run);

// -c, --width, --max, --step, --map, --grid, --grid-cells, --diameter.
struct CorrelationOptions {
  std::string column;
  double width = 1.0, max = 20.0, step = 0.5, spacing = 0.5;
  bool map = false;
  std::string cells;
  std::optional<double> diameter;
};
void add_correlation_options(CLI::App& app, CorrelationOptions& options);
CorrelationSettings correlation_settings(const CLI::App& app, const CorrelationOptions& options,
                                         bool part_of_split_run);

// -c and -k of kin-zones' report.
struct ZonesOptions {
  std::string columns;
  double k = 2.0;
};
void add_zones_options(CLI::App& app, ZonesOptions& options);
ZonesSettings zones_settings(const ZonesOptions& options);

}  // namespace kin::tools

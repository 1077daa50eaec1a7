// kin-zones: hot and cold zones (the paper's Fig. 6 j-l) and whether those of several columns
// coincide.
#include <cmath>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/zones.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Flag each grain whose value lies more than K standard deviations (ddof 0) from its frame's mean, "
      "for each column: a column <col>_zone is added, +1 (hot), -1 (cold) or 0 (and 0 for NaN), and the "
      "frames pass on (extended XYZ on stdout, or -o FILE). The report (--report FILE, a TSV; '-' for "
      "stdout when the frames go to -o or with --report-only) gives each column's outlier fraction and, "
      "for each pair of columns, the share of their outliers on the same grains, N(A and B) / sqrt(N(A) N(B)), beside "
      "what chance gives for independent columns, sqrt(P(A) P(B)), and their ratio, with the counts "
      "(kin-merge adds reports of parts of the frames). Grains with a NaN in any of the columns are "
      "left out of the report.",
      "kin-zones"};
  kin::tools::FrameInput input;
  kin::tools::FrameOutput output;
  kin::tools::Verbosity verbosity;
  std::string column_list, report;
  double k = 2.0;
  kin::tools::add_frame_input(app, input);
  kin::tools::add_frame_output(app, output);
  app.add_option("-c,--columns", column_list, "Columns (comma-separated), e.g. eps_s,w,eps_v")->required();
  app.add_option("-k", k, "Outliers lie beyond K standard deviations")
      ->capture_default_str()
      ->check(kin::tools::positive());
  app.add_option("--report", report, "Write the outlier fractions and coincidences to FILE (TSV)");
  kin::tools::declare_output(app, "--report", report);
  bool report_only = false;
  app.add_flag("--report-only", report_only,
               "Write the --report and no frames, reading only the columns it needs (a third of the CPU time of "
               "sending the frames to /dev/null)");
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    const auto names = kin::tools::column_list("--columns", column_list);
    if (report_only && report.empty()) throw CLI::ValidationError("--report-only", "needs --report FILE");
    if (report_only && output.path != "-") throw CLI::ValidationError("--report-only", "writes no frames for -o");
    if (report == "-" && output.path == "-" && !report_only) {
      throw CLI::ValidationError("--report", "'-' needs the frames sent elsewhere with -o FILE, or --report-only");
    }
    // The report's file is made before any frame is read: a report that cannot be written
    // fails the run before the frames are written.
    std::optional<kin::tools::TableWriter> table;
    if (!report.empty()) table.emplace("kin-zones", report);
    kin::Coincidence coincidence(names.size());  // counts: the order frames come in does not matter
    std::mutex coincidence_lock;
    // Flags a frame's outliers and counts them; with zone columns, adds those to the frame.
    const auto zones = [&](kin::Frame& frame, bool zone_columns) {
      std::vector<std::vector<std::int8_t>> flags;
      std::vector<std::vector<bool>> valid;
      for (const auto& name : names) {
        kin::tools::require_column(frame, name, input);
        const auto values = frame.real(name);
        flags.push_back(kin::outlier_flags(values, k));
        valid.emplace_back(values.size());
        for (std::size_t i = 0; i < values.size(); ++i) valid.back()[i] = !std::isnan(values[i]);
      }
      for (std::size_t a = 0; a < names.size() && zone_columns; ++a) {
        auto zone = frame.add_integer(names[a] + "_zone");
        for (std::size_t i = 0; i < zone.size(); ++i) zone[i] = flags[a][i];
      }
      const std::lock_guard lock(coincidence_lock);
      coincidence.add(flags, valid);
    };
    kin::PartRecord part;
    if (report_only) {
      input.columns = names;
      part = kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t) { zones(frame, false); });
    } else {
      part = kin::tools::filter_frames(app, input, output, [&](kin::Frame& frame) { zones(frame, true); });
    }
    if (!table) return 0;
    table->meta("inputs", kin::tools::inputs_text(input.paths));
    kin::tools::ZonesResult result{names, k, coincidence, part};
    result.write(*table);
    table->close();
    return 0;
  });
}

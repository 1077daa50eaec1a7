// kin-zones: hot and cold zones (the paper's Fig. 6 j-l) and whether those of several columns
// coincide.
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistic_options.hpp"
#include "common/statistics.hpp"
#include "kin/formats/output_stage.hpp"
#include "kin/statistics/zones.hpp"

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
  kin::tools::ZonesOptions options;
  std::string report;
  kin::tools::add_frame_input(app, input);
  kin::tools::add_frame_output(app, output);
  kin::tools::add_zones_options(app, options);
  app.add_option("--report", report, "Write the outlier fractions and coincidences to FILE (TSV)");
  kin::tools::declare_output(app, "--report", report);
  bool report_only = false;
  app.add_flag("--report-only", report_only,
               "Write the --report and no frames, reading only the columns it needs (a third of the CPU time of "
               "sending the frames to /dev/null)");
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    const kin::ZonesSettings settings = kin::tools::zones_settings(options);
    const auto& names = settings.columns;
    if (report_only && report.empty()) throw CLI::ValidationError("--report-only", "needs --report FILE");
    if (report_only && output.path != "-") throw CLI::ValidationError("--report-only", "writes no frames for -o");
    if (report == "-" && output.path == "-" && !report_only) {
      throw CLI::ValidationError("--report", "'-' needs the frames sent elsewhere with -o FILE, or --report-only");
    }
    if (report_only) output.path.clear();  // no frames: stdout is the report's to take
    // The report's file is made before any frame is read: a report that cannot be written
    // fails the run before the frames are written. The frames' file and the report are put in
    // place together, once both are made.
    kin::formats::OutputStage stage;
    std::optional<kin::tools::TableWriter> table;
    if (!report.empty()) table.emplace("kin-zones", report);
    kin::ZonesStatistic statistic(settings);  // counts: the order of frames does not matter
    std::mutex statistic_lock;
    // Flags a frame's outliers and counts them; with zone columns, adds those to the frame.
    const auto zones = [&](kin::Frame& frame, bool zone_columns) {
      const auto flags = statistic.flags(frame);
      for (std::size_t a = 0; a < names.size() && zone_columns; ++a) {
        auto zone = frame.add_integer(names[a] + "_zone");
        for (std::size_t i = 0; i < zone.size(); ++i) zone[i] = flags.zone[a][i];
      }
      const std::lock_guard lock(statistic_lock);
      statistic.add_flags(flags);
    };
    if (report_only) {
      input.columns = names;
      statistic.set_part(
          kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t) { zones(frame, false); }));
    } else {
      statistic.set_part(kin::tools::filter_frames(app, input, output, [&](kin::Frame& frame) { zones(frame, true); }));
    }
    if (table) kin::tools::write_statistic(statistic, *table, kin::tools::inputs_text(input.paths));
    stage.commit();
    return 0;
  });
}

// kin-meta: the frames' metadata (a run's friction, solid fraction, stresses) as a kin table,
// read from any format kin reads, so that scripts take them by name instead of grepping
// 'key=' out of extended XYZ (which an H5MD file or a gzip stream does not show).
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/frames.hpp"
#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/moments.hpp"
#include "kin/number_format.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "The frames' metadata as a table: one row per frame (frame index, step, time, then each key), or with "
      "--mean one row of the means over frames (each KEY, its standard deviation over frames KEY_std, and "
      "frames). The keys are -k's, or every key of the first frame whose value is a number (in the order of "
      "the file); a frame without one of them, or with a value that is no number, is an error.",
      "kin-meta"};
  kin::tools::FrameInput input;
  kin::tools::Verbosity verbosity;
  std::string key_list, output = "-";
  bool mean = false;
  kin::tools::add_frame_input(app, input);
  app.add_option("-k,--keys", key_list, "Metadata keys (comma-separated), e.g. friction_coefficient,solid_fraction");
  app.add_flag("--mean", mean, "One row of the means over frames (and standard deviations) instead of one per frame");
  app.add_option("-o,--output", output, "Write the table to FILE instead of stdout")->capture_default_str();
  kin::tools::declare_output(app, "-o", output);
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    // A key twice would make a table with a column twice, which nothing reads.
    std::vector<std::string> keys =
        key_list.empty() ? std::vector<std::string>{} : kin::tools::column_list("-k", key_list);
    std::vector<kin::Moments> moments;
    std::int64_t frames = 0;
    kin::tools::TableWriter table("kin-meta", output);
    table.meta("inputs", kin::tools::inputs_text(input.paths));
    input.columns = {"id"};  // (positions are always read; the metadata is what is wanted)
    kin::tools::for_each_frame(app, input, [&](kin::Frame& frame, std::int64_t index) {
      if (frames == 0) {
        if (keys.empty()) {
          for (const auto& [key, value] : frame.meta.entries()) {
            if (kin::parse_double(value)) keys.push_back(key);
          }
          if (keys.empty()) throw kin::Error("the first frame has no numeric metadata");
        }
        moments.resize(keys.size());
        if (!mean) {
          std::vector<std::pair<std::string, kin::ColumnType>> names{
              {"frame", kin::ColumnType::Integer}, {"step", kin::ColumnType::Integer}, {"time", kin::ColumnType::Real}};
          for (const auto& key : keys) names.emplace_back(key, kin::ColumnType::Real);
          table.columns(names);
        }
      }
      if (!mean) table.cell(index).cell(frame.step).cell(frame.time);
      for (std::size_t k = 0; k < keys.size(); ++k) {
        if (!frame.meta.has(keys[k])) throw kin::Error("no metadata '" + keys[k] + "'");
        const double v = *frame.meta.number(keys[k]);
        if (mean) {
          moments[k].add(v);
        } else {
          table.cell(v);
        }
      }
      if (!mean) table.end_row();
      ++frames;
    });
    if (mean) {
      std::vector<std::pair<std::string, kin::ColumnType>> names{{"frames", kin::ColumnType::Integer}};
      for (const auto& key : keys) {
        names.emplace_back(key, kin::ColumnType::Real);
        names.emplace_back(key + "_std", kin::ColumnType::Real);
      }
      table.columns(names);
      table.cell(frames);
      for (const auto& m : moments) table.cell(m.mean()).cell(m.stddev(1));
      table.end_row();
    }
    table.close();
    return 0;
  });
}

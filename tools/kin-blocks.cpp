// kin-blocks: statistical errors by block averages, from tables of blocks of consecutive frames
// or from a per-frame series.
#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/outputs.hpp"
#include "common/statistics.hpp"
#include "kin/block_average.hpp"
#include "kin/error.hpp"
#include "kin/formats/table.hpp"
#include "kin/number_format.hpp"

namespace {

struct Row {
  std::string quantity;
  kin::BlockEstimate estimate;
  double block_length = std::numeric_limits<double>::quiet_NaN();
  double autocorrelation_time = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace

namespace {

// The frames a table's statistic holds: its frames= or, for kin-rev, its first column's.
std::optional<std::int64_t> frames_of(const kin::Table& table) {
  if (const auto n = table.meta.number("frames")) return static_cast<std::int64_t>(*n);
  for (const auto& [key, value] : table.meta.entries()) {
    if (key.size() > 7 && key.ends_with(".frames")) {
      if (const auto n = kin::parse_int(value)) return *n;
    }
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Standard errors by block averages (Flyvbjerg & Petersen 1989). -k KEYS TABLE...: one table per block "
      "of consecutive frames (a tool run with --shard K/B --shard-by block, K = 1..B); each KEY's value (its "
      "'# KEY=' header line) in the B tables gives the mean over blocks and the error sd/sqrt(B) of a value "
      "taken over all the frames. -c COLUMNS --blocks B TABLE: a per-frame series (kin-meta's table); its "
      "mean, the means of B blocks of consecutive rows and their error, the rows per block and the series' "
      "integrated autocorrelation time in rows (Sokal's window): blocks several times longer than that give "
      "nearly independent values, shorter ones an error too small. Output: one row per quantity: quantity, "
      "mean, error, blocks, block_length, autocorrelation_time (the last two NaN with -k). NaN values take "
      "no part.",
      "kin-blocks"};
  std::vector<std::string> paths;
  std::string key_list, column_list, output = "-";
  int blocks = 0;
  kin::tools::Verbosity verbosity;
  app.add_option("tables", paths, "Tables ('-' for stdin, once)")->required();
  auto* keys_option = app.add_option("-k,--keys", key_list, "Header keys (comma-separated), one table per block");
  auto* columns_option = app.add_option("-c,--columns", column_list, "Columns of a per-frame table (comma-separated)");
  keys_option->excludes(columns_option);
  app.add_option("--blocks", blocks, "With -c: the number of blocks")->check(kin::tools::integer_range(2, 1000000));
  app.add_option("-o,--output", output, "Write the table to FILE instead of stdout")->capture_default_str();
  kin::tools::declare_output(app, "-o", output);
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    kin::tools::check_outputs(paths);
    std::vector<Row> rows;
    if (!key_list.empty()) {
      if (blocks > 0) throw CLI::ValidationError("--blocks", "with -k the blocks are the tables given");
      if (paths.size() < 2) throw CLI::ValidationError("tables", "-k needs one table per block, at least two");
      const auto keys = kin::tools::column_list("--keys", key_list);
      std::vector<std::vector<double>> values(keys.size());
      // The blocks must be distinct parts of the frames (the same table twice made the error 0)
      // of nearly equal length (a 1-frame block weighed as much as a 10-frame one).
      std::optional<kin::PartRecord> seen = kin::PartRecord{};
      std::vector<std::pair<std::string, std::int64_t>> lengths;
      for (const auto& path : paths) {
        const kin::Table table = kin::formats::read_table(path);
        try {
          kin::merge_parts(seen, kin::read_part(table));
        } catch (const kin::Error& e) {
          throw kin::Error(path + ": " + e.what() + " (the blocks must be distinct parts of the frames)");
        }
        if (const auto n = frames_of(table)) lengths.emplace_back(path, *n);
        for (std::size_t k = 0; k < keys.size(); ++k) {
          try {
            values[k].push_back(table.meta_number(keys[k]));
          } catch (const kin::Error& e) {
            throw kin::Error(path + ": " + e.what());
          }
        }
      }
      const auto [shortest, longest] = std::minmax_element(
          lengths.begin(), lengths.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
      if (!lengths.empty() && longest->second - shortest->second > 1) {
        throw kin::Error("blocks of unequal length: " + shortest->first + " holds " + std::to_string(shortest->second) +
                         " frames, " + longest->first + " " + std::to_string(longest->second) +
                         " (equal blocks to within a frame: --shard K/B --shard-by block)");
      }
      for (std::size_t k = 0; k < keys.size(); ++k) rows.push_back({keys[k], kin::block_estimate(values[k])});
    } else if (!column_list.empty()) {
      if (blocks == 0) throw CLI::ValidationError("--blocks", "-c needs the number of blocks");
      if (paths.size() != 1) throw CLI::ValidationError("tables", "-c takes one per-frame table");
      const kin::Table table = kin::formats::read_table(paths[0]);
      for (const auto& name : kin::tools::column_list("--columns", column_list)) {
        const std::vector<double> series = table.numbers(name);
        if (series.size() < static_cast<std::size_t>(blocks)) {
          throw kin::Error(paths[0] + ": " + std::to_string(series.size()) + " rows of '" + name + "', fewer than " +
                           std::to_string(blocks) + " blocks");
        }
        Row row{name, kin::block_estimate(kin::block_means(series, static_cast<std::size_t>(blocks)))};
        // The whole series' mean, one block of it (the blocks' mean differs when they are unequal).
        row.estimate.mean = kin::block_means(series, 1)[0];
        row.block_length = static_cast<double>(series.size()) / blocks;
        row.autocorrelation_time = kin::autocorrelation_time(series);
        rows.push_back(row);
      }
    } else {
      throw CLI::ValidationError("--keys", "give -k KEYS (tables of blocks) or -c COLUMNS --blocks B (a series)");
    }
    kin::tools::TableWriter table("kin-blocks", output);
    table.meta("inputs", kin::tools::inputs_text(paths, "tables"));
    table.meta("error", "sd(block values, ddof=1)/sqrt(blocks)");
    table.columns({{"quantity", kin::ColumnType::Text},
                   {"mean", kin::ColumnType::Real},
                   {"error", kin::ColumnType::Real},
                   {"blocks", kin::ColumnType::Integer},
                   {"block_length", kin::ColumnType::Real},
                   {"autocorrelation_time", kin::ColumnType::Real}});
    for (const Row& r : rows) {
      table.cell(r.quantity).cell(r.estimate.mean).cell(r.estimate.error);
      table.cell(static_cast<std::int64_t>(r.estimate.blocks)).cell(r.block_length).cell(r.autocorrelation_time);
      table.end_row();
    }
    table.close();
    return 0;
  });
}

// kin-merge: tables of parts of the frames added up into the table of all of them.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/cli.hpp"
#include "common/outputs.hpp"
#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/formats/output_check.hpp"
#include "kin/formats/output_stage.hpp"
#include "kin/formats/table.hpp"
#include "kin/statistic.hpp"

namespace {

std::string tool_of(const kin::Table& table) {
  const std::string* t = table.meta.find("tool");
  return t ? *t : "(no tool)";
}

// "kin-pdf (pdf), kin-rev (rev), ...": what kin-merge adds.
std::string known_statistics() {
  std::string out;
  for (const auto& kind : kin::statistic_kinds()) {
    if (!out.empty()) out += ", ";
    out += kind.tool.empty() ? kind.name : kind.tool + " (" + kind.name + ")";
  }
  return out;
}

// The tables at paths (one statistic over parts of the frames) merged into output, read one at a
// time (a hundred 3D maps need not fit in memory together) and merged in the order given.
void merge_tables(const std::vector<std::string>& paths, const std::string& output) {
  std::unique_ptr<kin::Statistic> merged;
  std::string tool;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    try {
      const kin::Table table = kin::formats::read_table(paths[k]);
      if (k == 0) {
        tool = tool_of(table);
        if (!kin::statistic_name(table)) {
          throw kin::Error("a " + tool + " table: kin-merge adds the tables of statistics (" + known_statistics() +
                           ")");
        }
        merged = kin::read_statistic(table);
        continue;
      }
      if (tool_of(table) != tool) throw kin::Error("a " + tool_of(table) + " table, the first is a " + tool + " table");
      merged->merge(*kin::read_statistic(table));
    } catch (const kin::Error& e) {
      const std::string what = e.what();
      // Errors the reader raised name the table already.
      if (what.rfind(paths[k] + ":", 0) == 0) throw;
      throw kin::Error(paths[k] + ": " + what);
    }
  }
  kin::tools::write_statistic(*merged, tool, kin::tools::inputs_text(paths, "tables"), output);
}

// The names of the tables (*.tsv, *.tsv.gz) in a folder, sorted.
std::vector<std::string> tables_in(const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw kin::Error(folder + ": not a folder");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    const bool table = name.ends_with(".tsv") || name.ends_with(".tsv.gz");
    if (table && entry.is_regular_file()) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// --into: each table of the first folder merged with the same-named tables of the others into
// into/NAME. One process for a part's every table: a kin process starts in ~8 ms, and five
// of those a flow were a third of a cluster merge job's time (examples/cluster).
void merge_folders(const std::vector<std::string>& folders, const std::string& into) {
  const std::vector<std::string> names = tables_in(folders[0]);
  if (names.empty()) throw kin::Error(folders[0] + ": holds no tables (*.tsv, *.tsv.gz)");
  for (std::size_t k = 1; k < folders.size(); ++k) {
    const std::vector<std::string> others = tables_in(folders[k]);
    for (const auto& name : names) {
      if (!std::binary_search(others.begin(), others.end(), name)) {
        throw kin::Error(folders[k] + ": has no " + name + " (" + folders[0] + " has)");
      }
    }
    for (const auto& name : others) {
      if (!std::binary_search(names.begin(), names.end(), name)) {
        throw kin::Error(folders[k] + ": has " + name + ", " + folders[0] + " has not");
      }
    }
  }
  std::filesystem::create_directories(into);
  const auto parts_of = [&](const std::string& name) {
    std::vector<std::string> paths;
    for (const auto& folder : folders) paths.push_back((std::filesystem::path(folder) / name).string());
    return paths;
  };
  const auto output_of = [&](const std::string& name) { return (std::filesystem::path(into) / name).string(); };
  for (const auto& name : names) kin::formats::check_outputs({{output_of(name), "--into"}}, parts_of(name), false);
  // Every merged table is put in place only once all are made: a part that fails leaves DIR's
  // tables of an earlier run as they were, not half of them replaced.
  kin::formats::OutputStage stage;
  for (const auto& name : names) merge_tables(parts_of(name), output_of(name));
  stage.commit();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Add up tables of a statistic (kin-pdf, kin-rev, kin-corr along y or --map, kin-zones --report, kin-msd, "
      "kin-vacf, and kin-stats' tables of them) made on parts of the same frames (--shard K/N, --frames, or "
      "separate runs; for kin-msd and kin-vacf, parts of the time origins) into the table of all of them: the same "
      "table the tool writes reading every frame at once, but for '# inputs='. Counts and histograms merge "
      "exactly, sums and the numbers derived from them to round-off (1e-12 relative), in any order and "
      "grouping (a merged table merges again). Tables of other tools or other settings (columns, bins, "
      "range, widths, coarse-graining, ...) are refused, naming the setting. kin-pdf tables merge only when "
      "made with --range (without it each part's bins span its own min:max). With --into, the inputs are "
      "folders of tables, one folder a part: each table (*.tsv, *.tsv.gz) of the first is merged with the "
      "same-named ones of the others into DIR; every folder must hold the same tables.",
      "kin-merge"};
  std::vector<std::string> paths;
  std::string output = "-", into;
  kin::tools::Verbosity verbosity;
  app.add_option("tables", paths, "Tables to merge ('-' for stdin, once), or folders of tables with --into")
      ->required();
  auto* output_option =
      app.add_option("-o,--output", output, "Write the merged table to FILE instead of stdout")->capture_default_str();
  app.add_option("--into", into, "The inputs are folders of tables: write each merged table to DIR (made if need be)")
      ->option_text("DIR")
      ->excludes(output_option);
  kin::tools::declare_output(app, "-o", output);
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    // The same part twice (by device and inode: ./p1.tsv, a link) would count its frames twice.
    kin::formats::check_inputs_distinct(paths);
    if (into.empty()) {
      kin::tools::check_outputs(paths);
      merge_tables(paths, output);
    } else {
      merge_folders(paths, into);
    }
    return 0;
  });
}

#include "common/statistics.hpp"

#include "common/cli.hpp"

namespace kin::tools {

std::string inputs_text(const std::vector<std::string>& paths, const std::string& what) {
  return paths.size() == 1 ? paths[0] : std::to_string(paths.size()) + " " + what;
}

void write_statistic(const Statistic& statistic, TableWriter& table, const std::string& inputs) {
  statistic.require_result();
  const Table result = statistic.table();
  for (const auto& warning : statistic.warnings()) warn(warning);
  table.meta("inputs", inputs);
  table.write(result);
  table.close();
}

void write_statistic(const Statistic& statistic, const std::string& tool, const std::string& inputs,
                     const std::string& path) {
  TableWriter table(tool, path);
  write_statistic(statistic, table, inputs);
}

}  // namespace kin::tools

#pragma once
// The statistics tools' tables (kin-pdf, kin-rev, kin-corr, kin-zones, kin-merge): a libkin
// statistic's table (kin/statistic.hpp) after the tool's own header lines.
#include <string>
#include <vector>

#include "kin/formats/table.hpp"
#include "kin/statistic.hpp"

namespace kin::tools {

using formats::TableWriter;

// "# inputs=": the one input's name, or how many there were ("3 files", "7 tables").
std::string inputs_text(const std::vector<std::string>& paths, const std::string& what = "files");

// Writes "# tool=TOOL", "# version=", "# inputs=" and the statistic's table to path ('-':
// stdout), whole or not at all, after its require_result(); says its warnings on stderr.
void write_statistic(const Statistic& statistic, const std::string& tool, const std::string& inputs,
                     const std::string& path = "-");
// The same into a table made before the work (a file that cannot be made fails the run first).
void write_statistic(const Statistic& statistic, TableWriter& table, const std::string& inputs);

}  // namespace kin::tools

#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

std::string inputs_text(const std::vector<std::string>& paths, const std::string& what) {
  return paths.size() == 1 ? paths[0] : std::to_string(paths.size()) + " " + what;
}

std::string join(const std::vector<std::string>& items, char separator) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

std::string join(const std::vector<double>& numbers, char separator) {
  std::vector<std::string> items;
  for (const double v : numbers) items.push_back(format_number(v));
  return join(items, separator);
}

void require_same(const std::string& setting, const std::string& a, const std::string& b) {
  if (a != b) throw Error(setting + " differs: " + a + " here, " + b + " in the first table");
}

void write_part(TableWriter& table, const std::optional<PartRecord>& part) {
  if (part) table.meta("part", part->to_text());
}

std::optional<PartRecord> read_part(const Table& table) {
  const auto* text = table.meta.find("part");
  if (text == nullptr) return std::nullopt;
  return PartRecord::from_text(*text);
}

void merge_parts(std::optional<PartRecord>& mine, const std::optional<PartRecord>& theirs) {
  if (!mine || !theirs) {
    mine.reset();
    return;
  }
  mine->merge(*theirs);
}

}  // namespace kin::tools

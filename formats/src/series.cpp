#include "kin/formats/series.hpp"

#include <glob.h>

#include <algorithm>
#include <cctype>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

namespace {
constexpr std::string_view kBoxSuffix = "_boundingBox";

// A path without its extension (the last dot of its last component).
std::string_view stem_of(std::string_view p) {
  const auto dot = p.find_last_of('.');
  const auto slash = p.find_last_of('/');
  return dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash) ? p : p.substr(0, dot);
}
}  // namespace

std::optional<SeriesName> series_name(std::string_view p) {
  const auto slash = p.find_last_of('/');
  const std::size_t first = slash == std::string_view::npos ? 0 : slash + 1;
  std::size_t end = p.size();
  while (end > first && !std::isdigit(static_cast<unsigned char>(p[end - 1]))) --end;
  std::size_t start = end;
  while (start > first && std::isdigit(static_cast<unsigned char>(p[start - 1]))) --start;
  if (end == start || end - start > 18) return std::nullopt;
  const auto number = parse_int(p.substr(start, end - start));
  if (!number) return std::nullopt;
  return SeriesName{std::string(p.substr(0, start)), std::string(p.substr(end)), *number};
}

std::vector<std::string> expand_glob(const std::string& pattern) {
  if (pattern.find_first_of("*?[") == std::string::npos) return {pattern};
  glob_t found{};
  const int status = ::glob(pattern.c_str(), 0, nullptr, &found);
  std::vector<std::string> out;
  for (std::size_t k = 0; status == 0 && k < found.gl_pathc; ++k) out.emplace_back(found.gl_pathv[k]);
  ::globfree(&found);
  if (out.empty()) throw UsageError("'" + pattern + "' names no file");
  return out;
}

std::vector<std::string> in_series_order(std::vector<std::string> paths) {
  if (paths.size() < 2) return paths;
  std::vector<SeriesName> names;
  for (const auto& p : paths) {
    auto name = series_name(p);
    if (!name) return paths;
    if (!names.empty() && (name->before != names.front().before || name->after != names.front().after)) return paths;
    names.push_back(std::move(*name));
  }
  std::vector<std::size_t> order(paths.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return names[a].number < names[b].number; });
  std::vector<std::string> sorted;
  for (const auto k : order) sorted.push_back(paths[k]);
  return sorted;
}

std::optional<std::string> box_file_stem(std::string_view path) {
  const std::string_view s = stem_of(path);
  if (s.size() <= kBoxSuffix.size() || s.substr(s.size() - kBoxSuffix.size()) != kBoxSuffix) return std::nullopt;
  return std::string(s.substr(0, s.size() - kBoxSuffix.size()));
}

std::vector<std::string> without_box_files(const std::vector<std::string>& paths, std::size_t& dropped) {
  std::vector<std::string> stems;
  for (const auto& p : paths) stems.emplace_back(stem_of(p));
  std::vector<std::string> kept;
  dropped = 0;
  for (const auto& p : paths) {
    const auto data = box_file_stem(p);
    if (data && std::find(stems.begin(), stems.end(), *data) != stems.end()) {
      ++dropped;
    } else {
      kept.push_back(p);
    }
  }
  return kept;
}

}  // namespace kin::formats

#include "kin/formats/series.hpp"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

namespace {
constexpr std::string_view kBoxSuffix = "_boundingBox";
constexpr std::string_view kSeriesBoxInsert = "boundingBox_";
// YADE's VTKRecorder: <fileName>spheres.<iteration>.vtu and, with the pericell recorder, the
// periodic cell in <fileName>pericell.<iteration>.vtu.
constexpr std::string_view kYadeSpheres = "spheres.", kYadeCell = "pericell.";

// Where `marker` followed by a digit starts in the last component of path, if it does.
std::optional<std::size_t> marked_number(std::string_view path, std::string_view marker) {
  const auto slash = path.find_last_of('/');
  const std::size_t name_start = slash == std::string_view::npos ? 0 : slash + 1;
  const auto at = path.find(marker, name_start);
  if (at == std::string_view::npos || at + marker.size() >= path.size() ||
      !std::isdigit(static_cast<unsigned char>(path[at + marker.size()]))) {
    return std::nullopt;
  }
  return at;
}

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

namespace {

// The box files' extensions for a data file's (see vtk_box_file_names).
std::vector<std::string> box_extensions(std::string_view data_extension) {
  if (data_extension == ".vtk") return {".vtk"};
  if (data_extension == ".pvtp" || data_extension == ".pvtu") return {".pvtr", ".pvtu"};
  return {".vtr", ".vtu"};
}

}  // namespace

std::vector<std::string> vtk_box_file_names(const std::string& data_path) {
  const std::string_view path(data_path);
  const std::string_view stem = stem_of(path);
  const std::string_view extension = path.substr(stem.size());
  const auto slash = stem.find_last_of('/');
  const std::size_t name_start = slash == std::string_view::npos ? 0 : slash + 1;
  const auto extensions = box_extensions(extension);
  std::vector<std::string> out;
  if (const auto at = marked_number(stem, kYadeSpheres)) {
    out.push_back(std::string(stem.substr(0, *at)) + std::string(kYadeCell) +
                  std::string(stem.substr(*at + kYadeSpheres.size())) + ".vtu");
  }
  // LIGGGHTS's series form, at each run of digits of the name (the last first).
  for (std::size_t end = stem.size(); end > name_start;) {
    if (!std::isdigit(static_cast<unsigned char>(stem[end - 1]))) {
      --end;
      continue;
    }
    std::size_t start = end;
    while (start > name_start && std::isdigit(static_cast<unsigned char>(stem[start - 1]))) --start;
    for (const auto& ext : extensions) {
      out.push_back(std::string(stem.substr(0, start)) + std::string(kSeriesBoxInsert) +
                    std::string(stem.substr(start)) + ext);
    }
    end = start;
  }
  for (const auto& ext : extensions) out.push_back(std::string(stem) + std::string(kBoxSuffix) + ext);
  return out;
}

std::optional<std::string> box_file_stem(std::string_view path) {
  const std::string_view s = stem_of(path);
  if (s.size() > kBoxSuffix.size() && s.substr(s.size() - kBoxSuffix.size()) == kBoxSuffix) {
    return std::string(s.substr(0, s.size() - kBoxSuffix.size()));
  }
  // YADE's cell: the spheres' file of the same iteration.
  if (const auto at = marked_number(s, kYadeCell)) {
    return std::string(s.substr(0, *at)) + std::string(kYadeSpheres) + std::string(s.substr(*at + kYadeCell.size()));
  }
  // LIGGGHTS's series form: "boundingBox_" then the step's digits, in the file's name.
  const auto at = marked_number(s, kSeriesBoxInsert);
  if (!at) return std::nullopt;
  return std::string(s.substr(0, *at)) + std::string(s.substr(*at + kSeriesBoxInsert.size()));
}

void check_box_files_consistent(const std::vector<std::string>& paths) {
  const std::string* with = nullptr;
  const std::string* without = nullptr;
  for (const auto& path : paths) {
    const std::string_view ext = std::string_view(path).substr(stem_of(path).size());
    if (ext != ".vtp" && ext != ".vtu" && ext != ".pvtp" && ext != ".pvtu") continue;
    const auto names = vtk_box_file_names(path);
    std::error_code ec;
    const bool boxed =
        std::any_of(names.begin(), names.end(), [&](const std::string& n) { return std::filesystem::exists(n, ec); });
    if (boxed && with == nullptr) with = &path;
    if (!boxed && without == nullptr) without = &path;
    if (with != nullptr && without != nullptr) {
      throw Error(*without + ": no box file beside it (" + vtk_box_file_names(*without).front() + " ...), " + *with +
                  " has one: a series' files all have their box, or none does");
    }
  }
}

std::vector<std::string> data_files_of(const std::vector<std::string>& paths, std::string& said) {
  std::size_t dropped = 0;
  auto kept = without_box_files(paths, dropped);
  check_box_files_consistent(kept);
  said = dropped == 0 ? std::string()
                      : std::to_string(dropped) +
                            " of the inputs are the box files of the VTK files beside them (LIGGGHTS's "
                            "*boundingBox*, YADE's *pericell.*), not frames: read as their boxes";
  return kept;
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

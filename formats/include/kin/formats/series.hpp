#pragma once
// Numbered series of files (dump.200.txt, dump.1000.txt: one name but for its last run of
// digits), as simulation codes write one snapshot a file, and the LIGGGHTS box files that sit
// among VTK snapshots (dump_1000.vtu beside dump_1000_boundingBox.vtu).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kin::formats {

// A file name split at the last run of digits of its last component: before, number, after.
struct SeriesName {
  std::string before, after;
  std::int64_t number = 0;
};
std::optional<SeriesName> series_name(std::string_view path);

// The files a shell glob names (sorted; the pattern itself when it has no wildcard), for options
// that take a series as one argument ('--box-from "run/dump.*.txt"'). Throws kin::UsageError
// when it names none.
std::vector<std::string> expand_glob(const std::string& pattern);

// Inputs that are one numbered series in the order of their numbers; any others as given.
std::vector<std::string> in_series_order(std::vector<std::string> paths);

// The path of a LIGGGHTS/LAMMPS box file (<stem>_boundingBox.<ext>) with the box part taken
// out (<stem>), or nullopt when it is not one.
std::optional<std::string> box_file_stem(std::string_view path);

// The inputs without the box files of data files among them (dump_*.vtu names both): those are
// the data's boxes, read by the VTK reader, not frames. `dropped` counts them.
std::vector<std::string> without_box_files(const std::vector<std::string>& paths, std::size_t& dropped);

}  // namespace kin::formats

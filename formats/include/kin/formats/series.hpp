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

// The files that may hold the box of a VTK data file, in the order they are looked for:
// - LIGGGHTS's dump custom/vtk for a series ('post/dump*.vtp'): "boundingBox_" where the '*'
//   was, before the step (post/dumpboundingBox_1000.vtr for post/dump1000.vtp; the step's
//   digit run is not known, so each run of digits in the name, the last first);
// - LIGGGHTS for one file, LAMMPS's dump vtk and kin: <stem>_boundingBox.<ext>;
// - YADE's VTKRecorder with the pericell recorder: yade-pericell.<iter>.vtu for
//   yade-spheres.<iter>.vtu (the periodic cell), first.
// The extension: a rectilinear grid (.vtr, .pvtr after a parallel .pvtp/.pvtu) for an orthogonal
// box, the hexahedron's unstructured grid (.vtu, .pvtu) for a triclinic one; legacy .vtk files
// keep .vtk (dump_custom_vtk.cpp's setFileCurrent and write_vtp/write_vtu).
std::vector<std::string> vtk_box_file_names(const std::string& data_path);

// The path of a box file (<stem>_boundingBox.<ext>, LIGGGHTS's series form
// <prefix>boundingBox_<step...>.<ext>, YADE's <prefix>pericell.<iter>.vtu) with the box part
// and the extension taken out (the data file's stem), or nullopt when it is not one.
std::optional<std::string> box_file_stem(std::string_view path);

// Refuses VTK data files of which some have a box file beside them and some not (LIGGGHTS
// writes one for every step: one missing would give its frame a box around the points among
// the run's boxes). Throws kin::Error naming a file without one and a file with one.
void check_box_files_consistent(const std::vector<std::string>& paths);

// The inputs that hold frames: without_box_files, then check_box_files_consistent. `said` gets
// the one line to tell the user when box files were among them ("" when none).
std::vector<std::string> data_files_of(const std::vector<std::string>& paths, std::string& said);

// The inputs without the box files of data files among them (dump_*.vtu names both): those are
// the data's boxes, read by the VTK reader, not frames. `dropped` counts them.
std::vector<std::string> without_box_files(const std::vector<std::string>& paths, std::size_t& dropped);

}  // namespace kin::formats

// The backend table: every format kin reads or writes, one row each. A new format is its
// backend file(s) and a row here; open_reader, open_writer, parse_format, format_from_extension
// and the tools' --to read the rows.
#include <algorithm>

#include "backends.hpp"
#include "byte_sink.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin_stream.hpp"

namespace kin::formats {

namespace {

// A line of two or more tab-separated names, none a number: a TSV table without kin's '#'
// lines, as pandas (to_csv(sep="\t", index=False)) or a spreadsheet writes it. A fallback:
// every other text format's first line is a keyword or numbers.
bool looks_like_tsv_names(std::string_view l) {
  if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  std::size_t names = 0;
  for (std::size_t start = 0; start <= l.size(); ++names) {
    const std::size_t tab = std::min(l.find('\t', start), l.size());
    const auto name = trim(l.substr(start, tab - start));
    if (name.empty() || parse_double(name)) return false;
    start = tab + 1;
  }
  return names >= 2;
}

bool looks_like_extxyz(std::string_view l) {
  if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  return parse_int(trim(l)).has_value();
}

std::unique_ptr<Writer> write_h5md(const std::string& path) {
  if (ends_with(path, ".gz")) throw Error(path + ": H5MD compresses its own datasets; drop the .gz");
  return make_h5md_writer(path);
}

}  // namespace

// Each row names only the fields its format has; the others stay empty.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
const std::vector<Backend>& backends() {
  static const std::vector<Backend> table = {
      {.format = Format::LammpsDump,
       .title = "LAMMPS dump",
       .aliases = {"dump", "lammpstrj"},
       .extensions = {"dump", "lammpstrj", "lammps"},
       .prefixes = {"dump."},
       .looks = "a LAMMPS dump has 'ITEM: ...'",
       .first_line = [](std::string_view l) { return l.substr(0, 5) == "ITEM:"; },
       .read_lines = make_lammps_dump_reader,
       .write = make_lammps_dump_writer},
      {.format = Format::ExtXyz,
       .title = "extended XYZ",
       .aliases = {"xyz"},
       .extensions = {"xyz", "extxyz"},
       .looks = "extended XYZ the particle count alone",
       .first_line = looks_like_extxyz,
       .read_lines = make_extxyz_reader,
       .write = make_extxyz_writer},
      {.format = Format::Table,
       .title = "kin table",
       .looks = "a kin table '# ...' (or tab-separated column names)",
       .first_line = [](std::string_view l) { return !l.empty() && l.front() == '#'; },
       .fallback_line = looks_like_tsv_names,
       .read_lines = make_table_reader,
       .why_not_written = "tables are written by the analysis tools, not as a trajectory format"},
      {.format = Format::MercuryData,
       .title = "MercuryDPM .data",
       .looks = "a MercuryDPM .data file 'N t xmin ymin [zmin] xmax ymax [zmax]'",
       .first_line = looks_like_mercury,
       .read_lines = make_mercury_reader,
       .why_not_written = "kin reads MercuryDPM .data files but does not write them"},
      {.format = Format::Vtk,
       .title = "VTK XML",
       .aliases = {"vtp", "vtu", "pvd"},
       .extensions = {"vtp", "vtu", "pvd", "pvtp", "pvtu"},
       .looks = "VTK '<?xml'",
       .first_line = [](std::string_view l) { return l.substr(0, 5) == "<?xml" || l.substr(0, 8) == "<VTKFile"; },
       .read_whole = make_vtk_reader,
       .write = make_vtk_writer},
      {.format = Format::H5md,
       .title = "H5MD",
       .aliases = {"h5", "hdf5"},
       .extensions = {"h5", "h5md", "hdf5"},
       .looks = "H5MD is HDF5",
       .magic = std::string_view("\x89HDF\r\n\x1a\n", 8),
       .container = "HDF5",
       .read_file = make_h5md_child_reader,
       .read_memory = make_h5md_child_reader_from_memory,
       .write = write_h5md},
      {.format = Format::KinStream,
       .title = "kin frame stream",
       .aliases = {"kinf"},
       .extensions = {"kinf"},
       .looks = "kin's frame stream is binary, from --to kin",
       .magic = kin_stream::kMagic,
       .container = "kin frame stream",
       .read_stream = make_kin_stream_reader,
       .write = make_kin_stream_writer},
  };
  return table;
}
#pragma GCC diagnostic pop

const Backend& backend(Format format) {
  for (const auto& b : backends()) {
    if (b.format == format) return b;
  }
  throw Error("no format '" + std::string(format.name()) + "'");
}

std::string_view to_string(Format format) { return format.name(); }

std::optional<Format> parse_format(std::string_view name) {
  for (const auto& b : backends()) {
    if (b.format.name() == name || std::find(b.aliases.begin(), b.aliases.end(), name) != b.aliases.end()) {
      return b.format;
    }
  }
  return std::nullopt;
}

std::optional<Format> format_from_extension(std::string_view path) {
  if (ends_with(path, ".gz")) path.remove_suffix(3);
  const auto slash = path.find_last_of('/');
  const auto base = slash == std::string_view::npos ? path : path.substr(slash + 1);
  const auto dot = base.find_last_of('.');
  if (dot != std::string_view::npos) {
    const auto ext = base.substr(dot + 1);
    for (const auto& b : backends()) {
      if (std::find(b.extensions.begin(), b.extensions.end(), ext) != b.extensions.end()) return b.format;
    }
  }
  // LAMMPS users name dumps "dump.run" as often as "run.dump".
  for (const auto& b : backends()) {
    for (const auto prefix : b.prefixes) {
      if (base.substr(0, prefix.size()) == prefix) return b.format;
    }
  }
  return std::nullopt;
}

std::vector<std::string> writable_format_names(bool with_aliases) {
  std::vector<std::string> out;
  for (const auto& b : backends()) {
    if (!b.write) continue;
    out.emplace_back(b.format.name());
    if (with_aliases) out.insert(out.end(), b.aliases.begin(), b.aliases.end());
  }
  return out;
}

}  // namespace kin::formats

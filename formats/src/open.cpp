// Opening a trajectory: the format is sniffed from the first bytes, in order (gzip magic,
// then the HDF5 signature, then the text formats' own first line); the file name is never
// consulted for reading.
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>
#include <optional>

#include "backends.hpp"
#include "byte_sink.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/part.hpp"
#include "zstd_source.hpp"

namespace kin::formats {

namespace {

constexpr std::size_t kSniff = 4096;
constexpr std::string_view kHdf5Magic("\x89HDF\r\n\x1a\n", 8);
constexpr std::string_view kByteOrderMark("\xef\xbb\xbf", 3);

bool is_gzip(std::string_view head) {
  return head.size() >= 2 && static_cast<unsigned char>(head[0]) == 0x1f && static_cast<unsigned char>(head[1]) == 0x8b;
}

// The first non-blank line of a text head (possibly cut at the end of the sniffed bytes).
std::string_view first_line(std::string_view head) {
  std::size_t pos = 0;
  while (pos < head.size()) {
    auto end = head.find('\n', pos);
    if (end == std::string_view::npos) end = head.size();
    const auto line = trim(head.substr(pos, end - pos));
    if (!line.empty() && line != "\r") return line;
    pos = end + 1;
  }
  return {};
}

std::unique_ptr<Reader> open_sniffed(std::string head, std::unique_ptr<ByteSource> source, const std::string& name,
                                     const std::function<std::unique_ptr<Reader>(std::string head)>& hdf5);

struct TextSniffer {
  Format format;
  std::function<bool(std::string_view line)> matches;
  std::function<std::unique_ptr<Reader>(std::unique_ptr<LineReader>)> make;
};

// A line of two or more tab-separated names, none a number: a TSV table without kin's '#'
// lines, as pandas (to_csv(sep="\t", index=False)) or a spreadsheet writes it. Last in the
// order: every other text format's first line is a keyword or numbers.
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

const std::array<TextSniffer, 5>& text_sniffers() {
  static const std::array<TextSniffer, 5> table = {{
      {Format::Table, [](std::string_view l) { return !l.empty() && l.front() == '#'; }, make_table_reader},
      {Format::LammpsDump, [](std::string_view l) { return l.substr(0, 5) == "ITEM:"; }, make_lammps_dump_reader},
      {Format::ExtXyz,
       [](std::string_view l) {
         if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
         return parse_int(trim(l)).has_value();
       },
       make_extxyz_reader},
      {Format::MercuryData, looks_like_mercury, make_mercury_reader},
      {Format::Table, looks_like_tsv_names, make_table_reader},
  }};
  return table;
}

std::unique_ptr<Reader> open_text(std::unique_ptr<ByteSource> source, const std::string& name,
                                  const std::string& compression) {
  std::string head = read_prefix(*source, kSniff);
  if (head.empty()) throw Error(name + ": empty input");
  if (head.compare(0, kHdf5Magic.size(), kHdf5Magic) == 0) {
    throw Error(name + ": HDF5 inside gzip cannot be read; decompress it first");
  }
  // A UTF-8 byte-order mark (Windows editors write one) is not part of the text.
  if (head.compare(0, kByteOrderMark.size(), kByteOrderMark) == 0) head.erase(0, kByteOrderMark.size());
  const auto line = first_line(head);
  // VTK's XML is read whole (its appended data is binary, its elements nest).
  if (line.substr(0, 5) == "<?xml" || line.substr(0, 8) == "<VTKFile") {
    std::string bytes = std::move(head);
    char buf[1 << 16];
    for (std::size_t got; (got = source->read(buf, sizeof buf)) > 0;) bytes.append(buf, got);
    auto reader = make_vtk_reader(std::move(bytes), name);
    reader->set_compression(compression);
    return reader;
  }
  for (const auto& s : text_sniffers()) {
    if (!s.matches(line)) continue;
    auto in = std::make_unique<LineReader>(std::make_unique<PrefixedSource>(std::move(head), std::move(source)), name);
    auto reader = s.make(std::move(in));
    reader->set_compression(compression);
    return reader;
  }
  throw Error(
      name + ": unknown format: the first line is '" + printable(line.substr(0, 60)) +
      "', where a LAMMPS dump has 'ITEM: ...', extended XYZ the particle count alone, a kin table '# ...' (or "
      "tab-separated "
      "column names), a MercuryDPM .data file 'N t xmin ymin [zmin] xmax ymax [zmax]', VTK '<?xml' (and H5MD is HDF5)");
}

std::unique_ptr<Reader> open_source(std::unique_ptr<ByteSource> source, const std::string& name,
                                    std::optional<std::uint64_t> size,
                                    const std::function<std::unique_ptr<Reader>(std::string head)>& hdf5) {
  std::string head = read_prefix(*source, kSniff);
  if (head.empty()) throw Error(name + ": empty input");
  const std::string identity = content_identity(size, head.data(), head.size());
  auto reader = open_sniffed(std::move(head), std::move(source), name, hdf5);
  reader->set_identity(identity);
  return reader;
}

std::unique_ptr<Reader> open_sniffed(std::string head, std::unique_ptr<ByteSource> source, const std::string& name,
                                     const std::function<std::unique_ptr<Reader>(std::string head)>& hdf5) {
  if (head.compare(0, kHdf5Magic.size(), kHdf5Magic) == 0) return hdf5(std::move(head));
  const bool gz = is_gzip(head), zst = is_zstd(head);
  auto replay = std::make_unique<PrefixedSource>(std::move(head), std::move(source));
  if (gz) {
    return open_text(std::make_unique<GzipSource>(std::move(replay), name), name, "gzip");
  }
  if (zst) {
    return open_text(std::make_unique<ZstdSource>(std::move(replay), name), name, "zstd");
  }
  return open_text(std::move(replay), name, "");
}

// Lines of a text input, gzip or zstd undone by their magic (tables are read so).
std::unique_ptr<LineReader> text_lines(std::unique_ptr<ByteSource> source, const std::string& name) {
  std::string head = read_prefix(*source, kSniff);
  if (head.compare(0, kHdf5Magic.size(), kHdf5Magic) == 0) throw Error(name + ": an HDF5 file, not a table");
  const bool gz = is_gzip(head), zst = is_zstd(head);
  std::unique_ptr<ByteSource> replay = std::make_unique<PrefixedSource>(std::move(head), std::move(source));
  if (gz) replay = std::make_unique<GzipSource>(std::move(replay), name);
  if (zst) replay = std::make_unique<ZstdSource>(std::move(replay), name);
  return std::make_unique<LineReader>(std::move(replay), name);
}

}  // namespace

std::unique_ptr<LineReader> open_text_lines(const std::string& path) {
  return text_lines(std::make_unique<FdSource>(path), path == "-" ? "stdin" : path);
}

std::unique_ptr<LineReader> open_text_lines_from_memory(std::string bytes, const std::string& name) {
  return text_lines(std::make_unique<MemorySource>(std::move(bytes)), name);
}

std::string_view to_string(Format format) {
  switch (format) {
    case Format::LammpsDump: return "lammps";
    case Format::ExtXyz: return "extxyz";
    case Format::H5md: return "h5md";
    case Format::Table: return "table";
    case Format::Vtk: return "vtk";
    case Format::MercuryData: return "mercurydpm";
  }
  return "?";
}

std::optional<Format> parse_format(std::string_view name) {
  if (name == "lammps" || name == "dump" || name == "lammpstrj") return Format::LammpsDump;
  if (name == "extxyz" || name == "xyz") return Format::ExtXyz;
  if (name == "h5md" || name == "h5" || name == "hdf5") return Format::H5md;
  if (name == "vtk" || name == "vtp" || name == "vtu" || name == "pvd") return Format::Vtk;
  return std::nullopt;
}

std::optional<Format> format_from_extension(std::string_view path) {
  if (ends_with(path, ".gz")) path.remove_suffix(3);
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) {
    // LAMMPS users name dumps "dump.run" as often as "run.dump".
    const auto base = slash == std::string_view::npos ? path : path.substr(slash + 1);
    if (base.substr(0, 5) == "dump.") return Format::LammpsDump;
    return std::nullopt;
  }
  const auto ext = path.substr(dot + 1);
  if (ext == "dump" || ext == "lammpstrj" || ext == "lammps") return Format::LammpsDump;
  if (ext == "xyz" || ext == "extxyz") return Format::ExtXyz;
  if (ext == "h5" || ext == "h5md" || ext == "hdf5") return Format::H5md;
  if (ext == "vtp" || ext == "vtu" || ext == "pvd" || ext == "pvtp" || ext == "pvtu") return Format::Vtk;
  const auto base = slash == std::string_view::npos ? path : path.substr(slash + 1);
  if (base.substr(0, 5) == "dump.") return Format::LammpsDump;
  return std::nullopt;
}

std::unique_ptr<Reader> open_reader(const std::string& path) {
  const std::string name = path == "-" ? "stdin" : path;
  struct stat st {};
  std::optional<std::uint64_t> size;
  if (path != "-" && ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
    size = static_cast<std::uint64_t>(st.st_size);
  return open_source(std::make_unique<FdSource>(path), name, size, [&](std::string) -> std::unique_ptr<Reader> {
    if (path == "-") throw Error("stdin: H5MD (HDF5) needs a seekable file; give its path instead of '-'");
    return make_h5md_reader(path);
  });
}

std::unique_ptr<Reader> open_reader_from_memory(std::string bytes, std::string name) {
  auto keep = std::make_shared<std::string>(bytes);
  const std::uint64_t size = bytes.size();
  return open_source(std::make_unique<MemorySource>(std::move(bytes)), name, size,
                     [&](std::string) { return make_h5md_reader_from_memory(*keep, name); });
}

const std::vector<std::string>& Reader::notes() const {
  static const std::vector<std::string> none;
  return none;
}

const std::vector<std::string>& Reader::warnings() const {
  static const std::vector<std::string> none;
  return none;
}

bool Reader::keeps(std::string_view column) const {
  if (selection_.empty() || column == "x" || column == "y" || column == "z") return true;
  return std::find(selection_.begin(), selection_.end(), column) != selection_.end();
}

bool Writer::encode(const Frame&, std::int64_t, std::string&) const { return false; }

void Writer::put(std::string_view) { throw Error("this format lays out no frames apart from writing them"); }

std::unique_ptr<Writer> open_writer(const std::string& path, Format format) {
  switch (format) {
    case Format::LammpsDump: return make_lammps_dump_writer(path);
    case Format::ExtXyz: return make_extxyz_writer(path);
    case Format::H5md:
      if (ends_with(path, ".gz")) throw Error(path + ": H5MD compresses its own datasets; drop the .gz");
      return make_h5md_writer(path);
    case Format::Table: throw Error("tables are written by the analysis tools, not as a trajectory format");
    case Format::Vtk: return make_vtk_writer(path);
    case Format::MercuryData: throw Error("kin reads MercuryDPM .data files but does not write them");
  }
  throw Error("unknown output format");
}

}  // namespace kin::formats

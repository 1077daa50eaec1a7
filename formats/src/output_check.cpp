#include "kin/formats/output_check.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <pugixml.hpp>
#include <set>

#include "atomic_file.hpp"
#include "backends.hpp"
#include "kin/error.hpp"
#include "kin/formats/series.hpp"

namespace kin::formats {

namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The files a VTK collection (.pvd) or parallel file (.pvtp, .pvtu) names, recursively; a loop
// is left to the reader to refuse.
void add_vtk_references(const std::string& path, std::vector<std::string>& out, std::set<std::string>& seen) {
  std::error_code ec;
  const std::string key = fs::weakly_canonical(path, ec).string();
  if (!seen.insert(key).second) return;
  pugi::xml_document doc;
  if (!doc.load_file(path.c_str())) return;
  const auto root = doc.child("VTKFile");
  const fs::path dir = fs::path(path).parent_path();
  const auto add = [&](const char* name) {
    if (*name == '\0') return;
    const std::string file = (dir / name).string();
    const std::string ext = lower(fs::path(file).extension().string());
    if (ext == ".pvd" || ext == ".pvtp" || ext == ".pvtu") {
      out.push_back(file);
      add_vtk_references(file, out, seen);
    } else {
      for (const auto& f : files_read(file)) out.push_back(f);
    }
  };
  for (const auto& d : root.child("Collection").children("DataSet")) add(d.attribute("file").as_string(""));
  for (const char* grid : {"PPolyData", "PUnstructuredGrid"}) {
    for (const auto& p : root.child(grid).children("Piece")) add(p.attribute("Source").as_string(""));
  }
}

// What identifies a file: its device and inode, or, for a name not yet a file, its canonical path.
struct Identity {
  dev_t dev = 0;
  ino_t ino = 0;
  std::string name;  // when it does not exist
  bool operator==(const Identity&) const = default;
};

// What a path is: through the descriptor it names ("-", /dev/fd/N), else the file at it;
// nullopt when there is none.
std::optional<struct stat> status(const std::string& path) {
  struct stat st {};
  const int fd = own_descriptor(path);
  if ((fd >= 0 ? ::fstat(fd, &st) : ::stat(path.c_str(), &st)) != 0) return std::nullopt;
  return st;
}

Identity identity(const std::string& path) {
  if (const auto st = status(path)) return {st->st_dev, st->st_ino, {}};
  std::error_code ec;
  return {0, 0, fs::weakly_canonical(path, ec).string()};
}

bool exists(const std::string& path) { return status(path).has_value(); }

// Whether an output is a regular file (through its name or descriptor) or a name not yet a
// file: only such an output is replaced whole, and can destroy an input or another output (a
// pipe, a terminal or /dev/null is written through).
bool regular_or_new(const std::string& path) {
  const auto st = status(path);
  return st ? S_ISREG(st->st_mode) : own_descriptor(path) < 0;
}

// The files an output writes besides itself: a VTK file's box files; for a .pvd, its pieces
// are matched by name (matches_collection_piece), their number unknown until written.
std::vector<std::string> files_written(const std::string& output) {
  std::vector<std::string> out{output};
  const std::string ext = lower(fs::path(output).extension().string());
  if (ext == ".vtp" || ext == ".vtu") {
    const fs::path p(output);
    for (const char* box : {"_boundingBox.vtr", "_boundingBox.vtu"}) {
      out.push_back((p.parent_path() / (p.stem().string() + box)).string());
    }
  }
  return out;
}

// Whether `file` is a piece a .pvd output writes (<stem>_NNNNNN.vtp and its box file).
bool matches_collection_piece(const std::string& pvd, const std::string& file) {
  const fs::path out(pvd), in(file);
  if (identity(out.parent_path().empty() ? "." : out.parent_path().string()) !=
      identity(in.parent_path().empty() ? "." : in.parent_path().string())) {
    return false;
  }
  const std::string stem = out.stem().string() + "_", name = in.filename().string();
  if (name.compare(0, stem.size(), stem) != 0 || name.size() < stem.size() + 6) return false;
  for (std::size_t k = stem.size(); k < stem.size() + 6; ++k) {
    if (!std::isdigit(static_cast<unsigned char>(name[k]))) return false;
  }
  const std::string rest = name.substr(stem.size() + 6);
  return rest == ".vtp" || rest == "_boundingBox.vtr" || rest == "_boundingBox.vtu";
}

std::string shown(const Output& o) { return o.path == "-" ? "stdout" : o.path; }

// Whether `output` has the name of another file of an input's numbered series.
std::optional<std::string> series_member(const std::string& output, const std::vector<std::string>& inputs) {
  const auto box_stem = box_file_stem(output);
  const auto out = series_name(box_stem ? *box_stem : output);
  if (!out) return std::nullopt;
  for (const auto& input : inputs) {
    if (input == "-") continue;
    // A box file of a series member has the member's stem, not its extension.
    const auto in = series_name(box_stem ? fs::path(input).replace_extension().string() : input);
    if (in && in->before == out->before && in->after == out->after && in->number != out->number) return input;
  }
  return std::nullopt;
}

// A name without the compression suffix readers look through.
std::string uncompressed_name(const std::string& path) {
  for (const std::string_view suffix : {".gz", ".zst", ".zstd"}) {
    if (path.ends_with(suffix)) return path.substr(0, path.size() - suffix.size());
  }
  return path;
}

}  // namespace

void check_inputs_distinct(const std::vector<std::string>& inputs) {
  std::vector<Identity> ids;
  std::vector<std::optional<SeriesName>> names;
  for (const auto& input : inputs) {
    ids.push_back(exists(input) || input == "-" ? identity(input == "-" ? "/dev/stdin" : input) : Identity{});
    names.push_back(series_name(uncompressed_name(input)));
  }
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    for (std::size_t j = 0; j < k; ++j) {
      if (ids[k].name.empty() && ids[k] == ids[j] && ids[k].ino != 0) {
        throw UsageError(inputs[j] + " and " + inputs[k] + " are the same file: its frames would count twice");
      }
      if (names[k] && names[j] && names[k]->before == names[j]->before && names[k]->after == names[j]->after &&
          names[k]->number == names[j]->number) {
        throw UsageError(inputs[j] + " and " + inputs[k] + " are one snapshot of a series (step " +
                         std::to_string(names[k]->number) + "): its frames would count twice");
      }
    }
  }
}

std::vector<std::string> files_read(const std::string& input) {
  if (input == "-") return {"/dev/stdin"};
  std::vector<std::string> out{input};
  const std::string ext = lower(fs::path(input).extension().string());
  if (ext == ".pvd" || ext == ".pvtp" || ext == ".pvtu") {
    std::set<std::string> seen;
    add_vtk_references(input, out, seen);
  } else if (ext == ".vtp" || ext == ".vtu" || ext == ".vtk") {
    for (const auto& box : vtk_box_file_names(input)) {
      if (exists(box)) out.push_back(box);
    }
  }
  const auto name = fs::path(input).filename().string();
  if (name.find(".data") != std::string::npos) {
    const std::string restart = mercury_restart_path(input);
    if (exists(restart)) out.push_back(restart);
  }
  return out;
}

void check_outputs(const std::vector<Output>& outputs, const std::vector<std::string>& inputs, bool force) {
  struct Read {
    std::string input, file;  // the input named, a file reading it opens
    Identity id;
  };
  std::vector<Read> read;
  for (const auto& input : inputs) {
    for (const auto& f : files_read(input)) {
      if (exists(f)) read.push_back({input, f, identity(f)});
    }
  }
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const Output& o = outputs[k];
    if (o.path.empty()) continue;
    if (regular_or_new(o.path)) {
      for (const auto& written : files_written(o.path)) {
        if (!exists(written)) continue;
        const Identity id = identity(written);
        for (const auto& r : read) {
          if (r.id != id) continue;
          const std::string what = written == o.path ? "" : " (its file " + written + ")";
          throw UsageError(o.option + " " + shown(o) + what + " is " + (r.input == "-" ? "stdin" : r.input) +
                           ", an input: it would be destroyed before it is read (name another output)");
        }
      }
      if (lower(fs::path(o.path).extension().string()) == ".pvd") {
        for (const auto& r : read) {
          if (matches_collection_piece(o.path, r.file)) {
            throw UsageError(o.option + " " + o.path + " would write its pieces over the input " + r.file +
                             " (name another output)");
          }
        }
      }
    }
    for (std::size_t j = 0; j < k; ++j) {
      const Output& p = outputs[j];
      if (p.path.empty()) continue;
      // Two outputs on one of the tool's descriptors ("-", /dev/stdout, /dev/fd/1) follow each
      // other on it, whatever it is (a file, a pipe, a terminal): no reader tells them apart.
      if (const int fd = own_descriptor(p.path); fd >= 0 && fd == own_descriptor(o.path)) {
        throw UsageError(p.option + " " + p.path + " and " + o.option + " " + o.path + " are both " +
                         (fd == 1 ? std::string("stdout") : "descriptor " + std::to_string(fd)) +
                         ": two outputs would be mixed on it (name a file for one)");
      }
      // Only files that are replaced whole destroy each other: two outputs to /dev/null, or to
      // one pipe, are written through.
      if (!regular_or_new(p.path) || !regular_or_new(o.path)) continue;
      if (identity(p.path) == identity(o.path)) {
        throw UsageError(p.option + " and " + o.option + " are the same file (" + shown(o) +
                         "): one output would destroy the other");
      }
    }
    if (!force && o.path != "-" && own_descriptor(o.path) < 0 && exists(o.path)) {
      if (const auto member = series_member(o.path, inputs)) {
        throw UsageError(o.path + " looks like the next file of the inputs' series (" + *member +
                         ", ...): did you forget the output? (--force writes over it)");
      }
    }
  }
}

}  // namespace kin::formats

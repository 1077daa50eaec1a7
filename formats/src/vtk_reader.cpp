// VTK XML particle files, as ParaView and other codes' writers make them: PolyData (.vtp) and
// UnstructuredGrid (.vtu) point sets, their parallel pieces (.pvtp, .pvtu), a .pvd collection of
// time steps. Points are the positions; point-data arrays become columns, the names of other
// codes mapped to kin's (LIGGGHTS and LAMMPS dump vtk: v omega f radius id type; MercuryDPM:
// Velocity Radius Id; YADE: radii linVelVec angVelVec; MFiX: Diameter Velocity). The box comes
// from the file beside it that LIGGGHTS and LAMMPS write (vtk_box_file_names: a rectilinear grid,
// or the triclinic box's hexahedron), which holds extents only: its axes are periodic as kin's
// own files say (a "pbc" field), else none (a note says so; --periodic or --box-from give the
// run's). YADE's cell file (pericell recorder) is a box periodic along every axis, its tilt
// brought within Lx/2. Without any, the box is a non-periodic box around the points.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <pugixml.hpp>

#include "backends.hpp"
#include "box_codec.hpp"
#include "kin/error.hpp"
#include "kin/formats/box_override.hpp"
#include "kin/formats/series.hpp"
#include "kin/number_format.hpp"
#include "line_reader.hpp"
#include "vtk_data.hpp"

namespace kin::formats {

namespace {

namespace fs = std::filesystem;

// What YADE's VTKRecorder names its periodic cell file (<fileName>pericell.<iteration>.vtu).
constexpr std::string_view kYadeCell = "pericell.";

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// kin's column(s) for a point-data array of other codes.
struct Mapping {
  std::vector<std::string> columns;  // one per component
  bool half = false;                 // a diameter: halved into radius
  bool integer = false;              // ids and types
};

Mapping map_array(const std::string& name, int components) {
  const std::string n = lower(name);
  auto vector = [&](const std::string& prefix) {
    Mapping m;
    for (int k = 0; k < components; ++k) m.columns.push_back(prefix + "xyz"[k]);
    return m;
  };
  if (components == 3) {
    for (const char* v : {"v", "vel", "velo", "velocity", "velocities", "linvelvec", "linvel"}) {
      if (n == v) return vector("v");
    }
    for (const char* v : {"omega", "angularvelocity", "angvelvec", "angvel", "angular_velocity"}) {
      if (n == v) return vector("omega");
    }
    for (const char* v : {"f", "force", "forces"}) {
      if (n == v) return vector("f");
    }
    for (const char* v : {"dv", "tq", "torque", "angmom"}) {
      if (n == v) return vector(n);
    }
  }
  if (components == 1) {
    if (n == "radius" || n == "radii") return {{"radius"}};
    if (n == "diameter" || n == "diam") return {{"radius"}, true};
    if (n == "id" || n == "ids" || n == "particleid") return {{"id"}, false, true};
    if (n == "type" || n == "species" || n == "particletype") return {{"type"}, false, true};
    if (n == "mass") return {{"mass"}};
    return {{name}};
  }
  Mapping m;
  if (components <= 3) return vector(name);
  for (int k = 0; k < components; ++k) m.columns.push_back(name + "[" + std::to_string(k + 1) + "]");
  return m;
}

// The step a series file's name carries: its last run of digits.
std::optional<std::int64_t> step_of_name(const std::string& path) {
  const std::string stem = fs::path(path).stem().string();
  std::size_t end = stem.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
  std::size_t start = end;
  while (start > 0 && std::isdigit(static_cast<unsigned char>(stem[start - 1]))) --start;
  if (start == end || end - start > 18) return std::nullopt;
  return parse_int(std::string_view(stem).substr(start, end - start));
}

std::string read_file(const std::string& path, const std::string& referrer) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(referrer + ": " + path + " is a directory, not a VTK file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw FileError(referrer + ": cannot open " + path + ": " + std::strerror(errno));
  const auto size = in.tellg();
  std::string bytes;
  if (size > 0) {  // one read of the whole file (a stream iterator costs more than the inflation)
    bytes.resize(static_cast<std::size_t>(size));
    in.seekg(0);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!in) throw FileError(referrer + ": cannot read " + path + ": " + std::strerror(errno));
    return bytes;
  }
  in.seekg(0);  // a pipe or a special file: no size to ask
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A parsed VTK XML file: the document (XML part) and its appended data (a view of the file's
// bytes, which the document keeps).
struct Document {
  pugi::xml_document xml;
  std::string bytes;
  std::string_view appended;  // after the '_' of <AppendedData>
  bool appended_base64 = false;
  vtk::Layout layout;
  pugi::xml_node root;
};

void parse(std::string bytes, const std::string& where, Document& doc) {
  doc.bytes = std::move(bytes);
  const std::string_view all = doc.bytes;
  std::string head_text;
  std::string_view text = all;
  const auto tag = all.find("<AppendedData");
  if (tag != std::string::npos) {
    const auto close = all.find('>', tag);
    const auto underscore = close == std::string::npos ? close : all.find('_', close);
    if (underscore == std::string::npos) throw Error(where + ": AppendedData has no '_' before its data");
    const auto head = all.substr(tag, close + 1 - tag);
    doc.appended_base64 = head.find("encoding=\"base64\"") != std::string::npos;
    doc.appended = all.substr(underscore + 1);
    if (doc.appended_base64) doc.appended = doc.appended.substr(0, doc.appended.find('<'));
    head_text = std::string(all.substr(0, close + 1)) + "</AppendedData></VTKFile>";
    text = head_text;
  }
  const auto result = doc.xml.load_buffer(text.data(), text.size());
  if (!result) {
    throw Error(where + ": not well-formed XML at byte " + std::to_string(result.offset) + ": " + result.description());
  }
  doc.root = doc.xml.child("VTKFile");
  if (!doc.root) throw Error(where + ": no VTKFile element");
  const std::string order = doc.root.attribute("byte_order").as_string("LittleEndian");
  doc.layout.little_endian = order != "BigEndian";
  const std::string header = doc.root.attribute("header_type").as_string("UInt32");
  if (header != "UInt32" && header != "UInt64")
    throw Error(where + ": header_type '" + printable(header) + "' is not UInt32 or UInt64");
  doc.layout.header_bytes = header == "UInt64" ? 8 : 4;
  const std::string compressor = doc.root.attribute("compressor").as_string("");
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor") {
    throw Error(where + ": compressor '" + printable(compressor) + "' is not zlib (vtkZLibDataCompressor)");
  }
  doc.layout.zlib = !compressor.empty();
}

vtk::ArrayInfo info_of(const pugi::xml_node& a) {
  vtk::ArrayInfo info;
  info.name = a.attribute("Name").as_string("");
  info.type = a.attribute("type").as_string("");
  info.components = a.attribute("NumberOfComponents").as_int(1);
  info.format = a.attribute("format").as_string("ascii");
  info.offset = static_cast<std::size_t>(a.attribute("offset").as_ullong(0));
  return info;
}

// Where the appended array after this one starts: its block's end.
std::size_t next_offset(const Document& doc, std::size_t offset) {
  std::size_t next = doc.appended.size();
  for (const auto& n : doc.root.select_nodes("//DataArray[@format='appended']")) {
    const auto o = static_cast<std::size_t>(n.node().attribute("offset").as_ullong(0));
    if (o > offset) next = std::min(next, o);
  }
  return next;
}

vtk::Values decode(const Document& doc, const pugi::xml_node& a, std::size_t count, const std::string& where) {
  const auto info = info_of(a);
  return vtk::decode(info, doc.layout, a.child_value(), doc.appended, doc.appended_base64,
                     info.format == "appended" ? next_offset(doc, info.offset) : 0, count, where);
}

class VtkReader : public Reader {
 public:
  VtkReader(std::string bytes, std::string name) : Reader(name), path_(std::move(name)) {
    auto parsed = std::make_unique<Document>();
    parse(std::move(bytes), path_, *parsed);
    const Document& doc = *parsed;
    const std::string type = doc.root.attribute("type").as_string("");
    if (type == "Collection") {
      const fs::path dir = fs::path(path_).parent_path();
      for (const auto& d : doc.root.child("Collection").children("DataSet")) {
        const std::string file = d.attribute("file").as_string("");
        if (file.empty()) throw Error(path_ + ": a DataSet names no file");
        const auto t = d.attribute("timestep");
        series_.push_back({t ? t.as_double() : std::nan(""), (dir / file).string()});
      }
      std::stable_sort(series_.begin(), series_.end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
      if (series_.empty()) throw Error(path_ + ": the collection holds no DataSet");
    } else {
      first_ = std::move(parsed);
      series_.push_back({std::nan(""), path_});
    }
  }

  Format format() const override { return Format::Vtk; }

  bool read_next(Frame& frame) override {
    if (index_ >= series_.size()) return false;
    const Entry& e = series_[index_];
    const auto doc = index_ == 0 && first_ ? std::move(first_) : load(e.path, path_);
    z_components_.clear();
    reading_.clear();  // what an error left
    file_has_ids_ = false;
    read_dataset(*doc, e.path, frame);
    // What kin writes as field data (others' writers too: TimeValue is VTK's own name).
    const auto time = frame.meta.number("TimeValue"), step = frame.meta.number("step");
    const auto dim = frame.meta.number("dimension"), rate = frame.meta.number("shear_rate");
    pbc_ = periodic_flags(frame.meta.find("pbc"), e.path);
    for (const char* key : {"TimeValue", "step", "dimension", "shear_rate", "pbc"}) frame.meta.erase(key);
    frame.time = !std::isnan(e.time) ? e.time : time.value_or(std::nan(""));
    if (step) {
      frame.step = static_cast<std::int64_t>(*step);
    } else if (const auto named = step_of_name(e.path)) {
      frame.step = *named;
    } else {
      mark_stepless();
    }
    said_dim_ = dim ? static_cast<int>(*dim) : 0;
    finish(frame, e.path);
    if (rate) frame.box.set_shear(*rate);
    ++index_;
    return true;
  }

  bool skip_next() override {
    if (index_ >= series_.size()) return false;
    first_.reset();
    ++index_;
    return true;
  }

 private:
  struct Entry {
    double time;
    std::string path;
  };

  static std::unique_ptr<Document> load(const std::string& path, const std::string& referrer) {
    auto doc = std::make_unique<Document>();
    parse(read_file(path, referrer), path, *doc);
    return doc;
  }

  // One data set (serial or parallel) into frame.
  void read_dataset(const Document& doc, const std::string& path, Frame& frame) {
    const std::string type = doc.root.attribute("type").as_string("");
    frame.clear();
    if (type == "PPolyData" || type == "PUnstructuredGrid") {
      const auto grid = doc.root.child(type.c_str());
      const fs::path dir = fs::path(path).parent_path();
      // A piece that names a parallel file being read (itself, or one that names it) would
      // recurse until the stack overflows.
      std::error_code ec;
      reading_.push_back(fs::weakly_canonical(path, ec).string());
      Frame piece;
      bool first = true;
      for (const auto& p : grid.children("Piece")) {
        const std::string source = p.attribute("Source").as_string("");
        if (source.empty()) throw Error(path + ": a Piece names no Source");
        const std::string piece_path = (dir / source).string();
        if (std::find(reading_.begin(), reading_.end(), fs::weakly_canonical(piece_path, ec).string()) !=
            reading_.end()) {
          throw Error(path + ": its piece " + printable(source) +
                      " leads back to a file being read (a loop of pieces)");
        }
        read_dataset(*load(piece_path, path), piece_path, piece);
        append(frame, piece, first, path, piece_path);
        first = false;
      }
      reading_.pop_back();
      if (first) throw Error(path + ": no pieces");
      return;
    }
    if (type == "Collection") {
      throw Error(path + ": a .pvd collection named by another file (" + path_ +
                  "): kin reads collections of data files, not collections of collections");
    }
    if (type != "PolyData" && type != "UnstructuredGrid") {
      throw Error(path + ": a VTK file of type '" + printable(type) +
                  "': kin reads particles from PolyData and "
                  "UnstructuredGrid (.vtp, .vtu), their parallel pieces and .pvd collections");
    }
    bool first = true;
    Frame piece;
    for (const auto& p : doc.root.child(type.c_str()).children("Piece")) {
      read_piece(doc, p, path, piece);
      append(frame, piece, first, path, path);
      first = false;
    }
    if (first) throw Error(path + ": no Piece");
  }

  void read_piece(const Document& doc, const pugi::xml_node& piece, const std::string& path, Frame& frame) {
    frame.clear();
    const auto n_attr = piece.attribute("NumberOfPoints");
    if (!n_attr) throw Error(path + ": a Piece without NumberOfPoints");
    const long long n = n_attr.as_llong(-1);
    if (n < 0 || n > (1LL << 33))
      throw Error(path + ": NumberOfPoints '" + printable(n_attr.value()) + "' is not a count");
    const auto count = static_cast<std::size_t>(n);
    refuse_box_file(doc, piece, count, path);
    const auto points = piece.child("Points").child("DataArray");
    if (!points) throw Error(path + ": a Piece without Points");
    if (info_of(points).components != 3) throw Error(path + ": Points must have 3 components");
    // The points first: their data says whether NumberOfPoints is true before a frame of that
    // many is allocated.
    const auto xyz = decode(doc, points, 3 * count, path);
    frame.resize(count);
    if (xyz.integer) throw Error(path + ": Points are integers");
    float32_positions_ = float32_positions_ || xyz.float32;
    auto x = frame.add_real("x"), y = frame.add_real("y"), z = frame.add_real("z");
    for (std::size_t i = 0; i < count; ++i) {
      x[i] = xyz.reals[3 * i];
      y[i] = xyz.reals[3 * i + 1];
      z[i] = xyz.reals[3 * i + 2];
    }
    for (const auto& a : piece.child("PointData").children("DataArray")) {
      const auto info = info_of(a);
      if (info.components < 1 || info.components > 64)
        throw Error(path + ": DataArray '" + printable(info.name) + "' has a bad NumberOfComponents");
      if (info.type == "String") continue;  // text arrays are not read (their layout is ascii only)
      const Mapping m = map_array(info.name, info.components);
      // Whether the file has ids, even when they are not read (a tool's column selection).
      file_has_ids_ = file_has_ids_ || std::find(m.columns.begin(), m.columns.end(), "id") != m.columns.end();
      if (std::none_of(m.columns.begin(), m.columns.end(), [&](const std::string& c) { return keeps(c); })) continue;
      for (const auto& c : m.columns) {
        if (frame.has(c)) throw Error(path + ": two arrays give column '" + c + "' ('" + printable(info.name) + "')");
      }
      const auto values = decode(doc, a, count * static_cast<std::size_t>(info.components), path);
      const auto k = static_cast<std::size_t>(info.components);
      if (info.components == 3) z_components_.push_back(m.columns[2]);
      // Ids written as floating point (YADE's VTKRecorder writes Float64 ids) are integers when
      // every one is a whole number that a double holds exactly.
      const bool whole_ids = !values.integer && m.columns.size() == 1 && m.columns[0] == "id" &&
                             std::all_of(values.reals.begin(), values.reals.end(), [](double v) {
                               return std::nearbyint(v) == v && std::fabs(v) <= 9007199254740992.0;
                             });
      if (whole_ids) {
        auto col = frame.add_integer("id");
        for (std::size_t i = 0; i < count; ++i) col[i] = static_cast<std::int64_t>(values.reals[i]);
        continue;
      }
      for (std::size_t c = 0; c < m.columns.size(); ++c) {
        if (values.integer && (m.integer || !m.half)) {
          auto col = frame.add_integer(m.columns[c]);
          for (std::size_t i = 0; i < count; ++i) col[i] = values.integers[i * k + c];
        } else {
          auto col = frame.add_real(m.columns[c]);
          for (std::size_t i = 0; i < count; ++i) {
            const double v = values.integer ? static_cast<double>(values.integers[i * k + c]) : values.reals[i * k + c];
            col[i] = m.half ? v * 0.5 : v;
          }
        }
      }
    }
    // FieldData of one value each: frame metadata (kin writes the frames' metadata there).
    for (const auto& a : doc.root.first_child().child("FieldData").children("DataArray")) {
      const auto info = info_of(a);
      if (info.components != 1 || a.attribute("NumberOfTuples").as_int(1) != 1) continue;
      if (info.type == "String") {
        if (info.format != "ascii") continue;  // (VTK writes text in ascii)
        std::string text;
        for (const auto token : split_fields(a.child_value())) {
          const auto code = parse_int(token);
          if (!code || *code < 0 || *code > 255)
            throw Error(path + ": String array '" + printable(info.name) + "' is not character codes");
          if (*code == 0) break;
          text += static_cast<char>(*code);
        }
        frame.meta.set(info.name, text);
        continue;
      }
      const auto v = decode(doc, a, 1, path);
      frame.meta.set(info.name, v.integer ? static_cast<double>(v.integers[0]) : v.reals[0]);
    }
  }

  // A piece of one hexahedron (or voxel) on 8 points is a box, as LIGGGHTS and kin write one
  // beside each data file (<name>_boundingBox.vtu): not 8 particles.
  static void refuse_box_file(const Document& doc, const pugi::xml_node& piece, std::size_t count,
                              const std::string& path) {
    if (count != 8 || piece.attribute("NumberOfCells").as_llong(-1) != 1) return;
    for (const auto& a : piece.child("Cells").children("DataArray")) {
      if (std::string_view(a.attribute("Name").as_string("")) != "types") continue;
      const auto t = decode(doc, a, 1, path);
      const std::int64_t type = t.integer ? t.integers[0] : static_cast<std::int64_t>(t.reals[0]);
      if (type == 11 || type == 12) {
        throw Error(path +
                    ": one hexahedron on 8 points: a box file (as LIGGGHTS writes <name>_boundingBox.vtu), "
                    "not particles; read the data file beside it");
      }
    }
  }

  // Adds a piece's particles to the frame (the first piece becomes the frame).
  static void append(Frame& frame, Frame& piece, bool first, const std::string& path, const std::string& piece_path) {
    if (first) {
      std::swap(frame, piece);
      return;
    }
    if (piece.columns().size() != frame.columns().size())
      throw Error(path + ": " + piece_path + " has other arrays than the first piece");
    const std::size_t n0 = frame.size(), n1 = piece.size();
    std::vector<Column> merged;
    for (const auto& c : frame.columns()) {
      if (!piece.has(c.name) || piece.column(c.name).type() != c.type()) {
        throw Error(path + ": " + piece_path + " has other arrays than the first piece (no '" + c.name + "')");
      }
    }
    Frame out;
    out.meta = frame.meta;
    out.resize(n0 + n1);
    for (const auto& c : frame.columns()) {
      Column& target = out.add(c.name, c.type());
      std::visit(
          [&](auto& dst) {
            using V = std::decay_t<decltype(dst)>;
            const auto& a = std::get<V>(c.data);
            const auto& b = std::get<V>(piece.column(c.name).data);
            std::copy(a.begin(), a.end(), dst.begin());
            std::copy(b.begin(), b.end(), dst.begin() + static_cast<std::ptrdiff_t>(n0));
          },
          target.data);
    }
    frame = std::move(out);
  }

  // The box, ids, dimension and checks, once a frame's particles are read.
  void finish(Frame& frame, const std::string& path) {
    const std::size_t n = frame.size();
    for (const char* axis : {"x", "y", "z"}) {
      const auto v = frame.real(axis);
      const auto bad = std::find_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); });
      if (bad != v.end()) {
        throw Error(path + ": point " + std::to_string(bad - v.begin()) + " has " + axis + " = " + format_number(*bad) +
                    ": positions must be finite numbers");
      }
    }
    std::string box_path;
    const auto box = bounding_box_file(path, box_path);
    // A series whose files have box files for some steps only would mix the run's box with
    // boxes around the points: refused.
    const bool boxed = box.has_value();
    if (index_ > 0 && boxed != series_boxed_) {
      throw Error(path + (boxed ? ": has a box file (" + box_path + "), the series' first file has none"
                                : ": no box file beside it (" + vtk_box_file_names(path).front() +
                                      " ...), the series' first file has one (" + first_box_path_ + ")"));
    }
    if (index_ == 0) series_boxed_ = boxed, first_box_path_ = box_path;
    if (box) {
      frame.box = *box;
      if (yade_cell_) {
        take_yade_cell(frame, path);
      } else if (pbc_) {
        frame.box.periodic = *pbc_;
      } else {
        note(std::string("the box from its box file (") + fs::path(box_path).filename().string() +
             ", as LIGGGHTS writes it), which holds extents only: " + std::string(kBoxExtentsOnlyNote) +
             " (--periodic x,y or --box-from the run's text dump give the run's)");
      }
    } else {
      box_around_points(frame);
      note(std::string("no box (no box file beside the data: ") +
           fs::path(vtk_box_file_names(path).front()).filename().string() + " ...): " + kBoxAroundPoints);
    }
    if (!frame.has("id")) {
      auto id = frame.add_integer("id");
      for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i + 1);
      frame.meta.set("ids", "order");  // (kin::ids_in_file_order: followed only while the count stays)
      if (!file_has_ids_) note("no ids in the file: ids are the points' order in it, from 1");
    }
    if (float32_positions_) {
      if (warnings_.empty()) {
        warnings_.push_back(
            "positions are Float32 (7 digits): nonaffine analysis over small strain increments needs Float64");
      }
    }
    decide_dimension(frame, path);
  }

  // 2D when the first frame's z and vz are all 0 (unless the user says); a later frame that
  // leaves the plane is an error, as for a LAMMPS dump.
  void decide_dimension(Frame& frame, const std::string& path) {
    const auto z = frame.real("z");
    const auto vz = frame.has("vz") ? frame.real("vz") : std::span<const double>();
    std::optional<std::size_t> off;
    for (std::size_t i = 0; i < z.size() && !off; ++i) {
      if (z[i] != 0.0 || (!vz.empty() && vz[i] != 0.0)) off = i;
    }
    if (dimension() != 0 && said_dim_ != 0 && dimension() != said_dim_) {
      throw Error(path + ": the file says dimension " + std::to_string(said_dim_) + ", but --dim " +
                  std::to_string(dimension()) + " was given");
    }
    if (said_dim_ == 2 && off)
      throw Error(path + ": the file says dimension 2, but point " + std::to_string(*off) + " has z or vz not 0");
    if (dimension() == 2 && off)
      throw Error(path + ": --dim 2, but point " + std::to_string(*off) + " has z or vz not 0");
    if (dimension() == 0 && decided_ == 0 && frame.size() > 0) decided_ = off ? 3 : 2;
    if (dimension() == 0 && decided_ == 2 && off) {
      throw Error(path + ": point " + std::to_string(*off) +
                  " has z or vz not 0, but the first frame was 2D (every z and vz 0): if the run is 3D, say so with "
                  "--dim 3");
    }
    const int dim = dimension() != 0 ? dimension() : said_dim_ != 0 ? said_dim_ : decided_ != 0 ? decided_ : 3;
    frame.dim = dim;
    if (dim == 2) {
      frame.remove("z");
      // A vector's third component is no data in 2D (kin writes vectors with three).
      for (const auto& c : z_components_) {
        if (frame.has(c)) frame.remove(c);
      }
      normalise_2d(frame.box);
    }
  }

  // The box file beside a data file, under any name vtk_box_file_names gives (`found` gets its
  // path): a rectilinear grid of the box's bounds (.vtr, .pvtr) or the hexahedron of a
  // triclinic box's corners (.vtu, .pvtu; YADE's cell in YADE's corner order).
  std::optional<Box> bounding_box_file(const std::string& path, std::string& found) {
    yade_cell_ = false;
    for (const auto& name : vtk_box_file_names(path)) {
      const fs::path candidate(name);
      const std::string ext = candidate.extension().string();
      std::error_code ec;
      if (!fs::exists(candidate, ec)) continue;
      const std::string where = candidate.string();
      found = where;
      if (ext == ".vtk") throw Error(where + ": a legacy VTK box file: kin reads the XML ones (.vtr, .vtu)");
      Document doc;
      parse(read_file(where, path), where, doc);
      Box b;
      if (ext.back() == 'r') {  // .vtr, .pvtr: a rectilinear grid
        const auto piece = doc.root.child("RectilinearGrid").child("Piece");
        const auto coords = piece.child("Coordinates");
        int a = 0;
        for (const auto& c : coords.children("DataArray")) {
          if (a == 3) break;
          const auto v = decode(doc, c, 2, where);
          const double lo = v.integer ? static_cast<double>(v.integers[0]) : v.reals[0];
          const double hi = v.integer ? static_cast<double>(v.integers[1]) : v.reals[1];
          if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) throw Error(where + ": the box has a bad extent");
          b.lo[a] = lo;
          b.lengths[a] = edge_length(lo, hi);
          ++a;
        }
        if (a != 3) throw Error(where + ": a rectilinear box needs x, y and z coordinates");
      } else {
        const auto points = doc.root.child("UnstructuredGrid").child("Piece").child("Points").child("DataArray");
        const auto v = decode(doc, points, 24, where);
        if (v.integer) throw Error(where + ": box corners are integers");
        // YADE's pericell recorder writes the periodic cell, hSize times the unit cube's corners in
        // its own order (VTKRecorder.cpp: 0 (0,0,1), 4 the origin, 5 (0,1,0), 7 (1,0,0)).
        yade_cell_ = candidate.filename().string().find(kYadeCell) != std::string::npos;
        if (v.float32) {
          const std::string text = std::string("the box file's corners are Float32 (7 digits)") +
                                   (yade_cell_ ? ", as YADE writes its cell: the edges and tilt to 7 digits"
                                               : ", as LIGGGHTS writes a triclinic box: --box-from the run's text "
                                                 "dump gives the box exactly");
          if (std::find(warnings_.begin(), warnings_.end(), text) == warnings_.end()) warnings_.push_back(text);
        }
        const auto& c = v.reals;
        auto corner = [&](int k) { return Vec3{c[3 * k], c[3 * k + 1], c[3 * k + 2]}; };
        // LAMMPS's and LIGGGHTS's order: 0 lo, 1 lo + a, 3 lo + b, 4 lo + c.
        const int o = yade_cell_ ? 4 : 0, ka = yade_cell_ ? 7 : 1, kb = yade_cell_ ? 5 : 3, kc = yade_cell_ ? 0 : 4;
        const Vec3 lo = corner(o);
        auto edge = [&](int k) {
          const Vec3 p = corner(k);
          return Vec3{p[0] - lo[0], p[1] - lo[1], p[2] - lo[2]};
        };
        const Vec3 ea = edge(ka), eb = edge(kb), e_c = edge(kc);
        if (ea[1] != 0.0 || ea[2] != 0.0 || eb[2] != 0.0 || !(ea[0] > 0.0 && eb[1] > 0.0 && e_c[2] > 0.0)) {
          throw Error(where + ": the box is not in LAMMPS's form (a along x, b in the xy plane)");
        }
        b.lo = lo;
        b.lengths = {ea[0], eb[1], e_c[2]};
        b.xy = eb[0];
        b.xz = e_c[0];
        b.yz = e_c[1];
      }
      // A YADE cell is periodic along every axis (the recorder writes one only then); the others'
      // box files hold no boundary flags.
      b.periodic = {yade_cell_, yade_cell_, yade_cell_};
      return b;
    }
    return std::nullopt;
  }

  // YADE shears its cell continuously (the tilt grows past Lx); a tilt and the same tilt less
  // Lx make one lattice, so the cell becomes kin's Lees-Edwards box with the offset in
  // [-Lx/2, Lx/2] (std::remainder: exact) and the positions, wrapped by YADE into its cell, are
  // wrapped into that box (x moves by whole Lx; y and the velocities are unchanged).
  void take_yade_cell(Frame& frame, const std::string& path) {
    note(
        "the box from YADE's periodic cell (pericell recorder): periodic along every axis; linVelVec is "
        "each grain's whole velocity moved to its wrapped image (VTKRecorder: vel - velGrad pos + velGrad "
        "wrapped(pos))");
    Box& b = frame.box;
    // Only an xy tilt is brought back: one in xz or yz past half its edge would need the same
    // for c, which no analysis of kin's shear geometry uses; refused rather than imaged wrong.
    if (std::fabs(b.xz) > 0.5 * b.length(0) || std::fabs(b.yz) > 0.5 * b.length(1)) {
      throw Error(path + ": YADE's cell tilts in xz or yz past half an edge (xz = " + readable(b.xz) +
                  ", yz = " + readable(b.yz) + "): kin brings back only a tilt in xy");
    }
    const double lx = b.length(0);
    if (std::fabs(b.xy) <= 0.5 * lx) return;
    const double tilt = b.xy;
    b.xy = std::remainder(tilt, lx);
    note(
        "YADE's cell tilts past Lx/2: taken as the Lees-Edwards offset in [-Lx/2, Lx/2] (the tilt less whole "
        "Lx, the same lattice), the positions wrapped into it");
    auto x = frame.real("x"), y = frame.real("y"), z = frame.real("z");
    for (std::size_t i = 0; i < frame.size(); ++i) {
      Vec3 r{x[i], y[i], z[i]};
      b.wrap(r);
      x[i] = r[0], y[i] = r[1], z[i] = r[2];
    }
  }

  // kin's "pbc" field ("T T F", as extended XYZ's pbc): the box file's periodic axes.
  static std::optional<std::array<bool, 3>> periodic_flags(const std::string* text, const std::string& path) {
    if (!text) return std::nullopt;
    const auto flags = split_fields(*text);
    std::array<bool, 3> periodic{};
    if (flags.size() != 3) throw Error(path + ": field pbc='" + printable(*text) + "' is not three T or F");
    for (std::size_t a = 0; a < 3; ++a) {
      if (flags[a] != "T" && flags[a] != "F")
        throw Error(path + ": field pbc='" + printable(*text) + "' is not three T or F");
      periodic[a] = flags[a] == "T";
    }
    return periodic;
  }

  void note(const std::string& text) {
    if (std::find(notes_.begin(), notes_.end(), text) == notes_.end()) notes_.push_back(text);
  }

 public:
  const std::vector<std::string>& notes() const override { return notes_; }
  const std::vector<std::string>& warnings() const override { return warnings_; }

 private:
  std::string path_;
  std::unique_ptr<Document> first_;  // the sniffed file, parsed, until read
  std::vector<Entry> series_;
  std::size_t index_ = 0;
  int decided_ = 0, said_dim_ = 0;
  bool float32_positions_ = false;
  std::vector<std::string> z_components_;   // the columns of vectors' z components
  std::vector<std::string> reading_;        // the parallel files being read, outermost first
  bool file_has_ids_ = false;               // the frame's data had an id array (read or not)
  std::optional<std::array<bool, 3>> pbc_;  // the periodic axes kin's file says, if any
  bool yade_cell_ = false;                  // the box file was YADE's pericell recorder's
  bool series_boxed_ = false;               // whether the series' first file had a box file
  std::string first_box_path_;
  std::vector<std::string> notes_, warnings_;
};

}  // namespace

std::unique_ptr<Reader> make_vtk_reader(std::string bytes, const std::string& name) {
  return std::make_unique<VtkReader>(std::move(bytes), name);
}

}  // namespace kin::formats

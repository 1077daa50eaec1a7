// VTK XML particle files for ParaView: each frame as PolyData (.vtp, vertices) or an
// UnstructuredGrid (.vtu, vertex cells); every column as point data (vectors x, y, z as one
// three-component array named by their prefix: v, omega, f, dv, ...; Float64 and Int64 in
// base64 binary, so every bit comes back), numeric metadata, the time, the step and the box's
// periodic axes (pbc="T T F") as field data, and the box in <stem>_boundingBox.vtr / .vtu beside it as LAMMPS writes it
// (so kin and LIGGGHTS users get the box back). A .pvd collection names one file per frame beside it
// (<stem>_<index>.vtp). Text columns are not written.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "backends.hpp"
#include "box_codec.hpp"
#include "byte_sink.hpp"
#include "kin/error.hpp"
#include "kin/formats/vtk_image.hpp"
#include "kin/number_format.hpp"
#include "output_stage_hold.hpp"
#include "vector_names.hpp"
#include "vtk_data.hpp"

namespace kin::formats {

namespace {

namespace fs = std::filesystem;

std::string xml_escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void append_array(std::string& out, const std::string& name, const char* type, int components, const void* data,
                  std::size_t bytes, const char* indent) {
  out += indent;
  out += "<DataArray type=\"";
  out += type;
  out += "\" Name=\"" + xml_escape(name) + "\"";
  if (components != 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
  out += " format=\"binary\">";
  out += vtk::encode_block(data, bytes);
  out += "</DataArray>\n";
}

const char* kHeader = "<?xml version=\"1.0\"?>\n";

std::string file_open(const char* type) {
  return std::string(kHeader) + "<VTKFile type=\"" + type +
         "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
}

void write_whole(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  FdSink sink(file, path);
  sink.write(text);
  sink.finish();
  file.commit();
}

// The box as LAMMPS's dump vtk writes it: a rectilinear grid of the bounds (orthogonal) or the
// triclinic box's hexahedron (corners in VTK's order).
std::pair<std::string, std::string> box_file(const Box& b) {
  if (!b.triclinic()) {
    std::string out = file_open("RectilinearGrid");
    out += "  <RectilinearGrid WholeExtent=\"0 1 0 1 0 1\">\n    <Piece Extent=\"0 1 0 1 0 1\">\n      <Coordinates>\n";
    for (int a = 0; a < 3; ++a) {
      const double v[2] = {b.lo[a], b.hi(a)};
      append_array(out, std::string(1, "xyz"[a]), "Float64", 1, v, sizeof v, "        ");
    }
    out += "      </Coordinates>\n    </Piece>\n  </RectilinearGrid>\n</VTKFile>\n";
    return {".vtr", out};
  }
  const auto e = b.edges();
  std::vector<double> corners;
  for (const int k : {0, 1, 3, 2, 4, 5, 7, 6}) {  // LAMMPS's corner k = lo + (k&1) a + (k>>1&1) b + (k>>2&1) c
    for (int axis = 0; axis < 3; ++axis) {
      const double edge = (k & 1) * e[0][axis] + (k >> 1 & 1) * e[1][axis] + (k >> 2 & 1) * e[2][axis];
      // Corners lo + a, lo + b and lo + c give the edges back as their difference with lo: stored
      // so that the difference is the edge exactly.
      const double lo = b.lo[axis];
      corners.push_back(k == 1 || k == 2 || k == 4 ? encode_exactly(lo + edge, edge, [lo](double v) { return v - lo; })
                                                   : lo + edge);
    }
  }
  std::string out = file_open("UnstructuredGrid");
  out += "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n      <Points>\n";
  append_array(out, "Points", "Float64", 3, corners.data(), corners.size() * sizeof(double), "        ");
  out += "      </Points>\n      <Cells>\n";
  const std::int64_t connectivity[8] = {0, 1, 2, 3, 4, 5, 6, 7}, offsets[1] = {8};
  const std::uint8_t types[1] = {12};  // VTK_HEXAHEDRON
  append_array(out, "connectivity", "Int64", 1, connectivity, sizeof connectivity, "        ");
  append_array(out, "offsets", "Int64", 1, offsets, sizeof offsets, "        ");
  append_array(out, "types", "UInt8", 1, types, sizeof types, "        ");
  out += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return {".vtu", out};
}

// One frame's data file.
std::string data_file(const Frame& f, bool polydata) {
  const std::size_t n = f.size();
  const char* type = polydata ? "PolyData" : "UnstructuredGrid";
  std::string out = file_open(type);
  out += std::string("  <") + type + ">\n    <FieldData>\n";
  auto field = [&](const std::string& name, double v) {
    out += "      <DataArray type=\"Float64\" Name=\"" + xml_escape(name) + "\" NumberOfTuples=\"1\" format=\"ascii\">";
    append_number(out, v);
    out += "</DataArray>\n";
  };
  if (!std::isnan(f.time)) field("TimeValue", f.time);
  field("step", static_cast<double>(f.step));
  field("dimension", f.dim);
  if (f.box.sheared) field("shear_rate", f.box.shear_rate);
  // Text: VTK's String array, ascii, each character's code then a 0.
  auto text = [&](const std::string& name, const std::string& value) {
    out += "      <DataArray type=\"String\" Name=\"" + xml_escape(name) + "\" NumberOfTuples=\"1\" format=\"ascii\">";
    for (const char c : value) out += std::to_string(static_cast<unsigned char>(c)) + " ";
    out += "0</DataArray>\n";
  };
  // The box file holds extents only: its periodic axes go here, as extended XYZ's pbc.
  std::string pbc;
  for (int a = 0; a < 3; ++a) pbc += std::string(a ? " " : "") + (f.box.periodic[a] ? "T" : "F");
  text("pbc", pbc);
  for (const auto& [key, value] : f.meta.entries()) {
    if (key == "pbc") continue;  // (written above, from the box)
    if (const auto v = parse_double(value)) {
      field(key, *v);
      continue;
    }
    text(key, value);
  }
  out += "    </FieldData>\n    <Piece NumberOfPoints=\"" + std::to_string(n) + "\"";
  out += polydata ? " NumberOfVerts=\"" + std::to_string(n) +
                        "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
                  : " NumberOfCells=\"" + std::to_string(n) + "\">\n";
  // Vectors: prefix + x, y (and z) real columns, as one three-component array (z 0 in 2D).
  std::vector<const Column*> done;
  std::vector<std::pair<std::string, std::array<const Column*, 3>>> vectors;
  for (const auto& c : f.columns()) {
    if (c.type() != ColumnType::Real || c.name.empty() || c.name.back() != 'x' || tensor_row(c.name)) continue;
    const std::string prefix = c.name.substr(0, c.name.size() - 1);
    const auto y = f.index_of(prefix + "y"), z = f.index_of(prefix + "z");
    if (!y || f.columns()[*y].type() != ColumnType::Real) continue;
    const Column* zc = z && f.columns()[*z].type() == ColumnType::Real ? &f.columns()[*z] : nullptr;
    if (f.dim == 3 && !zc) continue;
    vectors.push_back({prefix, {&c, &f.columns()[*y], zc}});
    done.insert(done.end(), {&c, &f.columns()[*y]});
    if (zc) done.push_back(zc);
  }
  std::vector<double> buf;
  auto gather = [&](const std::array<const Column*, 3>& v) {
    buf.assign(3 * n, 0.0);
    for (int k = 0; k < 3; ++k) {
      if (!v[k]) continue;
      const auto& d = std::get<std::vector<double>>(v[k]->data);
      for (std::size_t i = 0; i < n; ++i) buf[3 * i + k] = d[i];
    }
  };
  out += "      <PointData>\n";
  for (const auto& [prefix, v] : vectors) {
    if (prefix.empty()) continue;  // the positions: Points
    gather(v);
    append_array(out, prefix, "Float64", 3, buf.data(), buf.size() * sizeof(double), "        ");
  }
  for (const auto& c : f.columns()) {
    if (std::find(done.begin(), done.end(), &c) != done.end()) continue;
    if (const auto* r = std::get_if<std::vector<double>>(&c.data)) {
      append_array(out, c.name, "Float64", 1, r->data(), n * sizeof(double), "        ");
    } else if (const auto* k = std::get_if<std::vector<std::int64_t>>(&c.data)) {
      append_array(out, c.name, "Int64", 1, k->data(), n * sizeof(std::int64_t), "        ");
    }
  }
  out += "      </PointData>\n      <Points>\n";
  const Column* x = f.has("x") ? &f.column("x") : nullptr;
  const Column* y = f.has("y") ? &f.column("y") : nullptr;
  const Column* z = f.has("z") ? &f.column("z") : nullptr;
  gather({x, y, z});
  append_array(out, "Points", "Float64", 3, buf.data(), buf.size() * sizeof(double), "        ");
  out += "      </Points>\n";
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i)
    connectivity[i] = static_cast<std::int64_t>(i), offsets[i] = static_cast<std::int64_t>(i + 1);
  out += polydata ? "      <Verts>\n" : "      <Cells>\n";
  append_array(out, "connectivity", "Int64", 1, connectivity.data(), n * sizeof(std::int64_t), "        ");
  append_array(out, "offsets", "Int64", 1, offsets.data(), n * sizeof(std::int64_t), "        ");
  if (!polydata) {
    const std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
    append_array(out, "types", "UInt8", 1, types.data(), n, "        ");
  }
  out += polydata ? "      </Verts>\n" : "      </Cells>\n";
  out += std::string("    </Piece>\n  </") + type + ">\n</VTKFile>\n";
  return out;
}

// Every file of the output (data files, box files, the collection) is written to a temporary
// and renamed into place only by close(): a run that fails at frame 9 of 10, or a second frame
// for a .vtp, leaves the files of an earlier output as they were.
class VtkWriter : public Writer {
 public:
  explicit VtkWriter(const std::string& path) : path_(path) {
    if (path == "-") throw Error("VTK files are written to files (.vtp, .vtu or a .pvd collection), not stdout");
    const std::string ext = fs::path(path).extension().string();
    if (ext != ".vtp" && ext != ".vtu" && ext != ".pvd") {
      throw Error(path + ": kin writes VTK as .vtp or .vtu (one frame) or a .pvd collection (a file a frame)");
    }
    if (own_descriptor(path) >= 0) throw Error(path + ": VTK files are written to files of their own name");
    collection_ = ext == ".pvd";
    polydata_ = ext != ".vtu";
  }

  void write_next(const Frame& f) override {
    if (!collection_ && frames_ > 0) {
      throw Error(path_ + ": a ." + std::string(polydata_ ? "vtp" : "vtu") +
                  " file holds one frame, and a second came: write a .pvd collection (a file a frame), or one frame");
    }
    const fs::path p(path_);
    std::string data_path = path_;
    if (collection_) {
      char index[32];
      std::snprintf(index, sizeof index, "_%06lld.vtp", static_cast<long long>(frames_));
      data_path = (p.parent_path() / (p.stem().string() + index)).string();
    }
    stage(data_path, data_file(f, polydata_));
    const auto [ext, box] = box_file(f.box);
    const fs::path d(data_path);
    const std::string box_stem = (d.parent_path() / (d.stem().string() + "_boundingBox")).string();
    stage(box_stem + ext, box);
    // A box file of the other kind left by an earlier output would be read instead of this one.
    stale_.push_back(box_stem + (ext == ".vtr" ? ".vtu" : ".vtr"));
    if (collection_) {
      const double t = std::isnan(f.time) ? static_cast<double>(f.step) : f.time;
      collection_text_ += "    <DataSet timestep=\"" + format_number(t) + "\" part=\"0\" file=\"" +
                          xml_escape(fs::path(data_path).filename().string()) + "\"/>\n";
    }
    ++frames_;
  }

  void close() override {
    if (collection_) {
      stage(path_, std::string(kHeader) + "<VTKFile type=\"Collection\" version=\"1.0\">\n  <Collection>\n" +
                       collection_text_ + "  </Collection>\n</VTKFile>\n");
    }
    for (auto& file : pending_) file->commit();  // the collection last: it names the others
    std::error_code ec;
    for (const auto& path : stale_) {
      if (!hold_removal(path)) fs::remove(path, ec);  // with the run's other outputs, if staged
    }
    pending_.clear();
  }

 private:
  void stage(const std::string& path, const std::string& text) {
    auto file = std::make_unique<AtomicFile>(path);
    FdSink sink(*file, path);
    sink.write(text);
    sink.finish();
    pending_.push_back(std::move(file));
  }

  std::string path_;
  bool collection_ = false, polydata_ = true;
  std::int64_t frames_ = 0;
  std::vector<std::unique_ptr<AtomicFile>> pending_;  // removed unless close() renames them
  std::vector<std::string> stale_;
  std::string collection_text_;
};

}  // namespace

std::unique_ptr<Writer> make_vtk_writer(const std::string& path) { return std::make_unique<VtkWriter>(path); }

void write_vtk_image(const std::string& path, const VtkImage& image) {
  std::string extent;
  for (int a = 0; a < 3; ++a) extent += (a ? " 0 " : "0 ") + std::to_string(image.points[a] - 1);
  std::string out = file_open("ImageData");
  out += "  <ImageData WholeExtent=\"" + extent + "\" Origin=\"";
  for (int a = 0; a < 3; ++a) {
    if (a) out += ' ';
    append_number(out, image.origin[a]);
  }
  out += "\" Spacing=\"";
  for (int a = 0; a < 3; ++a) {
    if (a) out += ' ';
    append_number(out, image.spacing[a]);
  }
  out += "\">\n    <Piece Extent=\"" + extent + "\">\n      <PointData";
  if (!image.arrays.empty()) out += " Scalars=\"" + xml_escape(image.arrays[0].first) + "\"";
  out += ">\n";
  const std::size_t n = static_cast<std::size_t>(image.points[0]) * image.points[1] * image.points[2];
  for (const auto& [name, values] : image.arrays) {
    if (values.size() != n)
      throw Error(path + ": array '" + name + "' has " + std::to_string(values.size()) + " values, the grid " +
                  std::to_string(n));
    append_array(out, name, "Float64", 1, values.data(), n * sizeof(double), "        ");
  }
  out += "      </PointData>\n    </Piece>\n  </ImageData>\n</VTKFile>\n";
  write_whole(path, out);
}

}  // namespace kin::formats

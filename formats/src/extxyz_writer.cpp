// Writes extended XYZ that ASE and OVITO read: positions and velocities as pos:R:3 and
// velo:R:3 even in 2D (z = 0, plus dimension=2), every other column as a scalar property,
// numbers in shortest round-trip form so that a frame through a pipe comes out bit-identical.
#include <cmath>

#include "backends.hpp"
#include "box_codec.hpp"
#include "byte_sink.hpp"
#include "extxyz_header.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "text_cells.hpp"
#include "vector_names.hpp"

namespace kin::formats {

namespace {

char type_code(ColumnType t) {
  switch (t) {
    case ColumnType::Integer: return 'I';
    case ColumnType::Real: return 'R';
    case ColumnType::Text: return 'S';
  }
  return 'R';
}

class ExtXyzWriter : public Writer {
 public:
  explicit ExtXyzWriter(const std::string& path) : out_(path), path_(path) {}

  void write_next(const Frame& f) override {
    std::vector<const Column*> sources;
    head_.clear();
    append_head(head_, f, sources);
    write_rows(head_, out_, sources, f.size(), path_, scratch_);
  }

  bool encode_next(const Frame& f, std::int64_t, std::string& text) const override {
    std::vector<const Column*> sources;
    text.clear();
    append_head(text, f, sources);
    append_rows(text, sources, f.size(), path_);
    return true;
  }

  void put(std::string_view encoded) override { out_.write(encoded); }

  void close() override { out_.close(); }

 private:
  // The count line and the comment line; sources gets the columns of the fields (null: the
  // zero z of a 2D frame).
  void append_head(std::string& out, const Frame& f, std::vector<const Column*>& sources) const {
    append_number(out, static_cast<std::int64_t>(f.size()));
    out += '\n';
    const std::string properties = plan(f, sources);
    append_comment(out, f, properties);
  }

  // Properties= value and the order of fields. Columns Px Py Pz (all real) are written as one
  // 3-vector property (pos, velo, forces or P), as ASE and OVITO expect; in 2D, x y and vx vy
  // make pos and velo with a zero z.
  std::string plan(const Frame& f, std::vector<const Column*>& sources) const {
    std::string props;
    auto add = [&](std::string_view name, char type, int count) {
      if (!props.empty()) props += ':';
      props += name;
      props += ':';
      props += type;
      props += ':';
      props += std::to_string(count);
    };
    const auto& cols = f.columns();
    auto real_named = [&](std::size_t k, const std::string& name) {
      return k < cols.size() && cols[k].name == name && cols[k].type() == ColumnType::Real;
    };
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const Column& c = cols[k];
      if (c.name.empty() || c.name.find_first_of(" \t:\"=") != std::string::npos) {
        throw Error(path_ + ": column name '" + c.name + "' cannot be written to extended XYZ");
      }
      if (c.type() == ColumnType::Real && c.name.back() == 'x' && !tensor_row(c.name)) {
        const std::string prefix = c.name.substr(0, c.name.size() - 1);
        const bool planar = f.dim == 2 && (prefix.empty() || prefix == "v");
        if (real_named(k + 1, prefix + "y") && (planar || real_named(k + 2, prefix + "z"))) {
          add(vector_property(prefix), 'R', 3);
          sources.push_back(&cols[k]);
          sources.push_back(&cols[k + 1]);
          sources.push_back(planar ? nullptr : &cols[k + 2]);
          k += planar ? 1 : 2;
          continue;
        }
      }
      add(c.name, type_code(c.type()), 1);
      sources.push_back(&c);
    }
    return props;
  }

  void append_comment(std::string& out, const Frame& f, const std::string& properties) const {
    const Box& b = f.box;
    std::string line, v;
    const Vec3& L = b.lengths;
    for (const double x : {L[0], 0.0, 0.0, b.xy, L[1], 0.0, b.xz, b.yz, L[2]}) {
      if (!v.empty()) v += ' ';
      append_number(v, x);
    }
    append_key_value(line, "Lattice", v);
    v.clear();
    for (const double x : b.lo) {
      if (!v.empty()) v += ' ';
      append_number(v, x);
    }
    append_key_value(line, "Origin", v);
    append_key_value(line, "Properties", properties);
    v.clear();
    for (int a = 0; a < 3; ++a) v += a ? (b.periodic[a] ? " T" : " F") : (b.periodic[a] ? "T" : "F");
    append_key_value(line, "pbc", v);
    if (!std::isnan(f.time)) append_key_value(line, "Time", format_number(f.time));
    v.clear();
    append_number(v, f.step);
    append_key_value(line, "Timestep", v);
    append_key_value(line, "dimension", f.dim == 2 ? "2" : "3");
    if (b.sheared) append_key_value(line, "shear_rate", format_number(b.shear_rate));
    for (const auto& [key, value] : f.meta.entries()) {
      if (key.empty() || key.find_first_of(" \t=\"") != std::string::npos) {
        throw Error(path_ + ": metadata key '" + key + "' cannot be written to extended XYZ");
      }
      if (value.find('\n') != std::string::npos) {
        throw Error(path_ + ": metadata '" + key + "' holds a newline");
      }
      append_key_value(line, key, value);
    }
    out += line;
    out += '\n';
  }

  TextOutput out_;
  std::string path_;
  std::string head_;
  std::vector<std::string> scratch_;
};

}  // namespace

std::unique_ptr<Writer> make_extxyz_writer(const std::string& path) { return std::make_unique<ExtXyzWriter>(path); }

}  // namespace kin::formats

// Extended XYZ, the ASE/OVITO convention: a count line, a comment line of key=value pairs
// (Lattice, Properties, pbc, Origin, Time, Timestep, dimension, shear_rate, the rest kept as
// metadata), then one row per particle.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "backends.hpp"
#include "box_codec.hpp"
#include "extxyz_header.hpp"
#include "kin/error.hpp"
#include "kin/name_index.hpp"
#include "kin/number_format.hpp"
#include "row_parser.hpp"
#include "vector_names.hpp"

namespace kin::formats {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

class ExtXyzReader : public Reader {
 public:
  ExtXyzReader(std::unique_ptr<LineReader> in) : Reader(in->name()), in_(std::move(in)) {}

  Format format() const override { return Format::ExtXyz; }

  bool read_next(Frame& frame) override {
    std::int64_t n = 0;
    if (!read_count(n)) return false;
    frame.clear();
    const std::string comment(in_->expect("the comment line of an extended XYZ frame"));
    std::vector<Property> props;
    bool has_lattice = false;
    bool has_step = false;
    read_comment(comment, frame, props, has_lattice, has_step);
    if (!has_step) mark_stepless();  // (ASE writes no Timestep=)

    const std::int64_t first_row_line = in_->line_number() + 1;
    read_rows(*in_, static_cast<std::size_t>(n), slots_for(props), frame,
              {"particle line", "a particle line (" + std::to_string(n) + " in the frame)", "the count line",
               [](std::string_view line) { return parse_int(trim(line)).has_value(); }});

    if (!has_lattice) bounding_box(frame);
    const int forced = dimension();
    if (forced != 0 && said_dim_ != 0 && said_dim_ != forced) {
      in_->fail_at(first_row_line - 1, "the frame says dimension=" + std::to_string(said_dim_) + ", but --dim " +
                                           std::to_string(forced) + " was given");
    }
    if (forced != 0) frame.dim = forced;
    if (forced == 0 && said_dim_ == 0) {
      // ASE writes a 2D system as pos:R:3 with z = 0 and pbc="T T F", no dimension=: read as
      // 3D, every <r r> is singular and kin-gradient answers NaN for nearly every grain. As for
      // a LAMMPS dump, the first frame decides; a later one that leaves the plane is an error.
      if (decided_dim_ == 0) {
        decided_dim_ = planar(frame) ? 2 : 3;
        if (decided_dim_ == 2) {
          notes_.push_back("no dimension= and every z and vz is 0 in a non-periodic z: read as 2D (--dim 3 keeps 3D)");
        }
      }
      frame.dim = decided_dim_;
    }
    if (frame.dim == 2) {
      // A 2D frame lies in the plane: a z or vz that is not 0 would be dropped, not read.
      for (const char* c : {"z", "vz"}) {
        if (!frame.has(c) || frame.column(c).type() != ColumnType::Real) continue;
        const auto v = frame.real(c);
        const auto off = std::find_if(v.begin(), v.end(), [](double x) { return x != 0.0; });
        if (off == v.end()) continue;
        in_->fail_at(first_row_line + (off - v.begin()),
                     std::string(c) + " is " + format_number(*off) + " in a 2D frame (" +
                         (said_dim_ == 2 ? "dimension=2"
                          : forced == 2  ? "--dim 2"
                                         : "read as 2D: the first frame lies in z = 0; --dim 3 reads 3D") +
                         "): 2D frames have z = vz = 0");
      }
      frame.remove("z");
      frame.remove("vz");
      normalise_2d(frame.box);
    }
    return true;
  }

  bool skip_next() override {
    std::int64_t n = 0;
    if (!read_count(n)) return false;
    in_->skip_lines(n + 1, "the rest of an extended XYZ frame");
    return true;
  }

 private:
  bool read_count(std::int64_t& n) {
    std::string_view line;
    do {
      if (!in_->next(line)) return false;
    } while (trim(line).empty());
    const auto v = parse_int(trim(line));
    if (!v || *v < 0) {
      in_->fail("expected the particle count of an extended XYZ frame (a number alone on its line), found '" +
                printable(trim(line).substr(0, 40)) + "'");
    }
    n = *v;
    return true;
  }

  std::vector<double> numbers(const std::string& key, const std::string& value, std::size_t want) {
    std::vector<double> out;
    for (const auto tok : split_fields(value)) {
      const auto v = parse_double(tok);
      if (!v) in_->fail(key + ": '" + printable(tok) + "' is not a number");
      if (!std::isfinite(*v) && (key == "Lattice" || key == "Origin")) in_->fail(key + " must hold finite numbers");
      out.push_back(*v);
    }
    if (out.size() != want) {
      in_->fail(key + " has " + std::to_string(out.size()) + " numbers, expected " + std::to_string(want));
    }
    return out;
  }

  void read_comment(const std::string& comment, Frame& frame, std::vector<Property>& props, bool& has_lattice,
                    bool& has_step) {
    std::string error;
    const auto kv = parse_key_values(comment, &error);
    if (!kv) in_->fail(error);
    std::optional<std::vector<double>> lattice, origin;
    std::optional<std::string> pbc;
    said_dim_ = 0;
    // ASE keeps the last of a repeated key, other readers the first: neither is safe.
    std::vector<std::string> keys;
    for (const auto& entry : *kv) keys.push_back(lower(entry.first));
    if (const auto twice = first_repeated(keys, [](std::string_view k) { return k; })) {
      in_->fail("key '" + printable((*kv)[*twice].first) + "' is given twice in the comment line");
    }
    for (const auto& [key, value] : *kv) {
      if (iequals(key, "Lattice")) {
        lattice = numbers(key, value, 9);
      } else if (iequals(key, "Origin")) {
        origin = numbers(key, value, 3);
      } else if (iequals(key, "Properties")) {
        auto p = parse_properties(value, &error);
        if (!p) in_->fail(error);
        props = std::move(*p);
      } else if (iequals(key, "pbc")) {
        pbc = value;
      } else if (iequals(key, "Time")) {
        frame.time = numbers(key, value, 1)[0];
      } else if (iequals(key, "Timestep")) {
        const auto v = parse_int(value);
        if (!v) in_->fail("Timestep: '" + value + "' is not an integer");
        frame.step = *v;
        has_step = true;
      } else if (key == "dimension") {
        if (value != "2" && value != "3") in_->fail("dimension must be 2 or 3, found '" + printable(value) + "'");
        frame.dim = value == "2" ? 2 : 3;
        said_dim_ = frame.dim;
      } else if (key == "shear_rate") {
        const double rate = numbers(key, value, 1)[0];
        if (!std::isfinite(rate)) in_->fail("shear_rate=" + printable(value) + " is not a finite number");
        frame.box.set_shear(rate);
      } else {
        frame.meta.set(key, value);
      }
    }
    if (props.empty()) props = {{"species", 'S', 1}, {"pos", 'R', 3}};
    Box& b = frame.box;
    if (lattice) {
      const auto& L = *lattice;
      // Rows a, b, c. kin's box (like LAMMPS's) has a along x and b in the xy plane.
      if (L[1] != 0.0 || L[2] != 0.0 || L[5] != 0.0) {
        in_->fail(
            "Lattice is not in LAMMPS orientation (first vector along x, second in the xy "
            "plane); rotate the cell first");
      }
      if (origin) b.lo = {(*origin)[0], (*origin)[1], (*origin)[2]};
      b.lengths = {L[0], L[4], L[8]};
      b.xy = L[3];
      b.xz = L[6];
      b.yz = L[7];
      for (int a = 0; a < 3; ++a) {
        if (!(b.lengths[a] > 0.0)) in_->fail("Lattice has a zero or negative edge");
      }
      has_lattice = true;
    }
    b.periodic = {has_lattice, has_lattice, has_lattice};
    if (pbc) {
      const auto flags = split_fields(*pbc);
      if (flags.size() != 3) in_->fail("pbc must hold three flags, like \"T T T\"");
      for (int a = 0; a < 3; ++a) {
        const auto f = flags[a];
        if (f != "T" && f != "F" && f != "True" && f != "False")
          in_->fail("pbc flag '" + std::string(f) + "' is not T or F");
        b.periodic[a] = f[0] == 'T';
      }
    }
  }

  std::vector<Slot> slots_for(const std::vector<Property>& props) const {
    std::vector<Slot> slots;
    for (const auto& p : props) {
      const auto names = column_names(p.name, p.count);
      for (const auto& column : names) {
        SlotKind kind = SlotKind::Real;
        if (p.type == 'I') kind = SlotKind::Integer;
        if (p.type == 'S') kind = SlotKind::Text;
        if (p.type == 'L') kind = SlotKind::Logical;
        slots.push_back({p.count == 1 ? p.name : p.name + "[" + column + "]", column, kind});
      }
    }
    if (const auto twice = first_repeated(slots, [](const Slot& s) -> std::string_view { return s.column; })) {
      in_->fail("column '" + slots[*twice].column + "' appears twice in Properties");
    }
    skip_unkept(slots, *this);
    return slots;
  }

  // Without a Lattice the system is open: the box is the particles' bounding box.
  static void bounding_box(Frame& frame) {
    if (!frame.has("x") || frame.size() == 0) return;
    for (int a = 0; a < 3; ++a) {
      const char* name[] = {"x", "y", "z"};
      if (!frame.has(name[a]) || frame.column(name[a]).type() != ColumnType::Real) continue;
      const auto v = frame.real(name[a]);
      const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
      frame.box.lo[a] = *mn;
      frame.box.lengths[a] = *mx > *mn ? *mx - *mn : 1.0;
    }
  }

  // Whether a frame that does not say its dimension is a plane: z (and vz) all exactly 0, with
  // z not periodic (a periodic z of one layer is a 3D slab).
  static bool planar(const Frame& frame) {
    if (frame.box.periodic[2] || !frame.has("z") || frame.column("z").type() != ColumnType::Real) return false;
    for (const char* c : {"z", "vz"}) {
      if (!frame.has(c)) continue;
      if (frame.column(c).type() != ColumnType::Real) return false;
      const auto v = frame.real(c);
      if (std::any_of(v.begin(), v.end(), [](double x) { return x != 0.0; })) return false;
    }
    return frame.size() > 0;
  }

 public:
  const std::vector<std::string>& notes() const override { return notes_; }

 private:
  std::unique_ptr<LineReader> in_;
  int said_dim_ = 0;     // the dimension= of the frame being read, 0 when it has none
  int decided_dim_ = 0;  // for frames without dimension=: by the first of them
  std::vector<std::string> notes_;
};

}  // namespace

std::unique_ptr<Reader> make_extxyz_reader(std::unique_ptr<LineReader> in) {
  in->require_final_newline();  // ASE, OVITO and kin end every line
  return std::make_unique<ExtXyzReader>(std::move(in));
}

}  // namespace kin::formats

// LAMMPS text dumps (dump atom / dump custom), plain or gzip'ed.
//
// Header items: [UNITS] [TIME] TIMESTEP, NUMBER OF ATOMS, BOX BOUNDS, ATOMS <columns>.
// The triclinic header holds the bounding box; lo/hi are recovered as the LAMMPS manual
// ("Triclinic (non-orthogonal) simulation boxes") defines it:
//   xlo = xlo_bound - MIN(0, xy, xz, xy+xz), xhi = xhi_bound - MAX(0, xy, xz, xy+xz),
//   ylo = ylo_bound - MIN(0, yz),            yhi = yhi_bound - MAX(0, yz).
#include <algorithm>
#include <cmath>
#include <optional>

#include "backends.hpp"
#include "box_codec.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "lammps_dump_columns.hpp"

namespace kin::formats {

namespace {

struct Header {
  std::int64_t step = 0;
  double time = std::numeric_limits<double>::quiet_NaN();
  std::int64_t n = -1;
  Box box;
  bool has_box = false;
  std::string_view atoms_line;  // "id type x y ..." (valid until the next line is read)
};

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

class LammpsDumpReader : public Reader {
 public:
  LammpsDumpReader(std::unique_ptr<LineReader> in) : Reader(in->name()), in_(std::move(in)) {}

  Format format() const override { return Format::LammpsDump; }

  bool read_next(Frame& frame) override {
    Header h;
    if (!read_header(h)) return false;
    if (!layout_ || h.atoms_line != atoms_line_) {
      atoms_line_ = std::string(h.atoms_line);
      layout_ = DumpLayout::parse(atoms_line_, *in_, *this);
    }
    frame.clear();
    frame.step = h.step;
    frame.time = h.time;
    frame.box = h.box;
    if (!units_.empty()) frame.meta.set("units", units_);
    layout_->read_atoms(*in_, static_cast<std::size_t>(h.n), frame, dimension(), decided_dim_);
    if (frame.dim == 2) normalise_2d(frame.box);
    return true;
  }

  bool skip_next() override {
    Header h;
    if (!read_header(h)) return false;
    in_->skip_lines(h.n, "ATOMS lines");
    return true;
  }

 private:
  std::string_view item_value(std::string_view what) { return trim(in_->expect(what)); }

  template <class T>
  T number(std::string_view text, std::string_view what) {
    std::optional<T> v;
    if constexpr (std::is_same_v<T, double>) {
      v = parse_double(text);
    } else {
      v = parse_int(text);
    }
    if (!v) in_->fail(std::string(what) + ": '" + printable(text) + "' is not a number");
    return *v;
  }

  void read_box(std::string_view item, Header& h) {
    // "BOX BOUNDS [xy xz yz] xx yy zz" or "BOX BOUNDS abc origin ..." (general triclinic).
    auto words = split_fields(item.substr(std::string_view("ITEM: BOX BOUNDS").size()));
    if (!words.empty() && words[0] == "abc") {
      in_->fail(
          "general triclinic boxes (BOX BOUNDS abc origin) are not supported; "
          "write the dump with a restricted triclinic box");
    }
    const bool tilted = words.size() >= 3 && words[0] == "xy" && words[1] == "xz" && words[2] == "yz";
    if (tilted) words.erase(words.begin(), words.begin() + 3);
    if (words.size() != 3) in_->fail("BOX BOUNDS line must name three boundary flags, like 'pp pp pp'");
    for (int a = 0; a < 3; ++a) h.box.periodic[a] = words[a] == "pp";
    double lo[3], hi[3], tilt[3] = {0.0, 0.0, 0.0};
    std::int64_t bound_line[3] = {0, 0, 0};  // where each axis's bounds are, for messages
    for (int a = 0; a < 3; ++a) {
      const auto f = split_fields(in_->expect("a BOX BOUNDS line"));
      const std::size_t want = tilted ? 3 : 2;
      if (f.size() != want) {
        in_->fail("BOX BOUNDS line has " + std::to_string(f.size()) + " fields, expected " + std::to_string(want));
      }
      lo[a] = number<double>(f[0], "box bound");
      hi[a] = number<double>(f[1], "box bound");
      if (tilted) tilt[a] = number<double>(f[2], "box tilt");
      bound_line[a] = in_->line_number();
      if (!std::isfinite(lo[a]) || !std::isfinite(hi[a]) || !std::isfinite(tilt[a])) {
        in_->fail("box bounds must be finite numbers");
      }
    }
    Box& b = h.box;
    b.xy = tilt[0];
    b.xz = tilt[1];
    b.yz = tilt[2];
    const double xmin = std::min({0.0, b.xy, b.xz, b.xy + b.xz});
    const double xmax = std::max({0.0, b.xy, b.xz, b.xy + b.xz});
    b.lo = {lo[0] - xmin, lo[1] - std::min(0.0, b.yz), lo[2]};
    const double box_hi[3] = {hi[0] - xmax, hi[1] - std::max(0.0, b.yz), hi[2]};
    for (int a = 0; a < 3; ++a) {
      if (!(box_hi[a] > b.lo[a])) {
        in_->fail_at(bound_line[a], std::string("the box has zero or negative extent along ") + "xyz"[a] + " (" +
                                        format_number(lo[a]) + " to " + format_number(hi[a]) +
                                        (tilted ? ", the tilts taken off" : "") + ")");
      }
      b.lengths[a] = edge_length(b.lo[a], box_hi[a]);
    }
    h.has_box = true;
  }

  // Reads header items up to and including "ITEM: ATOMS". False at a clean end of input.
  bool read_header(Header& h) {
    std::string_view line;
    do {
      if (!in_->next(line)) return false;  // end of input between frames
    } while (trim(line).empty());
    bool has_step = false;
    for (;;) {
      line = trim(line);
      if (!starts_with(line, "ITEM:")) {
        in_->fail("expected an 'ITEM:' header line, found '" + printable(line.substr(0, 40)) + "'");
      }
      if (starts_with(line, "ITEM: ATOMS")) {
        if (!has_step) in_->fail("ITEM: ATOMS before ITEM: TIMESTEP");
        if (h.n < 0) in_->fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
        if (!h.has_box) in_->fail("ITEM: ATOMS before ITEM: BOX BOUNDS");
        h.atoms_line = line.substr(std::string_view("ITEM: ATOMS").size());
        return true;
      }
      if (starts_with(line, "ITEM: TIMESTEP")) {
        h.step = number<std::int64_t>(item_value("a timestep"), "timestep");
        has_step = true;
      } else if (starts_with(line, "ITEM: TIME")) {
        h.time = number<double>(item_value("a time"), "time");
      } else if (starts_with(line, "ITEM: UNITS")) {
        units_ = std::string(item_value("a unit style"));
      } else if (starts_with(line, "ITEM: NUMBER OF ATOMS")) {
        h.n = number<std::int64_t>(item_value("a number of atoms"), "number of atoms");
        if (h.n < 0) in_->fail("negative number of atoms");
      } else if (starts_with(line, "ITEM: BOX BOUNDS")) {
        read_box(line, h);
      } else {
        in_->fail("unknown header item '" + printable(line.substr(0, 80)) + "'");
      }
      line = in_->expect("'ITEM: ATOMS' and the rest of the frame header");
    }
  }

  std::unique_ptr<LineReader> in_;
  std::string units_;
  std::string atoms_line_;
  std::optional<DumpLayout> layout_;
  int decided_dim_ = 0;  // by the first frame, unless the user says (Reader::set_dimension)
};

}  // namespace

std::unique_ptr<Reader> make_lammps_dump_reader(std::unique_ptr<LineReader> in) {
  in->require_final_newline();  // LAMMPS's dump writers end every line, the last included
  return std::make_unique<LammpsDumpReader>(std::move(in));
}

}  // namespace kin::formats

// MercuryDPM .data files (DPMBase::outputXBallsData, the xballs formats), a frame each:
//   2D: "N t xmin ymin xmax ymax", then N rows "x y vx vy r angle omega_z species" (format 8);
//   3D: "N t xmin ymin zmin xmax ymax zmax", then N rows "x y z vx vy vz r ax ay az wx wy wz
//       species" (format 14: Euler angles and the angular velocity).
// MercuryDPM's own readDataFile negates the 2D file's angular velocity: kin does too. Fields
// past the format's (MPI builds' flags, drivers' own) are passed over, as readDataFile does.
// The files hold no ids (ids are the rows' order, from 1: a reader note says so) and no
// periodicity: with the run's .restart beside the .data file (run.data or run.data.N ->
// run.restart), its LeesEdwardsBoundary (left, right, down, up, the shift S at the restart's
// time t_r and the velocity V) gives the Lees-Edwards box, offset S + V (t - t_r) at time t and
// shear rate V / (up - down), and its PeriodicBoundary lines the other periodic axes and their
// extents; without one, the header's box, not periodic.
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "backends.hpp"
#include "box_codec.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "row_parser.hpp"

namespace kin::formats {

namespace {

namespace fs = std::filesystem;

// What the run's .restart says of its boundaries: per axis, whether it is periodic and, if a
// boundary gives them, its extent (LeesEdwardsBoundary: left/right in x, down/up in y;
// PeriodicBoundary: distanceLeft/distanceRight along an axis normal).
struct Restart {
  bool found = false;
  std::string path;
  std::array<bool, 3> periodic{false, false, false};
  std::array<bool, 3> has_extent{false, false, false};
  std::array<double, 3> lo{}, hi{};
  bool lees_edwards = false;
  double shift = 0.0, velocity = 0.0, time = 0.0;
};

// The .restart beside a .data file: run.data -> run.restart, and for a series written one file
// per frame (MercuryDPM's MULTIPLE_FILES) run.data.12 -> run.restart as well.
fs::path restart_path(const std::string& data_path) {
  const fs::path p(data_path);
  std::string name = p.filename().string();
  const auto dot = name.rfind(".data");
  name = dot == std::string::npos ? p.stem().string() : name.substr(0, dot);
  return p.parent_path() / (name + ".restart");
}

// The value after `key` on a line of key-value tokens (MercuryDPM writes its objects so).
class KeyValues {
 public:
  KeyValues(const std::string& line, std::string where) : where_(std::move(where)) {
    std::istringstream words(line);
    for (std::string w; words >> w;) tokens_.push_back(w);
  }
  const std::string& first() const { return tokens_.front(); }
  bool empty() const { return tokens_.empty(); }
  bool has(std::string_view key) const { return find(key) != tokens_.size(); }
  double number(std::string_view key, int k = 0) const {
    const std::size_t i = find(key);
    if (i == tokens_.size()) throw Error(where_ + ": no '" + std::string(key) + "'");
    if (i + 1 + k >= tokens_.size()) throw Error(where_ + ": '" + std::string(key) + "' has no value");
    const auto v = parse_double(tokens_[i + 1 + k]);
    if (!v || !std::isfinite(*v)) {
      throw Error(where_ + ": " + std::string(key) + " '" + printable(tokens_[i + 1 + k]) + "' is not a finite number");
    }
    return *v;
  }

 private:
  std::size_t find(std::string_view key) const {
    return static_cast<std::size_t>(std::find(tokens_.begin(), tokens_.end(), key) - tokens_.begin());
  }
  std::vector<std::string> tokens_;
  std::string where_;
};

Restart read_restart(const std::string& data_path) {
  Restart r;
  if (data_path == "stdin") return r;
  const fs::path path = restart_path(data_path);
  std::error_code ec;
  if (!fs::exists(path, ec)) return r;
  r.found = true;
  r.path = path.string();
  // A restart beside the data that cannot be read must not pass for "no periodic boundaries".
  if (fs::is_directory(path, ec)) throw Error(r.path + ": is a directory, not the run's .restart");
  std::ifstream in(path);
  if (!in) throw FileError(r.path + ": cannot read it: " + std::strerror(errno));
  bool have_time = false, started = false;
  std::string line;
  for (std::int64_t number = 1; std::getline(in, line); ++number) {
    const std::string where = r.path + ":" + std::to_string(number);
    if (!started) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      // DPMBase::write begins every restart so.
      if (line.compare(line.find_first_not_of(" \t"), 15, "restart_version") != 0) {
        throw Error(where + ": not a MercuryDPM .restart (it begins with 'restart_version')");
      }
      started = true;
    }
    const KeyValues kv(line, where);
    if (kv.empty()) continue;
    if (!have_time && kv.has("timeStep") && kv.has("time")) {
      r.time = kv.number("time");
      have_time = true;
    } else if (kv.first() == "LeesEdwardsBoundary") {
      r.lees_edwards = true;
      r.lo[0] = kv.number("left"), r.hi[0] = kv.number("right");
      r.lo[1] = kv.number("down"), r.hi[1] = kv.number("up");
      r.shift = kv.number("shift");
      r.velocity = kv.number("vel");
      for (int a = 0; a < 2; ++a) {
        if (!(r.hi[a] > r.lo[a])) throw Error(where + ": LeesEdwardsBoundary of zero extent");
        r.periodic[a] = r.has_extent[a] = true;
      }
    } else if (kv.first() == "PeriodicBoundary") {
      const double n[3] = {kv.number("normal", 0), kv.number("normal", 1), kv.number("normal", 2)};
      int axis = -1;
      for (int a = 0; a < 3; ++a) {
        if (n[a] == 0.0) continue;
        if (axis >= 0 || n[a] != 1.0) {
          throw Error(where +
                      ": a PeriodicBoundary whose normal is not an axis (kin's boxes are "
                      "periodic along x, y and z)");
        }
        axis = a;
      }
      if (axis < 0) throw Error(where + ": a PeriodicBoundary with a zero normal");
      r.lo[axis] = kv.number("distanceLeft");
      r.hi[axis] = kv.number("distanceRight");
      if (!(r.hi[axis] > r.lo[axis])) throw Error(where + ": PeriodicBoundary of zero extent");
      r.periodic[axis] = r.has_extent[axis] = true;
    }
  }
  if (!started) throw Error(r.path + ": empty: not a MercuryDPM .restart");
  if (r.lees_edwards && !have_time) throw Error(r.path + ": no 'time' (the Lees-Edwards shift is given at it)");
  return r;
}

class MercuryReader : public Reader {
 public:
  explicit MercuryReader(std::unique_ptr<LineReader> in)
      : Reader(in->name()), in_(std::move(in)), restart_(read_restart(name())) {
    notes_.push_back(
        "no ids in the file: ids are the rows' order in each frame, from 1 (they follow the particles "
        "while none is inserted or deleted)");
    notes_.push_back(restart_.found ? "periodic boundaries and the Lees-Edwards shift from " + restart_.path
                                    : "no .restart file beside it: the header's box, not periodic");
  }

  Format format() const override { return Format::MercuryData; }
  const std::vector<std::string>& notes() const override { return notes_; }
  const std::vector<std::string>& warnings() const override { return warnings_; }

  bool read_next(Frame& frame) override {
    std::string_view line;
    do {
      if (!in_->next(line)) return false;
    } while (trim(line).empty());
    const auto fields = split_fields(line);
    if (fields.size() != 6 && fields.size() != 8) {
      in_->fail("a MercuryDPM header has 6 (2D) or 8 (3D) numbers, this line " + std::to_string(fields.size()));
    }
    double h[8];
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const auto v = parse_double(fields[k]);
      if (!v || !std::isfinite(*v)) in_->fail("header: '" + printable(fields[k]) + "' is not a finite number");
      h[k] = *v;
    }
    if (!(h[0] >= 0.0) || h[0] != std::floor(h[0]) || h[0] > 9e15) {
      if (frames_ > 0) {
        in_->fail(
            "expected the next frame's header (a count, the time, the box), found a row: is the count of the "
            "frame before (" +
            std::to_string(last_count_) + ") smaller than its rows?");
      }
      in_->fail("header: the particle count is not a whole number");
    }
    const auto n = static_cast<std::size_t>(h[0]);
    const bool three = fields.size() == 8;
    if (frames_ > 0 && three != (dim_ == 3)) in_->fail("a 3D header in a 2D file, or a 2D header in a 3D file");
    dim_ = three ? 3 : 2;
    if (frames_ > 0 && n != first_count_ && !count_warned_) {
      warnings_.push_back("the particle count changes (" + std::to_string(first_count_) + " in the first frame, " +
                          std::to_string(n) + " later): ids in file order no longer follow the particles");
      count_warned_ = true;
    }
    if (frames_ == 0) first_count_ = n;
    frame.clear();
    frame.dim = dim_;
    frame.time = h[1];
    mark_stepless();  // (a .data frame holds its time, not its step)
    set_box(frame.box, h, in_->line_number());

    const int columns = three ? 14 : 8;
    std::vector<Slot> slots;
    static const char* const names2[] = {"x", "y", "vx", "vy", "radius", "angle", "omegaz", "type"};
    static const char* const names3[] = {"x",      "y",      "z",      "vx",     "vy",     "vz",     "radius",
                                         "anglex", "angley", "anglez", "omegax", "omegay", "omegaz", "type"};
    for (int k = 0; k < columns; ++k) {
      const std::string name = three ? names3[k] : names2[k];
      slots.push_back({name, name, name == "type" ? SlotKind::Integer : SlotKind::Real});
    }
    add_extra_columns(slots, columns);
    skip_unkept(slots, *this);
    read_rows(*in_, n, slots, frame,
              {"MercuryDPM row", "a MercuryDPM row (" + std::to_string(n) + " in the frame)", "the header's count",
               [three](std::string_view l) {  // a header of this file's dimension (a 2D row has 8 fields too)
                 const auto f = split_fields(l);
                 return f.size() == (three ? 8u : 6u) && parse_int(f[0]).has_value();
               }});
    if (!three && frame.has("omegaz")) {
      for (double& w : frame.real("omegaz")) w = -w;  // as MercuryDPM's readDataFile reads it
    }
    auto id = frame.add_integer("id");
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i + 1);
    frame.meta.set("ids", "order");  // (kin::ids_in_file_order: followed only while the count stays)
    if (restart_.found) check_inside_restart_box(frame);
    last_count_ = n;
    ++frames_;
    return true;
  }

  bool skip_next() override {
    Frame f;
    return next(f);
  }

 private:
  // The header's box, with the restart's extents and periodicity where it gives them, and the
  // Lees-Edwards offset at this frame's time: S + V (t - t_r), S the shift at the restart's
  // time t_r (MercuryDPM moves an image below the bottom by +S and gives it +V, LAMMPS's sign).
  void set_box(Box& b, const double* h, std::int64_t header_line) {
    const int d = dim_;
    for (int a = 0; a < d; ++a) {
      double lo = h[2 + a], hi = h[2 + d + a];
      if (restart_.has_extent[a]) lo = restart_.lo[a], hi = restart_.hi[a];
      if (!(hi > lo)) in_->fail_at(header_line, "header: the box has zero or negative extent");
      b.lo[a] = lo;
      b.lengths[a] = edge_length(lo, hi);
      b.periodic[a] = restart_.periodic[a];
    }
    if (d == 2) normalise_2d(b);
    if (restart_.lees_edwards) {
      const double lx = b.length(0);
      double offset = restart_.shift + restart_.velocity * (h[1] - restart_.time);
      offset -= lx * std::floor(offset / lx + 0.5);  // into [-Lx/2, Lx/2), LAMMPS's range
      b.xy = offset;
      b.set_shear(restart_.velocity / b.length(1));
    }
  }

  // A .restart of another run (a 5x5 box beside 10x10 data) gives boxes the grains are not in:
  // every image and neighbour would be wrong. MercuryDPM keeps grains within a diameter of a
  // periodic boundary's extent.
  void check_inside_restart_box(const Frame& frame) const {
    double diameter = 0.0;
    if (frame.has("radius")) {
      for (const double r : frame.real("radius")) diameter = std::max(diameter, 2.0 * r);
    }
    for (int a = 0; a < dim_; ++a) {
      if (!restart_.has_extent[a]) continue;
      const auto v = frame.real(std::string(1, "xyz"[a]));
      const double lo = restart_.lo[a] - diameter, hi = restart_.hi[a] + diameter;
      const auto out = std::find_if(v.begin(), v.end(), [&](double x) { return x < lo || x > hi; });
      if (out == v.end()) continue;
      throw Error(name() + ": frame " + std::to_string(frames_) + ": particle " + std::to_string(out - v.begin() + 1) +
                  " has " + std::string(1, "xyz"[a]) + " = " + format_number(*out) + ", outside " + restart_.path +
                  "'s box [" + format_number(restart_.lo[a]) + ", " + format_number(restart_.hi[a]) +
                  "] by more than a diameter: is the .restart of another run?");
    }
  }

  // Rows longer than the format (MercuryDPM's MPI builds add two flags, drivers their own
  // columns): the extra fields are passed over, as MercuryDPM's own reader does, and said once.
  void add_extra_columns(std::vector<Slot>& slots, int columns) {
    std::string_view row;
    if (!in_->peek(row)) return;
    const auto fields = static_cast<int>(split_fields(row).size());
    for (int k = columns; k < fields; ++k) slots.push_back({"extra column", "", SlotKind::Skip});
    if (fields > columns && !extra_noted_) {
      notes_.push_back("rows have " + std::to_string(fields) + " fields, the format's " + std::to_string(columns) +
                       " and " + std::to_string(fields - columns) + " more (not read)");
      extra_noted_ = true;
    }
  }

  std::unique_ptr<LineReader> in_;
  Restart restart_;
  std::vector<std::string> notes_, warnings_;
  std::int64_t frames_ = 0;
  int dim_ = 2;
  std::size_t first_count_ = 0, last_count_ = 0;
  bool count_warned_ = false, extra_noted_ = false;
};

}  // namespace

std::string mercury_restart_path(const std::string& data_path) { return restart_path(data_path).string(); }

std::unique_ptr<Reader> make_mercury_reader(std::unique_ptr<LineReader> in) {
  return std::make_unique<MercuryReader>(std::move(in));
}

// A first line of 6 or 8 numbers, the first a whole count: a MercuryDPM header (no other format
// kin reads starts so).
bool looks_like_mercury(std::string_view line) {
  const auto fields = split_fields(line);
  if (fields.size() != 6 && fields.size() != 8) return false;
  if (!parse_int(fields[0])) return false;
  for (const auto f : fields) {
    if (!parse_double(f)) return false;
  }
  return true;
}

}  // namespace kin::formats

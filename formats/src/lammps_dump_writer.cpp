// Writes LAMMPS "dump custom" text that LAMMPS's read_dump / rerun and OVITO read back.
// The bounding box header is built with LAMMPS's own formula, each bound nudged within an ulp
// so that our reader recovers lo/hi bit for bit. Frame metadata has no place in a dump
// except the unit style (ITEM: UNITS, first frame) and the time (ITEM: TIME).
#include <algorithm>
#include <cmath>

#include "backends.hpp"
#include "box_codec.hpp"
#include "byte_sink.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "text_cells.hpp"

namespace kin::formats {

namespace {

class LammpsDumpWriter : public Writer {
 public:
  explicit LammpsDumpWriter(const std::string& path) : out_(path), path_(path) {}

  void write_next(const Frame& f) override {
    head_.clear();
    append_head(head_, f, frames_);
    write_rows(head_, out_, columns(f), f.size(), path_, scratch_);
    ++frames_;
  }

  bool encode_next(const Frame& f, std::int64_t index, std::string& text) const override {
    text.clear();
    append_head(text, f, index);
    append_rows(text, columns(f), f.size(), path_);
    return true;
  }

  void put(std::string_view encoded) override {
    out_.write(encoded);
    ++frames_;
  }

  void close() override { out_.close(); }

 private:
  static std::vector<const Column*> columns(const Frame& f) {
    std::vector<const Column*> all;
    for (const Column& c : f.columns()) all.push_back(&c);
    return all;
  }

  // Everything before the rows; index: the frames written before this one (the unit style
  // goes in the first).
  void append_head(std::string& head, const Frame& f, std::int64_t index) const {
    if (const std::string* units = f.meta.find("units"); units && index == 0) {
      head += "ITEM: UNITS\n" + *units + "\n";
    }
    if (!std::isnan(f.time)) {
      head += "ITEM: TIME\n";
      append_number(head, f.time);
      head += '\n';
    }
    head += "ITEM: TIMESTEP\n";
    append_number(head, f.step);
    head += "\nITEM: NUMBER OF ATOMS\n";
    append_number(head, static_cast<std::int64_t>(f.size()));
    head += '\n';
    append_box(head, f.box);
    head += "ITEM: ATOMS";
    for (const Column& c : f.columns()) {
      if (c.name.empty() || c.name.find_first_of(" \t") != std::string::npos) {
        throw Error(path_ + ": column name '" + c.name + "' cannot be written to a LAMMPS dump");
      }
      head += ' ';
      head += c.name;
    }
    head += '\n';
  }

  static void append_box(std::string& out, const Box& b) {
    const bool tilted = b.triclinic();
    out += tilted ? "ITEM: BOX BOUNDS xy xz yz" : "ITEM: BOX BOUNDS";
    for (int a = 0; a < 3; ++a) out += b.periodic[a] ? " pp" : " ff";
    out += '\n';
    const double xmin = std::min({0.0, b.xy, b.xz, b.xy + b.xz});
    const double xmax = std::max({0.0, b.xy, b.xz, b.xy + b.xz});
    const double shift_lo[3] = {xmin, std::min(0.0, b.yz), 0.0};
    const double shift_hi[3] = {xmax, std::max(0.0, b.yz), 0.0};
    const double tilt[3] = {b.xy, b.xz, b.yz};
    for (int a = 0; a < 3; ++a) {
      const double m = shift_lo[a], M = shift_hi[a];
      append_number(out, encode_exactly(b.lo[a] + m, b.lo[a], [m](double v) { return v - m; }));
      out += ' ';
      const double hi = b.hi(a);
      append_number(out, encode_exactly(hi + M, hi, [M](double v) { return v - M; }));
      if (tilted) {
        out += ' ';
        append_number(out, tilt[a]);
      }
      out += '\n';
    }
  }

  TextOutput out_;
  std::string path_;
  std::string head_;
  std::vector<std::string> scratch_;
  std::int64_t frames_ = 0;
};

}  // namespace

std::unique_ptr<Writer> make_lammps_dump_writer(const std::string& path) {
  return std::make_unique<LammpsDumpWriter>(path);
}

}  // namespace kin::formats

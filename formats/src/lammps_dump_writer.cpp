// Writes LAMMPS "dump custom" text that LAMMPS's read_dump / rerun and OVITO read back.
// The bounding box header is built with LAMMPS's own formula, each bound nudged within an ulp
// so that our reader recovers lo/hi bit for bit. Frame metadata has no place in a dump
// except the unit style (ITEM: UNITS, first frame) and the time (ITEM: TIME).
#include <algorithm>
#include <cmath>

#include "backends.hpp"
#include "byte_sink.hpp"
#include "box_codec.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "text_cells.hpp"

namespace kin::formats {

namespace {

class LammpsDumpWriter : public Writer {
 public:
  explicit LammpsDumpWriter(const std::string& path) : out_(path), path_(path) {}

  void write(const Frame& f) override {
    buf_.clear();
    if (const std::string* units = f.meta.find("units"); units && frames_ == 0) {
      buf_ += "ITEM: UNITS\n" + *units + "\n";
    }
    if (!std::isnan(f.time)) {
      buf_ += "ITEM: TIME\n";
      append_number(buf_, f.time);
      buf_ += '\n';
    }
    buf_ += "ITEM: TIMESTEP\n";
    append_number(buf_, f.step);
    buf_ += "\nITEM: NUMBER OF ATOMS\n";
    append_number(buf_, static_cast<std::int64_t>(f.size()));
    buf_ += '\n';
    write_box(f.box);
    write_atoms(f);
    out_.write(buf_);
    ++frames_;
  }

  void close() override { out_.close(); }

 private:
  void write_box(const Box& b) {
    const bool tilted = b.triclinic();
    buf_ += tilted ? "ITEM: BOX BOUNDS xy xz yz" : "ITEM: BOX BOUNDS";
    for (int a = 0; a < 3; ++a) buf_ += b.periodic[a] ? " pp" : " ff";
    buf_ += '\n';
    const double xmin = std::min({0.0, b.xy, b.xz, b.xy + b.xz});
    const double xmax = std::max({0.0, b.xy, b.xz, b.xy + b.xz});
    const double shift_lo[3] = {xmin, std::min(0.0, b.yz), 0.0};
    const double shift_hi[3] = {xmax, std::max(0.0, b.yz), 0.0};
    const double tilt[3] = {b.xy, b.xz, b.yz};
    for (int a = 0; a < 3; ++a) {
      const double m = shift_lo[a], M = shift_hi[a];
      append_number(buf_, encode_exactly(b.lo[a] + m, b.lo[a], [m](double v) { return v - m; }));
      buf_ += ' ';
      const double hi = b.hi(a);
      append_number(buf_, encode_exactly(hi + M, hi, [M](double v) { return v - M; }));
      if (tilted) {
        buf_ += ' ';
        append_number(buf_, tilt[a]);
      }
      buf_ += '\n';
    }
  }

  void write_atoms(const Frame& f) {
    buf_ += "ITEM: ATOMS";
    for (const Column& c : f.columns()) {
      if (c.name.empty() || c.name.find_first_of(" \t") != std::string::npos) {
        throw Error(path_ + ": column name '" + c.name + "' cannot be written to a LAMMPS dump");
      }
      buf_ += ' ';
      buf_ += c.name;
    }
    buf_ += '\n';
    std::vector<const Column*> columns;
    for (const Column& c : f.columns()) columns.push_back(&c);
    write_rows(buf_, out_, columns, f.size(), path_, scratch_);
  }

  TextOutput out_;
  std::string path_;
  std::string buf_;
  std::vector<std::string> scratch_;
  std::int64_t frames_ = 0;
};

}  // namespace

std::unique_ptr<Writer> make_lammps_dump_writer(const std::string& path) {
  return std::make_unique<LammpsDumpWriter>(path);
}

}  // namespace kin::formats

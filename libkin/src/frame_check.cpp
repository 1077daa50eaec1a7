#include "kin/frame_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

constexpr const char* kAxes = "xyz";

bool has_control(std::string_view text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
}

// A value may hold a tab (the text formats quote it); a line break would end its header line.
bool breaks_line(std::string_view text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && c != '\t') || u == 0x7f;
  });
}

void check_name(std::string_view what, std::string_view name) {
  if (name.empty()) throw Error(std::string(what) + " has an empty name");
  if (has_control(name)) {
    throw Error(std::string(what) + " '" + printable(name) + "' has a control character in its name");
  }
}

void check_box(const Box& b, int dim) {
  for (int a = 0; a < 3; ++a) {
    const std::string axis(1, kAxes[a]);
    if (!std::isfinite(b.lo[a])) throw Error("the box's origin along " + axis + " is " + format_number(b.lo[a]));
    // (A 2D frame's box has a unit depth along z: its z is not a length of the data.)
    if (!(b.lengths[a] > 0.0) || !std::isfinite(b.lengths[a])) {
      throw Error("the box's edge along " + axis + " is " + format_number(b.lengths[a]) +
                  (a < dim ? "" : " (a 2D frame's box is 1 deep)") + ": an edge is finite and positive");
    }
  }
  const std::pair<const char*, double> tilts[] = {{"xy", b.xy}, {"xz", b.xz}, {"yz", b.yz}};
  for (const auto& [name, value] : tilts) {
    if (!std::isfinite(value)) throw Error(std::string("the box's tilt ") + name + " is " + format_number(value));
  }
  if (b.sheared && !std::isfinite(b.shear_rate)) {
    throw Error("the box's shear rate is " + format_number(b.shear_rate) + ", not a finite number");
  }
}

// "grain 17 (row 5)", or "row 5" for a frame without ids.
std::string grain_name(const Frame& frame, std::size_t row) {
  if (frame.has("id") && frame.column("id").type() == ColumnType::Integer) {
    return "grain " + std::to_string(frame.integer("id")[row]) + " (row " + std::to_string(row) + ")";
  }
  return "row " + std::to_string(row);
}

}  // namespace

void check_column_name(std::string_view name) { check_name("a column", name); }

void check_frame(const Frame& frame) {
  check_frame_header(frame);
  check_positions(frame);
}

void check_frame_header(const Frame& frame) {
  if (frame.dim != 2 && frame.dim != 3) throw Error("the frame's dimension is " + std::to_string(frame.dim));
  check_box(frame.box, frame.dim);
  for (const Column& c : frame.columns()) check_column_name(c.name);
  for (const auto& [key, value] : frame.meta.entries()) {
    check_name("a metadata key", key);
    if (breaks_line(value)) {
      throw Error("metadata '" + key + "' has a control character in its value '" + printable(value) + "'");
    }
  }
}

void check_positions(const Frame& frame) {
  for (int a = 0; a < frame.dim; ++a) {
    const char name[2] = {kAxes[a], '\0'};
    if (!frame.has(name) || frame.column(name).type() != ColumnType::Real) continue;
    const auto r = frame.real(name);
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (!std::isfinite(r[k])) {
        throw Error(grain_name(frame, k) + " has " + name + " = " + format_number(r[k]) +
                    ": positions are finite numbers");
      }
    }
  }
}

void DimensionCheck::check(const Frame& frame) {
  if (!dim_) {
    dim_ = frame.dim;
  } else if (*dim_ != frame.dim) {
    throw Error("the frame is " + std::to_string(frame.dim) + "D, the frames before it are " + std::to_string(*dim_) +
                "D: one source holds one dimension");
  }
}

std::size_t place_in_box(Frame& frame, bool strict) {
  if (!frame.has("x") || !frame.has("y") || (frame.dim == 3 && !frame.has("z"))) return 0;
  const std::size_t n = frame.size();
  const auto x = frame.real("x"), y = frame.real("y");
  const auto z = frame.dim == 3 ? frame.real("z") : std::span<double>();
  const bool with_radius = frame.has("radius") && frame.column("radius").type() == ColumnType::Real;
  const auto radius = with_radius ? frame.real("radius") : std::span<double>();
  const bool with_vx = frame.has("vx") && frame.column("vx").type() == ColumnType::Real;
  const auto vx = with_vx ? frame.real("vx") : std::span<double>();
  const Box& box = frame.box;
  const Vec3 depth = box.face_distances(frame.dim);
  // The image across y of a tilted box moves at a rate nobody has said yet: its grains' vx wait.
  Box wrapping = box;
  if (!box.sheared && box.xy != 0.0 && with_vx) wrapping.periodic[1] = false;
  std::size_t moved = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 r{x[k], y[k], frame.dim == 3 ? z[k] : box.lo[2] + 0.5 * box.length(2)};
    const Vec3 s = box.to_fractional(r);
    bool outside_any = false;
    for (int a = 0; a < frame.dim; ++a) {
      if (s[a] >= 0.0 && s[a] < 1.0) continue;
      outside_any = true;
      const double outside = (s[a] < 0.0 ? -s[a] : s[a] - 1.0) * depth[a];
      // A grain overlapping a wall sits past the file's box by up to its radius; where the radius
      // is not given, a file's own box may still be the walls' (a grain's centre 5% of the box
      // beyond), a box given is not.
      const bool has_radius = with_radius && std::isfinite(radius[k]);
      const double tolerance = (has_radius ? radius[k] : strict ? 0.0 : 0.05 * depth[a]) + 1e-9 * depth[a];
      if ((strict || !box.periodic[a]) && outside > tolerance) {
        throw Error(grain_name(frame, k) + " is at " + kAxes[a] + " = " + format_number(r[a]) + ", outside the " +
                    (strict ? "box given" : "box") + " (" + kAxes[a] + " from " + format_number(box.lo[a]) + " to " +
                    format_number(box.hi(a)) + (box.periodic[a] ? "" : ", not periodic") + ") by " +
                    format_number(outside) +
                    (has_radius ? ", more than its radius"
                     : strict   ? ""
                                : ", more than 5% of the box"));
      }
    }
    if (!outside_any) continue;
    const auto image = wrapping.wrap(r);
    if (image == std::array<int, 3>{0, 0, 0}) continue;
    if (with_vx && box.sheared) vx[k] += box.image_vx(-image[1]);
    x[k] = r[0], y[k] = r[1];
    if (frame.dim == 3) z[k] = r[2];
    ++moved;
  }
  return moved;
}

}  // namespace kin

#include "lammps_dump_columns.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "kin/error.hpp"
#include "kin/name_index.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

namespace {

bool is_integer_column(std::string_view name) {
  static constexpr std::array<std::string_view, 8> names = {"id", "type", "mol", "proc", "procp1", "ix", "iy", "iz"};
  return std::find(names.begin(), names.end(), name) != names.end();
}

// LAMMPS's numeric per-atom attributes (dump custom's list) and its computes, fixes, variables
// and custom properties: a bad value there is an error, never a text column.
bool is_numeric_attribute(std::string_view name) {
  static constexpr std::array<std::string_view, 38> names = {
      "mass",    "x",       "y",   "z",   "xs",     "ys",       "zs",          "xu",     "yu",     "zu",
      "xsu",     "ysu",     "zsu", "vx",  "vy",     "vz",       "fx",          "fy",     "fz",     "q",
      "mux",     "muy",     "muz", "mu",  "radius", "diameter", "omegax",      "omegay", "omegaz", "angmomx",
      "angmomy", "angmomz", "tqx", "tqy", "tqz",    "heatflow", "temperature", "density"};
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  for (const std::string_view prefix : {"c_", "f_", "v_", "d_", "i_", "d2_", "i2_"}) {
    if (name.substr(0, prefix.size()) == prefix) return true;
  }
  return false;
}

// The position columns of each style, in order of preference: wrapped Cartesian coordinates
// are taken as they are; the others are converted.
struct PositionStyle {
  DumpLayout::Position position;
  std::array<std::string_view, 3> names;
};
constexpr std::array<PositionStyle, 4> kPositionStyles = {{
    {DumpLayout::Position::Wrapped, {"x", "y", "z"}},
    {DumpLayout::Position::Scaled, {"xs", "ys", "zs"}},
    {DumpLayout::Position::Unwrapped, {"xu", "yu", "zu"}},
    {DumpLayout::Position::ScaledUnwrapped, {"xsu", "ysu", "zsu"}},
}};

}  // namespace

DumpLayout DumpLayout::parse(const std::string& columns, LineReader& where, const Reader& reader) {
  DumpLayout layout;
  // The first row's fields, to tell text columns from numbers.
  std::vector<std::string_view> first_row;
  std::string_view peeked;
  if (where.peek(peeked) && peeked.substr(0, 5) != "ITEM:") first_row = split_fields(peeked);
  const auto names = split_fields(columns);
  if (names.empty()) where.fail("ITEM: ATOMS names no columns");
  const auto same = [](std::string_view n) { return n; };
  NameIndex index;
  for (const auto name : names) {
    if (index.find(names, same, name)) where.fail("column '" + std::string(name) + "' is named twice in ITEM: ATOMS");
    index.add(names, same);
  }
  auto has = [&](std::string_view n) { return index.find(names, same, n).has_value(); };
  const PositionStyle* style = nullptr;
  for (const auto& s : kPositionStyles) {
    if (has(s.names[0]) && has(s.names[1])) {
      style = &s;
      break;
    }
  }
  if (style != nullptr) {
    layout.has_position_ = true;
    layout.position_ = style->position;
    layout.has_z_ = has(style->names[2]);
  }
  const bool has_radius = has("radius");
  layout.slots_.reserve(names.size());
  for (const auto name : names) {
    Slot f{std::string(name), std::string(name), SlotKind::Real};
    if (is_integer_column(name)) {
      f.kind = SlotKind::Integer;
    } else if (name == "element" || (!is_numeric_attribute(name) && layout.slots_.size() < first_row.size() &&
                                     !parse_double(first_row[layout.slots_.size()]))) {
      f.kind = SlotKind::Text;
    } else if (name == "diameter" && !has_radius) {
      f.column = "radius";
      f.kind = SlotKind::Half;
    } else if (style != nullptr) {
      for (int a = 0; a < 3; ++a) {
        if (name == style->names[a]) f.column = std::string(1, "xyz"[a]);
      }
    }
    if (f.column != "vz" && !reader.keeps(f.column)) f.kind = SlotKind::Skip;
    layout.slots_.push_back(std::move(f));
  }
  return layout;
}

void DumpLayout::read_atoms(LineReader& in, std::size_t n, Frame& frame, int forced, int& decided) const {
  const std::int64_t first_line = in.line_number() + 1;
  read_rows(in, n, slots_, frame,
            {"ATOMS line", "an ATOMS line (" + std::to_string(n) + " atoms in the frame)", "NUMBER OF ATOMS",
             [](std::string_view line) { return line.substr(0, 5) == "ITEM:"; }});

  // Scaled and unwrapped coordinates become wrapped Cartesian ones.
  if (has_position_) {
    auto x = frame.real("x");
    auto y = frame.real("y");
    std::span<double> z = has_z_ ? frame.real("z") : std::span<double>();
    const bool scaled = position_ == Position::Scaled || position_ == Position::ScaledUnwrapped;
    const bool unwrapped = position_ == Position::Unwrapped || position_ == Position::ScaledUnwrapped;
    if (scaled || unwrapped) {
      for (std::size_t i = 0; i < n; ++i) {
        Vec3 r{x[i], y[i], has_z_ ? z[i] : 0.0};
        if (scaled) {
          if (!has_z_) r[2] = 0.5;  // mid-plane of a 2D box
          r = frame.box.from_fractional(r);
        }
        frame.box.wrap(r);
        x[i] = r[0];
        y[i] = r[1];
        if (has_z_) z[i] = r[2];
      }
    }
  }
  if (!has_position_) return;

  // The first atom whose z or vz is not exactly 0 (a 2D run writes them all 0), if any.
  std::optional<std::size_t> off_plane;
  const char* off_column = "z";
  if (has_z_) {
    const auto z = frame.real("z");
    const auto vz = frame.has("vz") ? frame.real("vz") : std::span<const double>();
    for (std::size_t i = 0; i < n && !off_plane; ++i) {
      if (z[i] != 0.0) off_plane = i;
      if (!off_plane && !vz.empty() && vz[i] != 0.0) {
        off_plane = i;
        off_column = "vz";
      }
    }
  }
  const bool planar = !has_z_ || (!off_plane && n > 0);
  if (forced == 3 && !has_z_) in.fail("--dim 3, but the ATOMS lines have no z column");
  if (forced == 2 && off_plane) {
    in.fail_at(first_line + static_cast<std::int64_t>(*off_plane),
               std::string("--dim 2, but ") + off_column + " is not 0 here");
  }
  if (forced == 0 && decided == 0 && (n > 0 || !has_z_)) decided = planar ? 2 : 3;
  if (forced == 0 && decided == 2 && off_plane) {
    in.fail_at(first_line + static_cast<std::int64_t>(*off_plane),
               std::string(off_column) +
                   " is not 0 here, but the first frame was 2D (every z and vz 0): if the run is 3D, say so with "
                   "--dim 3");
  }
  const int dim = forced != 0 ? forced : decided != 0 ? decided : 3;
  if (dim == 2) {
    frame.dim = 2;
    if (frame.has("z")) frame.remove("z");
    if (frame.has("vz")) frame.remove("vz");
  }
}

}  // namespace kin::formats

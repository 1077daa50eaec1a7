#include "common/units.hpp"

#include <cmath>

#include "common/frames.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

namespace {

enum class Dimension { Velocity, Rate, Length, None };

std::optional<Dimension> dimension_of(const std::string& c) {
  auto starts = [&](const char* p) { return c.rfind(p, 0) == 0; };
  if (c == "vx" || c == "vy" || c == "vz" || c == "dvx" || c == "dvy" || c == "dvz") return Dimension::Velocity;
  if (c == "eps_s" || c == "w" || c == "eps_v") return Dimension::Rate;
  if (c == "omegax" || c == "omegay" || c == "omegaz") return Dimension::Rate;  // angular velocities
  if (c.size() == 3 && (starts("L") || starts("D") || starts("W"))) return Dimension::Rate;
  if (c == "x" || c == "y" || c == "z" || c == "rx" || c == "ry" || c == "rz" || c == "r" || c == "radius") {
    return Dimension::Length;
  }
  if (c == "neighbours" || c == "frame" || c == "i" || c == "j" || c == "id" || c == "type") return Dimension::None;
  return std::nullopt;
}

double needed(std::optional<double> option, const Frame& frame, const char* key, const char* flag) {
  if (option) return *option;
  if (const auto v = frame.meta.number(key)) {
    if (!(*v > 0.0) || !std::isfinite(*v)) {
      throw Error(std::string("inertial units need a positive ") + key + ", and the frame's metadata says " +
                  format_number(*v) + ": give " + flag);
    }
    return *v;
  }
  throw Error(std::string("inertial units need the ") + key + ": give " + flag + " or put " + key +
              " in the frames' metadata");
}

}  // namespace

void add_unit_options(CLI::App& app, UnitOptions& o) {
  app.add_option("--units", o.system,
                 "raw (as in the input) or inertial: velocities in d/t_i, rates in 1/t_i, "
                 "t_i = d sqrt(rho/P)")
      ->check(CLI::IsMember({"raw", "inertial"}));
  app.add_option("--diameter", o.diameter, "Mean grain diameter d (default: from the radius column or metadata)")
      ->check(positive());
  app.add_option("--density", o.density, "Grain density rho for inertial units (default: metadata 'density')")
      ->check(positive());
  app.add_option("--pressure", o.pressure, "Pressure P for inertial units (default: metadata 'pressure')")
      ->check(positive());
}

double unit_factor(const UnitOptions& o, const Frame& frame, const std::string& column) {
  if (o.system == "raw") return 1.0;
  const auto dim = dimension_of(column);
  if (!dim) throw Error("column '" + column + "' has no known dimension for --units inertial");
  if (*dim == Dimension::None) return 1.0;
  const double d = resolve_diameter(frame, o.diameter);
  if (*dim == Dimension::Length) return 1.0 / d;
  const double t_i = d * std::sqrt(needed(o.density, frame, "density", "--density") /
                                   needed(o.pressure, frame, "pressure", "--pressure"));
  return *dim == Dimension::Velocity ? t_i / d : t_i;
}

std::string unit_scales(const UnitOptions& o) {
  if (o.system != "inertial") return "";
  const auto from = [](const std::optional<double>& v) { return v ? format_number(*v) : std::string("frames"); };
  return "d=" + from(o.diameter) + " rho=" + from(o.density) + " P=" + from(o.pressure);
}

}  // namespace kin::tools

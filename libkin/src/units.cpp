#include "kin/units.hpp"

#include <cmath>

#include "kin/defaults.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

double needed(std::optional<double> given, const Frame& frame, const char* key, const char* flag) {
  if (given) return *given;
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

double unit_factor(const Units& u, const Frame& frame, const std::string& column) {
  if (u.system == "raw") return 1.0;
  const auto dim = dimension_of(column);
  if (!dim) throw Error("column '" + column + "' has no known dimension for --units inertial");
  if (*dim == Dimension::None) return 1.0;
  const double d = resolve_diameter(frame, u.diameter).value;
  if (*dim == Dimension::Length) return 1.0 / d;
  const double t_i = d * std::sqrt(needed(u.density, frame, "density", "--density") /
                                   needed(u.pressure, frame, "pressure", "--pressure"));
  return *dim == Dimension::Velocity ? t_i / d : t_i;
}

std::string unit_scales(const Units& u) {
  if (u.system != "inertial") return "";
  const auto from = [](const std::optional<double>& v) { return v ? format_number(*v) : std::string("frames"); };
  return "d=" + from(u.diameter) + " rho=" + from(u.density) + " P=" + from(u.pressure);
}

}  // namespace kin

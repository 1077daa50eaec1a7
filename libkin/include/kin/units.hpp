#pragma once
// Units of a column's values. Raw: as in the input. Inertial: lengths in d, times in
// t_i = d sqrt(rho / P), so velocities in d / t_i and rates in 1 / t_i; d, rho and P are the
// values given, else the frame's (radius column or mean_diameter, density and pressure metadata).
#include <optional>
#include <string>

#include "kin/frame.hpp"

namespace kin {

struct Units {
  std::string system = "raw";  // "raw" or "inertial"
  std::optional<double> diameter, density, pressure;
};

// What a column measures, by its name in kin's conventions (DESIGN.md's column names):
// nullopt for a name kin does not know.
enum class Dimension { Velocity, Rate, Length, None };
std::optional<Dimension> dimension_of(const std::string& column);

// The factor a column's values are multiplied by: 1 in raw units; in inertial units t_i / d
// for velocities (v*, dv*), t_i for rates (L.., D.., W.., eps_s, w, eps_v, omega*), 1 / d for lengths
// (x y z r*), 1 for counts. Throws naming the column when its dimension is unknown, and when
// d, rho or P cannot be found.
double unit_factor(const Units& units, const Frame& frame, const std::string& column);

// Where inertial units take d, rho and P from ("d=1 rho=frames P=4": a value given, or the
// frames' own), for a table's unit_scales= that parts must share to merge; "" in raw units.
std::string unit_scales(const Units& units);

}  // namespace kin

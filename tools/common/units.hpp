#pragma once
// --units raw|inertial. Inertial units: lengths in d, times in t_i = d sqrt(rho / P), so
// velocities in d / t_i and rates in 1 / t_i; d, rho and P come from --diameter/--density/
// --pressure, else the frame (radius column or mean_diameter, density and pressure metadata).
#include <optional>
#include <string>

#include "common/cli.hpp"
#include "kin/frame.hpp"

namespace kin::tools {

struct UnitOptions {
  std::string system = "raw";
  std::optional<double> diameter, density, pressure;
};
void add_unit_options(CLI::App& app, UnitOptions& options);

// The factor a column's values are multiplied by: 1 in raw units; in inertial units t_i / d
// for velocities (v*, dv*), t_i for rates (L.., D.., W.., eps_s, w, eps_v, omega*), 1 / d for lengths
// (x y z r*), 1 for counts. Throws naming the column when its dimension is unknown, and when
// d, rho or P cannot be found.
double unit_factor(const UnitOptions& options, const Frame& frame, const std::string& column);

// Where inertial units take d, rho and P from ("d=1 rho=frames P=4": an option's value, or the
// frames' own), for a table's unit_scales= that parts must share to merge; "" in raw units.
std::string unit_scales(const UnitOptions& options);

}  // namespace kin::tools

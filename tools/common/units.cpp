#include "common/units.hpp"

namespace kin::tools {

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

}  // namespace kin::tools

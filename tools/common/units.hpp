#pragma once
// --units raw|inertial, --diameter, --density, --pressure: the options of kin::Units.
#include "common/cli.hpp"
#include "kin/units.hpp"

namespace kin::tools {

using UnitOptions = kin::Units;
void add_unit_options(CLI::App& app, UnitOptions& options);

}  // namespace kin::tools

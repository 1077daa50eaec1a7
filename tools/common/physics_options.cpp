#include "common/physics_options.hpp"

#include <cmath>

#include "kin/defaults.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

void add_shear_rate_option(CLI::App& app, ShearRateOption& option) {
  app.add_option("--gdot", option.value,
                 "Shear rate: a number, or 'auto' for a least-squares fit of vx against y in each frame; "
                 "default: the frame's Lees-Edwards shear rate (shear_rate in extended XYZ and H5MD). Where the "
                 "frames carry a rate it stays theirs (the run's images): another one given is the subtracted "
                 "flow's alone (recorded as affine_shear_rate), and a tool that only images grains refuses it; "
                 "where they carry none (a LAMMPS dump) it becomes the box's")
      ->type_name("RATE|auto");
}

double resolve_shear_rate(Frame& frame, ShearRateOption& option, bool required, ShearRateUse use) {
  ShearRateChoice choice{.given = std::nullopt, .fit = false, .required = required, .use = use};
  if (option.value == "auto") {
    choice.fit = true;
  } else if (!option.value.empty()) {
    const auto v = parse_double(option.value);
    if (!v || !std::isfinite(*v)) {
      throw CLI::ValidationError("--gdot", "'" + option.value + "' is neither a finite number nor 'auto'");
    }
    choice.given = *v;
  }
  const Resolved rate = kin::resolve_shear_rate(frame, choice);
  if (!option.said.exchange(true)) info("shear rate: " + rate.source);
  return rate.value;
}

void add_diameter_option(CLI::App& app, std::optional<double>& diameter) {
  app.add_option("--diameter", diameter, "Mean grain diameter d (default: from the radius column or metadata)")
      ->check(positive());
}

void add_neighbour_options(CLI::App& app, NeighbourOptions& o) {
  app.add_option("--cutoff", o.cutoff, "Neighbour distance (default: 2 d, d the mean diameter)")->check(positive());
  add_diameter_option(app, o.diameter);
}

double resolve_cutoff(const Frame& frame, const NeighbourOptions& o) {
  return kin::resolve_cutoff(frame, o.cutoff, o.diameter).value;
}

std::string describe_cutoff(const Frame& frame, const NeighbourOptions& o) {
  return "cutoff " + kin::resolve_cutoff(frame, o.cutoff, o.diameter).source;
}

double resolve_diameter(const Frame& frame, std::optional<double> option) {
  return kin::resolve_diameter(frame, option).value;
}

void require_column(const Frame& frame, const std::string& name, const FrameInput&) {
  if (frame.has(name)) return;
  throw Error("no column '" + name + "'");
}

void add_fit_conditioning_options(CLI::App& app, int& min_neighbours, double& min_eigen_ratio, int fewest,
                                  const std::string& neighbours_help, const std::string& matrix) {
  auto* n = app.add_option("--min-neighbours", min_neighbours, neighbours_help)->check(integer_range(fewest, 1000000));
  if (min_neighbours > 0) n->capture_default_str();
  app.add_option("--min-eigen-ratio", min_eigen_ratio,
                 "Smallest/largest eigenvalue of " + matrix + " below which a grain gets NaN")
      ->capture_default_str()
      ->check(in_range(0.0, 1.0));
}

}  // namespace kin::tools

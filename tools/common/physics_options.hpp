#pragma once
// The physical options several tools take (--gdot, --diameter, --cutoff): kin/defaults.hpp
// resolves them; these declare them and say once on stderr what was used.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/input_options.hpp"
#include "kin/defaults.hpp"
#include "kin/frame.hpp"

namespace kin::tools {

// --gdot VALUE|auto: the shear rate, else the frame's Lees-Edwards shear rate, as
// kin::resolve_shear_rate takes it for the use (the flow subtracted, or the images only); says
// once on stderr where it came from. Throws when none is known and the box is tilted or required
// is set.
struct ShearRateOption {
  std::string value;  // "", a number, or "auto"
  std::atomic<bool> said = false;
};
void add_shear_rate_option(CLI::App& app, ShearRateOption& option);
double resolve_shear_rate(Frame& frame, ShearRateOption& option, bool required, ShearRateUse use);

// --diameter D: the mean grain diameter when the frame has no radius column nor
// mean_diameter metadata. Returns the one to use; throws naming the options when unknown.
double resolve_diameter(const Frame& frame, std::optional<double> option);

// --diameter D, for the tools that measure lengths in d (resolve_diameter gives the one to use).
void add_diameter_option(CLI::App& app, std::optional<double>& diameter);

// --cutoff and --diameter of the tools that look at neighbours: the cutoff, else 2 d.
struct NeighbourOptions {
  std::optional<double> cutoff;
  std::optional<double> diameter;
};
void add_neighbour_options(CLI::App& app, NeighbourOptions& options);
double resolve_cutoff(const Frame& frame, const NeighbourOptions& options);
// What resolve_cutoff and resolve_diameter chose and from where, for -v: "cutoff 2 (2 d), d = 1
// (the mean of the radius column)".
std::string describe_cutoff(const Frame& frame, const NeighbourOptions& options);

// --min-neighbours (at least `fewest`; its default shown unless it is 0, "decided per frame")
// and --min-eigen-ratio of the least-squares fits over a grain's neighbours (kin-gradient,
// kin-strain): below either, the grain gets NaN; `matrix` names what the ratio is taken of.
void add_fit_conditioning_options(CLI::App& app, int& min_neighbours, double& min_eigen_ratio, int fewest,
                                  const std::string& neighbours_help, const std::string& matrix);

// Throws "no column 'NAME'" unless the frame has the column (the frame loops say where).
void require_column(const Frame& frame, const std::string& name, const FrameInput& input);

}  // namespace kin::tools

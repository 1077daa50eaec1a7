#pragma once
// The physics defaults every analysis resolves the same way, with where each value came from
// (tools say it on stderr; a library user may log it): the mean diameter d, the neighbour
// cutoff, and the shear rate of the affine flow.
#include <optional>
#include <string>

#include "kin/frame.hpp"

namespace kin {

struct Resolved {
  double value = 0.0;
  std::string source;  // "given", "the mean of the radius column", ...
};

// d: the value given, else twice the mean of the radius column, else the mean_diameter
// metadata. Throws kin::Error saying what is missing (and "give --diameter D").
Resolved resolve_diameter(const Frame& frame, std::optional<double> given);

// The neighbour distance: the cutoff given, else 2 d (d as resolve_diameter finds it).
Resolved resolve_cutoff(const Frame& frame, std::optional<double> cutoff, std::optional<double> diameter);

// The shear rate of the affine flow: the rate given, else (fit) a least-squares fit of vx
// against y, else the frame's Lees-Edwards shear rate, else 0 for a box neither tilted nor
// `required` to have one (throws otherwise). Sets the box's shear rate to it when one was given
// or fitted or the frame had one, and requires the shear axes kin's geometry takes (flow x,
// gradient y).
struct ShearRateChoice {
  std::optional<double> given;
  bool fit = false;
  bool required = false;
};
Resolved resolve_shear_rate(Frame& frame, const ShearRateChoice& choice);

}  // namespace kin

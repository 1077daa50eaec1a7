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

// What an analysis takes the shear rate for: the affine flow it subtracts (kin-nonaffine's dvx;
// the affine part of a displacement, kin-msd and kin-strain), or only the Lees-Edwards images of
// grains across y (kin-gradient, kin-pairs: relative velocities through the images).
enum class ShearRateUse { Flow, Images };

// The shear rate of an analysis (DESIGN.md, "Affine flow"). Where the frame carries a
// Lees-Edwards rate (the run's, a fact of the data) it stays the box's whatever is asked: a rate
// given or fitted that differs from it is the flow's alone, recorded in the frame's metadata
// affine_shear_rate (kin/affine.hpp) and said in the source; for Images use a rate that
// contradicts it, or a fit, is refused naming both. Where the frame carries none (a LAMMPS dump,
// YADE's files) the rate given or fitted becomes the box's (and the grains left outside the y
// faces of a tilted box are placed in it, their vx following the images), else it is 0 for a box
// neither tilted nor `required` to have one (throws otherwise). Requires the shear axes kin's
// geometry takes (flow x, gradient y). Returns the rate the use takes, and where it came from.
struct ShearRateChoice {
  std::optional<double> given;
  bool fit = false;
  bool required = false;
  ShearRateUse use = ShearRateUse::Flow;
};
Resolved resolve_shear_rate(Frame& frame, const ShearRateChoice& choice);

}  // namespace kin

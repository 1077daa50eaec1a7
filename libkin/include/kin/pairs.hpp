#pragma once
// The neighbour pairs of a frame as a frame of their own, one pair a row, so that any frame
// statistic takes pair quantities (the paper's pair relative velocities v^ij, Fig. 2) as it
// takes grain ones.
#include <optional>

#include "kin/frame.hpp"

namespace kin {

// Every pair closer than cutoff (centre distance), once, i < j in index order: columns i, j
// (ids when the frame has them, else indices from 0), the separation r^ij = r_j - r_i (rx ry
// [rz] r) and the relative velocity v^ij = v_j - v_i (dvx dvy [dvz]) with the Lees-Edwards
// image velocity of j. The metadata: mean_diameter (the diameter given, else the frame's, when
// known: inertial units take d from it), and the frame's density, pressure and inertial_number.
// The box is the frame's. Throws as find_pairs does.
Frame pair_frame(const Frame& frame, double cutoff, std::optional<double> diameter = std::nullopt);

}  // namespace kin

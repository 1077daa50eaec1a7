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
// image velocity of j. The metadata: rows=pairs, cutoff, pairs_shear_rate (the images' rate: the
// box's Lees-Edwards rate, 0 when it is not sheared), so that a statistic of the pairs knows what
// its rows are (kin::pair_rows); mean_diameter (the diameter given, else the frame's, when known:
// inertial units take d from it), and the frame's density, pressure and inertial_number. The box
// is the frame's. Throws as find_pairs does.
Frame pair_frame(const Frame& frame, double cutoff, std::optional<double> diameter = std::nullopt);

// What a frame's rows are, as its metadata rows says: "grains" (the default) or "pairs"; and for
// pairs the cutoff and the images' shear rate they were found with ("?" where a table lacks them).
struct PairRows {
  std::string rows = "grains";
  std::string cutoff, shear_rate;
};
PairRows pair_rows(const Frame& frame);
// The metadata pair_frame sets (a tool writing pairs as a table writes the same).
void set_pair_rows(Metadata& meta, const Frame& frame, double cutoff);

}  // namespace kin

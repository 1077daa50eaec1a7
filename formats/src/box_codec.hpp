#pragma once
// Box arithmetic shared by the format backends, so that each file stores a box that its
// reader turns back into the same bits.
#include <functional>

#include "kin/box.hpp"

namespace kin::formats {

// The value b closest to `start` (within a few ulps) for which decode(b) == target, so that a
// writer can store an encoded box (a bounding box, an edge length) that decodes exactly.
// Returns start when no such neighbour exists.
double encode_exactly(double start, double target, const std::function<double(double)>& decode);

// The edge length L closest to hi - lo for which lo + L reads back as hi, when there is one
// (LAMMPS files hold lo and hi; kin's box holds lo and L).
double edge_length(double lo, double hi);

// A 2D frame's box has no z extent of its own: readers set z to [-0.5, 0.5] (LAMMPS's
// default for 2D), periodic, untilted, so that every format gives the same 2D box.
void normalise_2d(Box& box);

}  // namespace kin::formats

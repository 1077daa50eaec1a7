#pragma once
// Box arithmetic shared by the format backends, so that each file stores a box that its
// reader turns back into the same bits.
#include <functional>

#include "kin/box.hpp"
#include "kin/frame.hpp"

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

// For a file that holds no box: a non-periodic box around the frame's points (an edge of
// length 1 where they all lie in one plane), so that no analysis sees images that are not there.
void box_around_points(Frame& frame);

// The note a reader gives when it made that box.
inline constexpr const char* kBoxAroundPoints = "a non-periodic box around the points, positions as written";

}  // namespace kin::formats

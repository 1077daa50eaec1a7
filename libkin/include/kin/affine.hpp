#pragma once
// The affine (mean) flow of plane shear and the velocity fluctuations about it.
//   u_x(y) = u0 + shear_rate * (y - y_c),  y_c the box centre,
//   u0 = <vx - shear_rate * (y - y_c)>  the frame's streaming velocity;
//   dvx = vx - u_x(y),  dvy = vy - <vy>  (3D: dvz = vz - <vz>).
// u0 is not <vx>: the grains' mean y is off the box centre by a fraction of a grain in any
// finite packing, and <vx> then carries shear_rate times that offset into every dvx. With u0
// as above every component of the fluctuation has zero mean in each frame, and a pure shear
// flow gives dvx = dvy = 0 exactly (up to round-off).
// NaN rule: a grain whose velocity component is NaN takes no part in that component's mean
// and gets NaN there.
#include <optional>
#include <string_view>

#include "kin/frame.hpp"

namespace kin {

// The box's Lees-Edwards rate is the run's boundary condition, a fact of the data; the mean flow
// an analysis subtracts is its choice (DESIGN.md). Where the two differ the frame records the
// flow's rate under this key (kin::resolve_shear_rate sets it), and what follows grains through
// time takes the flow from it.
inline constexpr std::string_view kAffineShearRateKey = "affine_shear_rate";
// The shear rate of the frame's affine flow: its affine_shear_rate, else the box's Lees-Edwards
// rate (0 for a box that is not sheared). Throws kin::Error for a value that is not a finite
// number.
double affine_shear_rate(const Frame& frame);

// Least-squares slope of vx against y over the frame's grains whose vx is not NaN (the shear
// rate a user would fit by hand). Throws kin::Error with fewer than two such grains or when
// their y has no spread.
double fit_shear_rate(const Frame& frame);

// Adds dvx, dvy (and dvz in 3D) to the frame for the given shear rate.
void add_nonaffine_velocities(Frame& frame, double shear_rate);

}  // namespace kin

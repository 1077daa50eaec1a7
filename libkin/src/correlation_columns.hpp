#pragma once
// C(D) along y by columns (libkin's private part of CorrelationAlongY): every separation of one
// grain at once.
//
// The points where grain i's field is taken, p_k = r_i + D_k y, lie on one line along y. So
// the grains within reach of any of them are gathered once, from columns along y (the grains
// binned by x and z, sorted by y in each), and each such grain j adds to the separations whose
// point it is within reach of (|r_j - p_k|^2 = dxz^2 + (dy - D_k)^2 < reach^2, a run of
// consecutive k). For separations in equal steps h the weights along the run follow from one
// another, w_{k+1} = w_k rho_k with rho_k = exp((2 h t_k - h^2)/l^2) and rho_{k+1} = rho_k
// exp(-2 h^2 / l^2) (t_k = dy - D_k): two exponentials a grain instead of one a separation,
// re-seeded every 16 steps so that the rounding stays that of a few products (the test against
// a brute-force sum holds the correlation to 1e-12).
#include <cstddef>
#include <span>
#include <vector>

#include "kin/box.hpp"

namespace kin::detail {

// The field at every separation of every grain i: contribution[i * K + k] = v_i * field_k
// (0 where no grain is within reach), for a box periodic along every axis (the caller refuses
// others). False, with nothing written, where the box is not one this path handles (a tilt yz,
// too few columns across, separations not ascending): the caller then gathers each
// separation's grains on its own.
bool correlation_by_columns(const Box& box, int dim, const std::vector<Vec3>& r, const std::vector<double>& v,
                            std::span<const double> deltas, double width, double reach,
                            std::vector<double>& contribution);

}  // namespace kin::detail

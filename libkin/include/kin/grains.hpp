#pragma once
// Grain-level facts a frame may hold or imply.
#include <optional>

#include "kin/frame.hpp"

namespace kin {

// The mean diameter d: twice the mean radius column, else the mean_diameter metadata;
// nullopt when the frame says neither.
std::optional<double> mean_diameter(const Frame& frame);

// v_j - v_i for a pair of the neighbour list, with the Lees-Edwards image velocity of j.
struct NeighbourPair;
Vec3 pair_velocity(const Frame& frame, const NeighbourPair& pair);

}  // namespace kin

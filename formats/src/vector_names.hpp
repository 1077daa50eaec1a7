#pragma once
// Names of vector-valued file properties against kin columns, shared by extxyz and H5MD:
// pos/position -> x y z, velo/velocity -> vx vy vz, forces/force -> fx fy fz,
// image -> ix iy iz, any other vector of up to 3 -> namex namey namez (as LAMMPS names
// omegax), longer vectors name[1..n]; scalars keep their name.
#include <string>
#include <vector>

namespace kin::formats {

std::vector<std::string> column_names(const std::string& property, int count);

// The inverse for a 3-vector written by kin: the property whose components are
// prefix+"x", prefix+"y", prefix+"z" ("" -> pos, "v" -> velo, "f" -> forces, else prefix).
std::string vector_property(const std::string& prefix);

// Whether columns name+"x" name+"y" name+"z" would be a tensor's row, not a vector: a prefix
// that ends in an axis letter (Lxx Lxy Lxz are L's first row: written as nine scalars Lxx ...
// Lzz, as users and ParaView read them, not as vectors named Lx, Dx).
bool tensor_row(const std::string& x_component);

}  // namespace kin::formats

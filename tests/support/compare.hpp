#pragma once
// Frame comparison for files that hold a box as LAMMPS does (lo/hi, bounding box): kin's box
// holds lo and edge lengths, and where LAMMPS's arithmetic cannot give back the same bits,
// lo and the lengths may move by one ulp of the numbers in the header (a bounding-box bound
// is lo plus tilts, so its ulp can be several of lo's). Everything else must be bit-identical.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kin/frame.hpp"
#include "support/print.hpp"

namespace kin::test {

// One ulp of the largest number in the header for this axis.
inline double header_ulp(const Box& b, int axis) {
  const double scale = std::abs(b.lo[axis]) + std::abs(b.hi(axis)) + std::abs(b.xy) + std::abs(b.xz) + std::abs(b.yz);
  return 2.0 * std::numeric_limits<double>::epsilon() * scale;
}

inline ::testing::AssertionResult same_but_box_ulp(const Frame& a, const Frame& b) {
  Frame c = b;
  for (int k = 0; k < 3; ++k) {
    const double tol = header_ulp(a.box, k);
    if (std::abs(a.box.lengths[k] - b.box.lengths[k]) > tol || std::abs(a.box.lo[k] - b.box.lo[k]) > tol) {
      return ::testing::AssertionFailure() << "box differs by more than an ulp on axis " << k << ": "
                                           << ::testing::PrintToString(a) << "\n vs " << ::testing::PrintToString(b);
    }
    c.box.lengths[k] = a.box.lengths[k];
    c.box.lo[k] = a.box.lo[k];
  }
  if (a == c) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << ::testing::PrintToString(a) << "\n vs " << ::testing::PrintToString(b);
}

}  // namespace kin::test

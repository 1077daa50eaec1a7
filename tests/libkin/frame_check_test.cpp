// Positions placed in the box (kin::place_in_box): the image of a grain outside is the grain.
#include "kin/frame_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kin/error.hpp"

namespace kin {
namespace {

Frame one_grain(double x, double y, double vx) {
  Frame f;
  f.dim = 2;
  f.box.lengths = {10.0, 8.0, 1.0};
  f.box.periodic = {true, true, false};
  f.box.xy = 2.0;
  f.box.set_shear(0.5);
  f.resize(1);
  f.add_real("x")[0] = x, f.add_real("y")[0] = y, f.add_real("vx")[0] = vx;
  return f;
}

TEST(PlaceInBox, AGrainWholeEdgesAwayComesHomeWithItsImageVelocity) {
  // Two edges a along x and one edge b up: its image is 2a + b back, and moves 0.5 * 8 slower.
  const Frame home = one_grain(3.0, 5.0, 0.25);
  Frame away = one_grain(3.0 + 2 * 10.0 + 2.0, 5.0 + 8.0, 0.25 + 0.5 * 8.0);
  EXPECT_EQ(place_in_box(away), 1u);
  EXPECT_NEAR(away.real("x")[0], home.real("x")[0], 1e-12);
  EXPECT_NEAR(away.real("y")[0], home.real("y")[0], 1e-12);
  EXPECT_NEAR(away.real("vx")[0], home.real("vx")[0], 1e-12);
  Frame inside = home;
  EXPECT_EQ(place_in_box(inside), 0u);
}

TEST(PlaceInBox, AGrainMoreImagesAwayThanAnIntCountsComesHome) {
  // 10^12 edges along x (an image count past int's range was undefined behaviour).
  Frame far = one_grain(3.0 + 1e12 * 10.0, 5.0, 0.25);
  EXPECT_EQ(place_in_box(far), 1u);
  EXPECT_NEAR(far.real("x")[0], 3.0, 1e-3);
  EXPECT_EQ(far.real("y")[0], 5.0);
  EXPECT_EQ(far.real("vx")[0], 0.25);
}

TEST(PlaceInBox, AlongANonPeriodicAxisAGrainPastItsRadiusIsRefused) {
  Frame f = one_grain(3.0, 8.4, 0.0);
  f.box.periodic[1] = false;
  EXPECT_NO_THROW(place_in_box(f));  // (0.4 past a box 8 deep, without radii: within 5%)
  f.add_real("radius")[0] = 0.3;
  EXPECT_THROW(place_in_box(f), Error);
  f.real("radius")[0] = 0.5;
  EXPECT_NO_THROW(place_in_box(f));
  EXPECT_EQ(f.real("y")[0], 8.4);  // (not moved: the axis is not periodic)
}

}  // namespace
}  // namespace kin

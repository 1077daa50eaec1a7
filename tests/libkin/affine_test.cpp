#include "kin/affine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/random_field.hpp"

namespace kin {
namespace {

TEST(Affine, NonaffineVelocitiesRemoveTheShearProfileAndTheMeans) {
  Frame f = test::random_grains(2, 500, 0.2, 8);
  const double gdot = 0.05, yc = f.box.centre()[1];
  auto vx = f.add_real("vx");
  auto vy = f.add_real("vy");
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 0.01);
  std::vector<double> fluct(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    fluct[i] = g(rng);
    vx[i] = 0.3 + gdot * (f.real("y")[i] - yc) + fluct[i];
    vy[i] = -0.2 + fluct[i];
  }
  EXPECT_NEAR(fit_shear_rate(f), gdot, 0.002);
  add_nonaffine_velocities(f, gdot);
  double mean_fluct = 0.0;
  for (const double x : fluct) mean_fluct += x / static_cast<double>(fluct.size());
  // dvx = vx - (u0 + gdot (y - yc)) with u0 = <vx - gdot (y - yc)>: the fluctuation less its mean.
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_NEAR(f.real("dvx")[i], fluct[i] - mean_fluct, 1e-12);
    ASSERT_NEAR(f.real("dvy")[i], fluct[i] - mean_fluct, 1e-12);
  }
}

TEST(Affine, PureShearWithTheGrainsOffCentreHasNoFluctuation) {
  // Every grain in the upper half of the box: their mean y is a quarter of the height above
  // the centre, where <vx> would be gdot Ly/4 (the old u0 gave every dvx -gdot Ly/4).
  Frame f = test::random_grains(2, 400, 0.2, 3);
  const double gdot = 0.1, yc = f.box.centre()[1], ly = f.box.length(1);
  auto y = f.real("y");
  for (double& v : y) v = yc + (v - f.box.lo[1]) / 2.0;
  auto vx = f.add_real("vx");
  auto vy = f.add_real("vy");
  double mean_y = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    vx[i] = 0.7 + gdot * (y[i] - yc);
    vy[i] = -0.2;
    mean_y += (y[i] - yc) / static_cast<double>(f.size());
  }
  ASSERT_GT(gdot * mean_y, 0.1 * gdot * ly);  // the case the old u0 got wrong
  add_nonaffine_velocities(f, gdot);
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_NEAR(f.real("dvx")[i], 0.0, 1e-14) << i;
    ASSERT_NEAR(f.real("dvy")[i], 0.0, 1e-14) << i;
  }
}

TEST(Affine, AGrainWithoutVelocityTakesNoPartInTheMeans) {
  Frame f = test::random_grains(2, 50, 0.2, 5);
  const double yc = f.box.centre()[1];
  auto vx = f.add_real("vx");
  auto vy = f.add_real("vy");
  for (std::size_t i = 0; i < f.size(); ++i) {
    vx[i] = 1.0 + (f.real("y")[i] - yc);
    vy[i] = 2.0;
  }
  vx[7] = vy[7] = std::numeric_limits<double>::quiet_NaN();
  add_nonaffine_velocities(f, 1.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i == 7) {
      EXPECT_TRUE(std::isnan(f.real("dvx")[i]) && std::isnan(f.real("dvy")[i]));
      continue;
    }
    ASSERT_NEAR(f.real("dvx")[i], 0.0, 1e-14);
    ASSERT_NEAR(f.real("dvy")[i], 0.0, 1e-14);
  }
}

}  // namespace
}  // namespace kin

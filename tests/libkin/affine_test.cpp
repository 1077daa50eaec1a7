#include "kin/affine.hpp"

#include <gtest/gtest.h>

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
  // dvx = vx - (<vx> + gdot (y - yc)): the fluctuation less the mean of gdot (y - yc) and of it.
  double mean_y = 0.0;
  for (const double y : f.real("y")) mean_y += (y - yc) / static_cast<double>(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_NEAR(f.real("dvx")[i], fluct[i] - mean_fluct - gdot * mean_y, 1e-12);
    ASSERT_NEAR(f.real("dvy")[i], fluct[i] - mean_fluct, 1e-12);
  }
}

}  // namespace
}  // namespace kin

// Binary collisions against the contact law's closed-form answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kin/sim/simulation.hpp"

namespace kin::sim {
namespace {

struct Outcome {
  double vn_before, vn_after;     // relative normal velocity of the contact (j w.r.t. i)
  double vt_before, vt_after;     // relative tangential velocity of the contact points
  double jn, jn_compressive, jt;  // impulses on j along n (all, and the compressive part) and t
  double jn_magnitude;            // the integral of |F_n|
  double ke_before, ke_after;
  double max_coulomb_excess;  // max over steps of |F_t| - mu max(F_n, 0) (or mu |F_n|, by the cap)
};

// Grain 0 at rest, grain 1 coming at it along -x, spinning so that its contact point slides
// along +y at vt, in a large periodic box without shear; run until they separate.
Outcome collide(const ContactLaw& law, double r0, double r1, double vn, double vt,
                double time_step_fraction = SimulationOptions{}.time_step_fraction) {
  Box box;
  box.lo = {0.0, 0.0, -0.5};
  box.lengths = {40.0, 40.0, 1.0};
  Particles p;
  p.add(1, 20.0, 20.0, r0, 1.0);
  p.add(2, 20.0 + r0 + r1 + 0.05, 20.0, r1, 1.0);
  p.vx[1] = -vn;
  p.omega[1] = -vt / r1;  // the contact point of 1 slides along +y at vt
  SimulationOptions o;
  o.law = law;
  o.time_step_fraction = time_step_fraction;
  Simulation sim(box, p, o);
  // The engine reorders grains as they move: look them up by id.
  auto contact_velocities = [&](double& n_rel, double& t_rel) {
    const Particles& q = sim.particles();
    const std::size_t g0 = sim.index_of(1), g1 = sim.index_of(2);
    const double sx = q.x[g1] - q.x[g0], sy = q.y[g1] - q.y[g0];
    const double d = std::hypot(sx, sy);
    const double nx = sx / d, ny = sy / d;
    const double dvx = q.vx[g1] - q.vx[g0], dvy = q.vy[g1] - q.vy[g0];
    n_rel = dvx * nx + dvy * ny;
    t_rel = -dvx * ny + dvy * nx - (q.omega[g0] * q.radius[g0] + q.omega[g1] * q.radius[g1]);
  };
  auto kinetic = [&] {
    const Particles& q = sim.particles();
    double e = 0.0;
    for (int i = 0; i < 2; ++i) {
      e += 0.5 * q.mass[i] * (q.vx[i] * q.vx[i] + q.vy[i] * q.vy[i]) + 0.5 * q.inertia[i] * q.omega[i] * q.omega[i];
    }
    return e;
  };
  Outcome out{};
  contact_velocities(out.vn_before, out.vt_before);
  out.ke_before = kinetic();
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    sim.step();
    const Particles& q = sim.particles();
    const std::size_t g0 = sim.index_of(1), g1 = sim.index_of(2);
    const double sx = q.x[g1] - q.x[g0], sy = q.y[g1] - q.y[g0];
    const double d = std::hypot(sx, sy), reach = q.radius[g0] + q.radius[g1];
    const double fx = sim.force_x()[g1], fy = sim.force_y()[g1];
    if (fx != 0.0 || fy != 0.0) {  // in contact, or about to be within the step's window
      touched = true;
      const double nx = sx / d, ny = sy / d;
      const double fn = fx * nx + fy * ny, ft = -fx * ny + fy * nx;
      const double cap = law.friction_cap == FrictionCap::magnitude ? std::abs(fn) : std::max(fn, 0.0);
      out.max_coulomb_excess = std::max(out.max_coulomb_excess, std::abs(ft) - law.friction * cap);
      out.jn += fn * sim.time_step();
      out.jn_compressive += std::max(fn, 0.0) * sim.time_step();
      out.jn_magnitude += std::abs(fn) * sim.time_step();
      out.jt += ft * sim.time_step();
    } else if (touched && d > reach + 0.01) {
      break;
    }
  }
  EXPECT_TRUE(touched);
  contact_velocities(out.vn_after, out.vt_after);
  out.ke_after = kinetic();
  return out;
}

TEST(Collision, HeadOnGivesTheRestitutionCoefficient) {
  for (const double e : {0.5, 0.2, 0.9}) {
    for (const auto& radii : {std::pair{0.5, 0.5}, std::pair{0.4, 0.6}}) {
      ContactLaw law;
      law.restitution = e;
      law.friction = 0.5;
      const Outcome o = collide(law, radii.first, radii.second, 1.0, 0.0);
      EXPECT_NEAR(-o.vn_after / o.vn_before, e, 1e-3) << "e=" << e << " radii " << radii.first << "," << radii.second;
      EXPECT_NEAR(std::abs(o.jt), 0.0, 1e-12);
    }
  }
}

// kin-shear --steps-per-contact 25 (half the default steps): the scheme is second order, so the
// error grows fourfold (measured: -7.3e-4 at 50 steps, -3.0e-3 at 25 for e = 0.5, equal disks;
// at most -3.3e-3, e = 0.2), still within 5e-3 of e.
TEST(Collision, HalfTheStepsPerContactStillGiveTheRestitutionTo5e3) {
  for (const double e : {0.5, 0.2, 0.9}) {
    for (const auto& radii : {std::pair{0.5, 0.5}, std::pair{0.4, 0.6}}) {
      ContactLaw law;
      law.restitution = e;
      const Outcome half = collide(law, radii.first, radii.second, 1.0, 0.0, 1.0 / 25.0);
      EXPECT_NEAR(-half.vn_after / half.vn_before, e, 5e-3)
          << "e=" << e << " radii " << radii.first << "," << radii.second;
    }
  }
}

// With the cap on |F_n| (LAMMPS's), friction also acts while the damped normal force pulls at
// the end of the contact: in gross sliding the tangential impulse is mu times the integral of
// |F_n|, more than mu times the compressive impulse by mu times the pull's impulse.
TEST(Collision, ObliqueSlidingWithTheMagnitudeCapTakesMuTimesTheNormalForcesMagnitude) {
  ContactLaw law;
  law.restitution = 0.5;
  law.friction = 0.5;
  law.friction_cap = FrictionCap::magnitude;
  const Outcome o = collide(law, 0.5, 0.5, 1.0, 6.0);
  EXPECT_LE(o.max_coulomb_excess, 1e-9);
  EXPECT_NEAR(-o.jt / o.jn_magnitude, law.friction, 1e-9);
  // The pull is a visible part of a contact at e = 0.5 (measured: 3.3% of the compressive impulse, and the tangential
  // one 3.3% larger).
  EXPECT_GT(o.jn_magnitude / o.jn_compressive - 1.0, 0.01);
  law.friction_cap = FrictionCap::compressive;
  const Outcome c = collide(law, 0.5, 0.5, 1.0, 6.0);
  EXPECT_GT(-o.jt, -c.jt * 1.01);
}

TEST(Collision, ElasticFrictionlessConservesKineticEnergy) {
  ContactLaw law;
  law.restitution = 1.0;
  law.friction = 0.0;
  const Outcome o = collide(law, 0.45, 0.55, 1.0, 0.3);
  EXPECT_NEAR(o.ke_after / o.ke_before, 1.0, 1e-4);
  EXPECT_NEAR(-o.vn_after / o.vn_before, 1.0, 1e-3);
}

// Disks: a tangential impulse J changes the contact points' relative tangential velocity by
// J (1/m0 + 1/m1 + r0^2/I0 + r1^2/I1) = 3 J / m*, the normal one by J / m*. So a collision
// slides throughout when |vt| > 3 mu (1 + e) |vn| and then ends with vt - 3 mu (1 + e) |vn|.
TEST(Collision, ObliqueSlidingSaturatesCoulomb) {
  ContactLaw law;
  law.restitution = 0.5;
  law.friction = 0.5;
  const double vn = 1.0, vt = 6.0;  // 6 > 3 * 0.5 * 1.5 = 2.25: gross sliding
  const double r = 0.5;
  const Outcome o = collide(law, r, r, vn, vt);
  EXPECT_LE(o.max_coulomb_excess, 1e-9);
  // Sliding throughout: the tangential impulse is exactly mu times the compressive normal one.
  EXPECT_NEAR(-o.jt / o.jn_compressive, law.friction, 1e-9);
  const double reduced_mass = 0.5 * std::numbers::pi * r * r;  // of two equal disks, rho = 1
  // The normal rebound is nearly the head-on one (the line of centres turns a little as the
  // grains slide past each other, which is all the tolerance is for).
  EXPECT_NEAR(o.jn / (reduced_mass * vn) - 1.0, law.restitution, 0.02);
  // The textbook outcome with this impulse: the slip drops by 3 J_t / m*.
  EXPECT_NEAR(o.vt_after, vt + 3.0 * o.jt / reduced_mass, 1e-2 * vt);
  EXPECT_NEAR(o.vt_after, vt - 3.0 * law.friction * (1.0 + law.restitution) * vn, 0.03 * vt);
  EXPECT_GT(o.vt_after, 0.0);  // still sliding the same way at the end
}

TEST(Collision, ObliqueStickingStaysInsideTheCone) {
  ContactLaw law;
  law.restitution = 0.5;
  law.friction = 0.5;
  const double vn = 1.0, vt = 0.5;  // well below 2.25: the contact sticks
  const Outcome o = collide(law, 0.5, 0.5, vn, vt);
  EXPECT_LE(o.max_coulomb_excess, 1e-9);
  EXPECT_LT(-o.jt / o.jn_compressive, 0.9 * law.friction);  // friction not mobilised throughout
  // Rigid-body theory: sticking stops the contact points' slip; the tangential spring gives
  // some of it back, reversed, but never more than came in.
  EXPECT_LT(std::abs(o.vt_after), vt);
}

}  // namespace
}  // namespace kin::sim

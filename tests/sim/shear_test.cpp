// The sheared periodic system: conservation, Lees-Edwards images, pressure control, and
// bit-identical runs across thread counts and checkpoints.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "kin/affine.hpp"
#include "kin/error.hpp"
#include "kin/sim/plane_shear.hpp"
#include "kin/sim/simulation.hpp"

namespace kin::sim {
namespace {

PlaneShearParameters small(double inertial) {
  PlaneShearParameters p;
  p.inertial = inertial;
  p.grains = 300;
  p.length = 15.0;
  p.preshear = 1.0;
  p.strain = 0.5;
  p.every = 0.1;
  p.seed = 7;
  return p;
}

// Lab momentum minus the affine flow's, and the y momentum.
std::pair<double, double> nonaffine_momentum(const Simulation& sim) {
  const Particles& p = sim.particles();
  const double gdot = sim.options().shear_rate;
  const double yc = sim.box().lo[1] + 0.5 * sim.box().length(1);
  double px = 0.0, py = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    px += p.mass[i] * (p.vx[i] - gdot * (p.y[i] - yc));
    py += p.mass[i] * p.vy[i];
  }
  return {px, py};
}

TEST(Shear, NonaffineMomentumIsConserved) {
  // A sheared packing at fixed height (the pressure control rescales y, which is not a
  // momentum-conserving move), from a state with contacts.
  const Simulation prepared = loose_packing(small(0.1));
  SimulationOptions o = prepared.options();
  o.control_pressure = false;
  Particles p = prepared.particles();
  // Nonaffine velocities with zero total, so that grains collide and cross the Lees-Edwards
  // faces. (With a net vy the nonaffine x momentum would change at -gdot P_y: the affine
  // velocity at a grain changes as it moves in y.)
  double mass = 0.0, mx = 0.0, my = 0.0;
  std::vector<double> ux(p.size()), uy(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    ux[i] = 0.3 * std::sin(1.7 * static_cast<double>(i));
    uy[i] = 0.3 * std::cos(2.3 * static_cast<double>(i));
    mass += p.mass[i];
    mx += p.mass[i] * ux[i];
    my += p.mass[i] * uy[i];
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] += ux[i] - mx / mass;
    p.vy[i] += uy[i] - my / mass;
  }
  Simulation sim(prepared.box(), p, o);
  const auto [px0, py0] = nonaffine_momentum(sim);
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) scale += p.mass[i] * std::hypot(p.vx[i], p.vy[i]);
  const std::int64_t rebuilds = sim.rebuilds();
  for (int k = 0; k < 4000; ++k) sim.step();
  sim.rebuild();  // wraps every grain back into the box, shifting vx of those that crossed
  EXPECT_GT(sim.rebuilds(), rebuilds + 2);
  const auto [px, py] = nonaffine_momentum(sim);
  EXPECT_NEAR(px, px0, 1e-12 * scale);
  EXPECT_NEAR(py, py0, 1e-12 * scale);
}

Box sheared_box(double tilt) {
  Box box;
  box.lo = {0.0, 0.0, -0.5};
  box.lengths = {10.0, 12.0, 1.0};
  box.xy = tilt;
  box.periodic = {true, true, false};
  return box;
}

TEST(Shear, CrossingTheUpperFaceShiftsXAndVx) {
  const double gdot = 0.5, tilt = 2.5;
  Box box = sheared_box(tilt);
  Particles p;
  p.add(1, 3.0, 11.95, 0.5, 1.0);  // about to leave through the top
  p.add(2, 8.0, 5.0, 0.5, 1.0);
  p.vx[0] = 0.2;
  p.vy[0] = 1.0;
  SimulationOptions o;
  o.shear_rate = gdot;
  Simulation sim(box, p, o);
  while (sim.particles().y[sim.index_of(1)] < 12.0) sim.step();
  std::size_t g = sim.index_of(1);
  const double x = sim.particles().x[g], y = sim.particles().y[g], vx = sim.particles().vx[g];
  const double xy = sim.box().xy;
  sim.rebuild();
  g = sim.index_of(1);
  EXPECT_NEAR(sim.particles().y[g], y - 12.0, 1e-12);
  const double expected_x = std::fmod(x - xy + 20.0, 10.0);
  EXPECT_NEAR(sim.particles().x[g], expected_x, 1e-12);
  EXPECT_NEAR(sim.particles().vx[g], vx - gdot * 12.0, 1e-12);
}

// The same two touching grains, once in the middle of the box and once straddling the
// Lees-Edwards face (j's image above), give the same forces and torques.
TEST(Shear, ContactsAcrossTheFaceActAsInside) {
  const double gdot = 0.3, tilt = -3.7;
  const double dx = 0.62, dy = 0.71;  // i -> j, overlapping (radii 0.5 and 0.45)
  const double vxi = 0.1, vyi = -0.2, vxj = -0.3, vyj = 0.25, wi = 0.7, wj = -0.4;
  auto forces = [&](double xi, double yi, double xj, double yj, double vx_shift) {
    Particles p;
    p.add(1, xi, yi, 0.5, 1.0);
    p.add(2, xj, yj, 0.45, 1.0);
    p.vx = {vxi, vxj + vx_shift};
    p.vy = {vyi, vyj};
    p.omega = {wi, wj};
    SimulationOptions o;
    o.shear_rate = gdot;
    Simulation sim(sheared_box(tilt), p, o);
    const std::size_t a = sim.index_of(1), b = sim.index_of(2);
    return std::array<double, 6>{sim.force_x()[a], sim.force_y()[a], sim.force_x()[b],
                                 sim.force_y()[b], sim.torque()[a],  sim.torque()[b]};
  };
  const auto inside = forces(4.0, 5.0, 4.0 + dx, 5.0 + dy, 0.0);
  // Across: i near the top, j near the bottom; j's image above is at x_j + tilt, y_j + H and
  // moves at vx_j + gdot H, so j itself is where and how fast that image is, less the shift.
  const double xi = 4.0, yi = 11.8;
  const double xj = std::fmod(xi + dx - tilt + 20.0, 10.0), yj = yi + dy - 12.0;
  const auto across = forces(xi, yi, xj, yj, -gdot * 12.0);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(across[k], inside[k], 1e-9 * std::abs(inside[0])) << k;
  EXPECT_GT(std::abs(inside[0]), 1.0);
}

TEST(Shear, PressureControlHoldsTheMeanNormalStress) {
  PlaneShearParameters prm = small(0.1);
  prm.grains = 400;
  prm.length = 20.0;
  prm.preshear = 2.0;
  prm.strain = 4.0;
  prm.every = 0.5;
  PlaneShearRun run(prm);
  double sum = 0.0;
  std::int64_t samples = 0;
  while (!run.done()) {
    if (run.advance()) {
      sum += run.simulation().stress_sum().yy;
      samples += run.simulation().stress_samples();
    }
  }
  EXPECT_NEAR(sum / static_cast<double>(samples), 1.0, 0.02);
}

std::vector<Frame> frames_of(PlaneShearRun& run) {
  std::vector<Frame> out;
  while (!run.done()) {
    if (run.advance()) {
      out.emplace_back();
      run.fill(out.back());
    }
  }
  return out;
}

TEST(Shear, FramesAreIdenticalForOneAndTwoThreads) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  PlaneShearRun one(small(0.05));
  const auto a = frames_of(one);
  omp_set_num_threads(2);
  PlaneShearRun two(small(0.05));
  const auto b = frames_of(two);
  omp_set_num_threads(threads);
  ASSERT_EQ(a.size(), 5u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(a[k] == b[k]) << "frame " << k;
}

TEST(Shear, RestartFromACheckpointContinuesBitForBit) {
  PlaneShearRun whole(small(0.05));
  const auto expected = frames_of(whole);
  PlaneShearRun first(small(0.05));
  std::stringstream checkpoint;
  std::int64_t recorded = 0;
  while (recorded < 2) recorded += first.advance() ? 1 : 0;
  first.save(checkpoint);
  PlaneShearRun resumed = PlaneShearRun::load(checkpoint);
  EXPECT_EQ(resumed.frames_done(), 2);
  const auto rest = frames_of(resumed);
  ASSERT_EQ(rest.size(), expected.size() - 2);
  for (std::size_t k = 0; k < rest.size(); ++k) EXPECT_TRUE(rest[k] == expected[k + 2]) << "frame " << k + 2;
}

TEST(Shear, FramesCarryTheDocumentedColumnsAndMetadata) {
  PlaneShearRun run(small(0.2));
  const auto frames = frames_of(run);
  ASSERT_FALSE(frames.empty());
  const Frame& f = frames.back();
  EXPECT_EQ(f.dim, 2);
  for (const char* c : {"id", "type", "radius", "x", "y", "vx", "vy", "omegaz"}) EXPECT_TRUE(f.has(c)) << c;
  for (const char* k : {"pressure", "density", "strain", "inertial_number", "sigma_xx", "sigma_yy", "sigma_xy",
                        "solid_fraction", "coordination", "mean_diameter"}) {
    EXPECT_TRUE(f.meta.has(k)) << k;
  }
  EXPECT_DOUBLE_EQ(f.box.shear_rate, 0.2);
  EXPECT_NEAR(*f.meta.number("strain"), 1.5, 1e-9);  // preshear 1 + 5 frames of 0.1
  const double phi = *f.meta.number("solid_fraction");
  EXPECT_GT(phi, 0.5);
  EXPECT_LT(phi, 0.9);
  // Every grain inside the box.
  const auto x = f.real("x"), y = f.real("y");
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec3 s = f.box.to_fractional({x[i], y[i], 0.0});
    EXPECT_GE(s[0], 0.0);
    EXPECT_LT(s[0], 1.0);
    EXPECT_GE(s[1], 0.0);
    EXPECT_LT(s[1], 1.0);
  }
}

// Compacting the loose packing rescales y; the flow must stay the affine shear throughout
// (a rescaling that left vx alone would steepen the profile and let the boundary slip).
TEST(Shear, FlowStaysAffineThroughCompaction) {
  PlaneShearParameters prm = small(0.1);
  prm.grains = 600;
  prm.length = 20.0;
  prm.preshear = 0.5;
  prm.strain = 0.2;
  PlaneShearRun run(prm);
  const auto frames = frames_of(run);
  ASSERT_FALSE(frames.empty());
  for (const Frame& f : frames) {
    EXPECT_NEAR(fit_shear_rate(f) / 0.1, 1.0, 0.1) << "strain " << *f.meta.number("strain");
  }
  // and the packing did compact, from solid fraction 0.4
  EXPECT_GT(*frames.back().meta.number("solid_fraction"), 0.6);
}

TEST(Shear, BadParametersAreRefused) {
  PlaneShearParameters p = small(0.1);
  p.inertial = -1.0;
  EXPECT_THROW(p.check(), Error);
  p = small(0.1);
  p.grains = 20;
  EXPECT_THROW(p.check(), Error);
}

}  // namespace
}  // namespace kin::sim

namespace kin::sim {
namespace {

// The frames file's record in a checkpoint reads back exactly, and nothing else reads as one.
TEST(FramesRecord, RoundTripsAndRefusesAnythingElse) {
  const FramesRecord r{123456789012345, 4294967295};
  const auto back = FramesRecord::parse(r.text());
  EXPECT_EQ(back.bytes, r.bytes);
  EXPECT_EQ(back.crc, r.crc);
  for (const char* bad : {"", "frames 12 crc", "frames -1 crc 3", "frames 1 crc 2 more", "frames x crc 2",
                          "bytes 1 crc 2", "frames 1 sum 2"}) {
    EXPECT_THROW(FramesRecord::parse(bad), Error) << bad;
  }
}

}  // namespace
}  // namespace kin::sim

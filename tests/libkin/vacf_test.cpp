// The velocity autocorrelation against a known process: Ornstein-Uhlenbeck velocities (an
// exponential VACF, known D), and Green-Kubo: its integral and kin-msd's D are the same D.
#include "kin/statistics/vacf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kin/error.hpp"
#include "kin/statistics/msd.hpp"
#include "support/parts.hpp"

namespace kin {
namespace {

// Grains whose velocities are OU processes of correlation time tau_c and variance s^2 (exact
// updates: v' = a v + s sqrt(1 - a^2) xi, a = exp(-dt / tau_c)), their positions integrating
// them by the trapezoid rule, in a static periodic box 200 x 200; frames dt = 1 apart. VACF
// s^2 exp(-tau / tau_c); D = s^2 tau_c in each component.
std::vector<Frame> ou_frames(int grains, int frames, double s, double tau_c, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 200.0);
  const double a = std::exp(-1.0 / tau_c), kick = s * std::sqrt(1.0 - a * a);
  std::vector<Vec3> r(static_cast<std::size_t>(grains)), v(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = {u(rng), u(rng), 0.0}, v[i] = {s * g(rng), s * g(rng), 0.0};
  std::vector<Frame> out;
  for (int k = 0; k < frames; ++k) {
    if (k > 0) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        for (int c = 0; c < 2; ++c) {
          const double next = a * v[i][c] + kick * g(rng);
          r[i][c] += 0.5 * (v[i][c] + next);
          v[i][c] = next;
        }
      }
    }
    Frame f;
    f.dim = 2;
    f.step = k;  // (as FrameSource numbers frames without steps)
    f.time = k;
    f.box.lengths = {200.0, 200.0, 1.0};
    f.box.periodic = {true, true, false};
    f.resize(r.size());
    auto id = f.add_integer("id");
    auto x = f.add_real("x"), y = f.add_real("y"), dvx = f.add_real("dvx"), dvy = f.add_real("dvy");
    for (std::size_t i = 0; i < r.size(); ++i) {
      Vec3 p = r[i];
      f.box.wrap(p);
      id[i] = static_cast<std::int64_t>(i + 1), x[i] = p[0], y[i] = p[1], dvx[i] = v[i][0], dvy[i] = v[i][1];
    }
    out.push_back(std::move(f));
  }
  return out;
}

TEST(Vacf, OrnsteinUhlenbeckVelocitiesGiveTheirVacfAndGreenKuboMatchesTheMsd) {
  const double s = 0.5, tau_c = 5.0, d = s * s * tau_c;
  const auto frames = ou_frames(1000, 400, s, tau_c, 17);
  VacfSettings vs;
  vs.columns = {"dvx", "dvy"}, vs.max_lag = 60, vs.run_frames = 400, vs.blocks = 8;
  VacfStatistic vacf(vs);
  MsdSettings ms;
  ms.max_lag = 60, ms.run_frames = 400, ms.blocks = 8;
  ms.remove_drift = false;  // the VACF is of the velocities as they are
  MsdStatistic msd(ms);
  for (const auto& f : frames) vacf.add(f), msd.add(f);
  for (std::size_t c = 0; c < 2; ++c) {
    for (const std::int64_t lag : {0, 2, 5, 10}) {
      EXPECT_NEAR(vacf.normalised(c, lag), std::exp(-static_cast<double>(lag) / tau_c), 0.02) << c << " " << lag;
    }
    // Green-Kubo: the integral is D (the trapezoid adds (dt^2 / 12) s^2 / tau_c, 0.3%).
    EXPECT_LT(std::abs(vacf.integral(c) - d), 4.0 * vacf.integral_error(c)) << vacf.integral(c) << " " << d;
    EXPECT_LT(vacf.integral_error(c), 0.1 * d);
    EXPECT_NEAR(vacf.integral_time(c), tau_c, 0.1 * tau_c);
    // kin-msd's D from the same frames (the long-time slope), within the errors of both.
    const auto a = static_cast<int>(c);
    const double both = std::hypot(vacf.integral_error(c), msd.diffusion_error(a));
    EXPECT_LT(std::abs(msd.diffusion(a) - d), 4.0 * msd.diffusion_error(a)) << msd.diffusion(a);
    EXPECT_LT(std::abs(msd.diffusion(a) - vacf.integral(c)), 4.0 * both);
  }
}

TEST(Vacf, PartsOfTheOriginsMergeIntoTheWholeRun) {
  const auto frames = ou_frames(100, 30, 0.5, 3.0, 2);
  VacfSettings vs;
  vs.columns = {"dvy"}, vs.max_lag = 8, vs.run_frames = 30, vs.blocks = 3;
  VacfStatistic whole(vs);
  for (const auto& f : frames) whole.add(f);
  for (const std::int64_t n : {2, 3, 7}) {
    std::unique_ptr<Statistic> merged;
    for (std::int64_t k = 1; k <= n; ++k) {
      VacfSettings part = vs;
      part.shard_k = k, part.shard_n = n;
      VacfStatistic piece(part);
      for (const auto& f : frames) piece.add(f);
      auto back = read_statistic(piece.table());
      if (merged) {
        merged->merge(*back);
      } else {
        merged = std::move(back);
      }
    }
    const auto& m = dynamic_cast<const VacfStatistic&>(*merged);
    for (std::int64_t lag = 0; lag <= 8; ++lag) {
      EXPECT_NEAR(m.correlation(0, lag), whole.correlation(0, lag), 1e-12 * std::abs(whole.correlation(0, 0))) << n;
    }
    test::expect_same_frames(m.part(), whole.part());
  }
}

TEST(Vacf, UnevenFramesAndMissingColumnsAreRefused) {
  auto frames = ou_frames(10, 5, 0.5, 3.0, 1);
  VacfSettings vs;
  vs.columns = {"dvy"}, vs.max_lag = 2, vs.run_frames = 5, vs.blocks = 1;
  VacfStatistic v(vs);
  v.add(frames[0]), v.add(frames[1]);
  frames[2].time = 2.5;
  EXPECT_THROW(v.add(frames[2]), Error);
  vs.columns = {"nope"};
  VacfStatistic w(vs);
  EXPECT_THROW(w.add(frames[0]), Error);
}

}  // namespace
}  // namespace kin

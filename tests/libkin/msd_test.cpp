// The mean-square nonaffine displacement against known answers: random walks of a known step
// variance give msd = s^2 lag and D = s^2 / (2 dt); parts of the origins merge into the whole.
#include "kin/statistics/msd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kin/error.hpp"
#include "support/parts.hpp"

namespace kin {
namespace {

// Grains on independent Gaussian walks (sd `step` per frame and axis) on the shear flow of a
// 2D Lees-Edwards box 30 x 30, gdot 0.05, frames dt apart; frame k at time k dt.
std::vector<Frame> random_walks(int grains, int frames, double step, double dt, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, step);
  std::uniform_real_distribution<double> u(0.0, 30.0);
  const double gdot = 0.05, yc = 15.0;
  std::vector<Vec3> r(static_cast<std::size_t>(grains));
  for (auto& p : r) p = {u(rng), u(rng), 0.0};
  std::vector<Frame> out;
  for (int k = 0; k < frames; ++k) {
    if (k > 0) {
      for (auto& p : r) {
        const double dy = g(rng), y1 = p[1] + dy;
        p[0] += g(rng) + 0.5 * dt * gdot * ((p[1] - yc) + (y1 - yc));
        p[1] = y1;
      }
    }
    Frame f;
    f.dim = 2;
    f.step = k;  // (as FrameSource numbers frames without steps)
    f.time = k * dt;
    f.box.lengths = {30.0, 30.0, 1.0};
    f.box.periodic = {true, true, false};
    f.box.xy = std::remainder(gdot * 30.0 * k * dt, 30.0);
    f.box.set_shear(gdot);
    f.resize(r.size());
    auto id = f.add_integer("id");
    auto x = f.add_real("x"), y = f.add_real("y");
    for (std::size_t i = 0; i < r.size(); ++i) {
      Vec3 p = r[i];
      f.box.wrap(p);
      id[i] = static_cast<std::int64_t>(i + 1), x[i] = p[0], y[i] = p[1];
    }
    out.push_back(std::move(f));
  }
  return out;
}

// The walks' own displacements (the drift kept: its removal takes 1/N off; TheFlowsDrift tests it).
MsdSettings settings(std::int64_t max_lag, std::int64_t run_frames, int blocks, bool first_only = false) {
  MsdSettings s;
  s.max_lag = max_lag, s.run_frames = run_frames, s.blocks = blocks, s.first_origin_only = first_only;
  s.remove_drift = false;
  return s;
}

MsdStatistic msd_of(const std::vector<Frame>& frames, MsdSettings settings) {
  MsdStatistic m(settings);
  for (const auto& f : frames) m.add(f);
  return m;
}

TEST(Msd, RandomWalksGiveTheirStepVarianceAndDiffusionCoefficient) {
  const double step = 0.2, dt = 0.5;
  const auto frames = random_walks(2000, 120, step, dt, 3);
  const auto m = msd_of(frames, settings(30, 120, 6));
  for (const std::int64_t lag : {1, 10, 30}) {
    for (int a = 0; a < 2; ++a) {
      EXPECT_NEAR(m.msd(a, lag), step * step * static_cast<double>(lag), 0.03 * step * step * static_cast<double>(lag))
          << a << " " << lag;
      EXPECT_NEAR(m.alpha2(a, lag), 0.0, 0.05) << a << " " << lag;  // Gaussian
    }
  }
  const double d = step * step / (2.0 * dt);
  for (int a = 0; a < 2; ++a) {
    // Within four of the block errors the statistic gives, and those errors are a few percent.
    EXPECT_LT(std::abs(m.diffusion(a) - d), 4.0 * m.diffusion_error(a)) << a;
    EXPECT_GT(m.diffusion_error(a), 0.0);
    EXPECT_LT(m.diffusion_error(a), 0.05 * d);
  }
  EXPECT_EQ(m.pairs(1), 2000 * 119);
}

// LAMMPS's compute msd: every lag from the first frame alone.
// Grains left out of some frames (a different seventh each frame): the pairs with both frames
// holding the grain, and only those, count, as a brute-force sum over the tracker's positions
// says; 60 frames and lags up to 40 take the batched sums through several batches and the ring.
TEST(Msd, GrainsMissingFromFramesLeaveOutTheirPairsOnly) {
  auto frames = random_walks(50, 60, 0.2, 1.0, 9);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (k == 0) continue;  // the reference holds every grain
    Frame kept = frames[k];
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if ((i + k) % 7 != 0) rows.push_back(i);
    }
    Frame f;
    f.dim = kept.dim, f.time = kept.time, f.box = kept.box;
    f.resize(rows.size());
    auto id = f.add_integer("id");
    auto x = f.add_real("x"), y = f.add_real("y");
    for (std::size_t r = 0; r < rows.size(); ++r) {
      id[r] = kept.integer("id")[rows[r]], x[r] = kept.real("x")[rows[r]], y[r] = kept.real("y")[rows[r]];
    }
    frames[k] = std::move(f);
  }
  const std::int64_t max_lag = 40;
  const MsdStatistic m = msd_of(frames, settings(max_lag, 60, 3));
  GrainTracker tracker;
  std::vector<std::vector<Vec3>> at;
  std::vector<std::vector<bool>> held;
  for (const auto& f : frames) {
    tracker.add(f);
    at.push_back(tracker.positions());
    held.push_back(tracker.present());
  }
  for (std::int64_t lag = 1; lag <= max_lag; ++lag) {
    double d2[2] = {0.0, 0.0};
    std::int64_t pairs = 0;
    for (std::size_t o = 0; o + static_cast<std::size_t>(lag) < frames.size(); ++o) {
      const std::size_t e = o + static_cast<std::size_t>(lag);
      for (std::size_t i = 0; i < 50; ++i) {
        if (!held[o][i] || !held[e][i]) continue;
        ++pairs;
        for (int a = 0; a < 2; ++a) d2[a] += std::pow(at[e][i][a] - at[o][i][a], 2);
      }
    }
    ASSERT_EQ(m.pairs(lag), pairs) << "lag " << lag;
    for (int a = 0; a < 2; ++a) {
      EXPECT_NEAR(m.msd(a, lag), d2[a] / static_cast<double>(pairs), 1e-12 * d2[a] / static_cast<double>(pairs))
          << "lag " << lag;
    }
  }
}

// The random walks streaming along x at 0.3 a frame on top (a LAMMPS shear's drift): kept, msd_x
// gains (0.3 lag)^2; removed, the walks' msd is back, less the 1/N the mean's removal takes.
TEST(Msd, TheFlowsDriftIsRemovedOrKept) {
  auto frames = random_walks(400, 30, 0.2, 1.0, 21);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    for (double& x : frames[k].real("x")) x += 0.3 * static_cast<double>(k);
  }
  for (Frame& f : frames) {
    for (double& x : f.real("x")) x -= std::floor((x - f.box.lo[0]) / 30.0) * 30.0;
  }
  MsdSettings removed = settings(10, 30, 1), kept = settings(10, 30, 1);
  removed.remove_drift = true;
  const MsdStatistic r = msd_of(frames, removed), k = msd_of(frames, kept);
  for (std::int64_t lag : {1, 5, 10}) {
    const double walk = 0.04 * static_cast<double>(lag);
    EXPECT_NEAR(r.msd(0, lag), walk * (1.0 - 1.0 / 400), 0.05 * walk) << "lag " << lag;
    // (Kept, the walks' mean displacement crosses the drift's: 2 (0.3 lag) <w>, a few percent.)
    const double streaming = std::pow(0.3 * static_cast<double>(lag), 2);
    EXPECT_NEAR(k.msd(0, lag), streaming + walk, 0.1 * (streaming + walk)) << "lag " << lag;
  }
  EXPECT_EQ(r.table().meta_text("drift"), "removed");
  EXPECT_EQ(k.table().meta_text("drift"), "kept");
}

TEST(Msd, TheFirstOriginAloneIsTheDisplacementFromTheFirstFrame) {
  const auto frames = random_walks(50, 10, 0.3, 1.0, 9);
  const auto m = msd_of(frames, settings(9, 10, 1, true));
  GrainTracker t;
  t.add(frames[0]);
  const auto start = t.positions();
  for (std::size_t k = 1; k < frames.size(); ++k) {
    t.add(frames[k]);
    double sum = 0.0;
    for (std::size_t i = 0; i < start.size(); ++i) {
      const double d = t.positions()[i][1] - start[i][1];
      sum += d * d;
    }
    EXPECT_NEAR(m.msd(1, static_cast<std::int64_t>(k)), sum / 50.0, 1e-12);
  }
}

TEST(Msd, PartsOfTheOriginsMergeIntoTheWholeRun) {
  const auto frames = random_walks(200, 40, 0.2, 1.0, 4);
  const MsdSettings whole = settings(12, 40, 4);
  const auto all = msd_of(frames, whole);
  for (const std::int64_t n : {2, 3, 7}) {
    std::unique_ptr<Statistic> merged;
    for (std::int64_t k = 1; k <= n; ++k) {
      MsdSettings part = whole;
      part.shard_k = k, part.shard_n = n;
      const auto piece = msd_of(frames, part);
      auto back = read_statistic(piece.table());  // through its table, as kin-merge reads it
      if (merged) {
        merged->merge(*back);
      } else {
        merged = std::move(back);
      }
    }
    const auto& m = dynamic_cast<const MsdStatistic&>(*merged);
    for (std::int64_t lag = 1; lag <= 12; ++lag) {
      EXPECT_EQ(m.pairs(lag), all.pairs(lag));
      for (int a = 0; a < 2; ++a) EXPECT_NEAR(m.msd(a, lag), all.msd(a, lag), 1e-12 * all.msd(a, lag)) << n;
    }
    for (int a = 0; a < 2; ++a) EXPECT_NEAR(m.diffusion(a), all.diffusion(a), 1e-12 * all.diffusion(a));
    test::expect_same_frames(m.part(), all.part());
  }
}

TEST(Msd, UnevenFramesAndTooLongLagsAreRefused) {
  auto frames = random_walks(10, 6, 0.2, 1.0, 1);
  frames[4].time = 4.5;
  MsdStatistic m(settings(2, 6, 1));
  EXPECT_THROW(
      {
        for (const auto& f : frames) m.add(f);
      },
      Error);
  EXPECT_THROW(MsdStatistic(settings(6, 6, 1)), UsageError);
}

}  // namespace
}  // namespace kin

// Part records: frames identified by what they hold (issue 34, item 4).
#include "kin/part.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kin/error.hpp"

namespace kin {
namespace {

// A run's frame at a step: 100 grains whose positions depend on the step and the seed.
Frame frame_of(std::int64_t step, std::uint64_t seed, std::size_t grains = 100) {
  Frame f;
  f.dim = 2;
  f.step = step;
  f.time = 0.01 * static_cast<double>(step);
  f.resize(grains);
  auto id = f.add_integer("id");
  auto x = f.add_real("x"), y = f.add_real("y");
  std::mt19937_64 rng(seed * 1000003 + static_cast<std::uint64_t>(step));
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (std::size_t i = 0; i < grains; ++i) {
    id[i] = static_cast<std::int64_t>(i + 1);
    x[i] = u(rng), y[i] = u(rng);
  }
  return f;
}

PartRecord record_of(std::int64_t first, std::int64_t last, std::int64_t stride, std::uint64_t seed) {
  PartRecord r;
  for (std::int64_t s = first; s <= last; s += stride) r.add(frame_of(s, seed));
  return r;
}

bool merges(PartRecord a, const PartRecord& b) {
  try {
    a.merge(b);
    return true;
  } catch (const Error&) {
    return false;
  }
}

TEST(PartRecord, AHundredThousandFramesOfARunAreOneShortRun) {
  const PartRecord r = record_of(0, 99999, 1, 1);
  EXPECT_EQ(r.frames(), 100000);
  EXPECT_LT(r.to_text().size(), 1000u) << r.to_text();
  EXPECT_EQ(PartRecord::from_text(r.to_text()), r);
}

TEST(PartRecord, TheSameFramesAreRefusedOtherFramesMerge) {
  const PartRecord all = record_of(0, 99, 1, 1);
  EXPECT_FALSE(merges(all, all));
  // Parts by stride, by block and by --frames merge; overlapping ones do not.
  EXPECT_TRUE(merges(record_of(0, 98, 2, 1), record_of(1, 99, 2, 1)));
  EXPECT_TRUE(merges(record_of(0, 49, 1, 1), record_of(50, 99, 1, 1)));
  EXPECT_FALSE(merges(record_of(0, 50, 1, 1), record_of(50, 99, 1, 1)));
  EXPECT_FALSE(merges(record_of(0, 99, 3, 1), record_of(0, 99, 2, 1)));  // steps 0, 6, 12, ... in both
  // And the merged parts hold every frame once: the whole run merges with neither.
  PartRecord halves = record_of(0, 98, 2, 1);
  halves.merge(record_of(1, 99, 2, 1));
  EXPECT_EQ(halves.frames(), all.frames());
  EXPECT_FALSE(merges(halves, all));
}

TEST(PartRecord, ACopyInSinglePrecisionIsTheFrameAReplicaIsNot) {
  Frame f = frame_of(700, 1);
  Frame single = f;
  for (const char* c : {"x", "y"}) {
    for (double& v : single.real(c)) v = static_cast<double>(static_cast<float>(v));
  }
  single.time = static_cast<double>(static_cast<float>(f.time));
  EXPECT_TRUE(FrameWitness::of(f).same_frame(FrameWitness::of(single)));
  EXPECT_FALSE(FrameWitness::of(f).same_frame(FrameWitness::of(frame_of(700, 2))));
  // Rows in another order are the same frame.
  Frame reversed = f;
  for (const char* c : {"x", "y"}) std::reverse(reversed.real(c).begin(), reversed.real(c).end());
  std::reverse(reversed.integer("id").begin(), reversed.integer("id").end());
  EXPECT_TRUE(FrameWitness::of(f).same_frame(FrameWitness::of(reversed)));
}

TEST(PartRecord, RunsOfOtherSeedsOverTheSameStepsMerge) {
  EXPECT_TRUE(merges(record_of(0, 99, 1, 1), record_of(0, 99, 1, 2)));
  // Selections that start elsewhere still likely share a witnessed step (of the lowest hash).
  EXPECT_TRUE(merges(record_of(0, 99, 1, 1), record_of(50, 149, 1, 2)));
  EXPECT_FALSE(merges(record_of(0, 99, 1, 1), record_of(50, 149, 1, 1)));
}

TEST(PartRecord, OverlappingRunsNoWitnessTellsApartAreRefusedNotCountedTwice) {
  // A long run and a short one inside it: no step of both is witnessed by both.
  const PartRecord long_run = record_of(1, 999, 2, 1);
  PartRecord other;
  other.add(frame_of(301, 1));
  other.add(frame_of(303, 1));
  EXPECT_FALSE(merges(long_run, other));
  PartRecord replica;
  replica.add(frame_of(301, 2));
  replica.add(frame_of(303, 2));
  // (Refused too: nothing witnessed at a step of both tells the replica apart.)
  try {
    PartRecord a = long_run;
    a.merge(replica);
    FAIL() << "merged";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no step of both is witnessed"), std::string::npos) << e.what();
  }
}

TEST(PartRecord, OtherGrainsAreOtherFrames) {
  PartRecord a, b;
  for (std::int64_t s = 0; s < 10; ++s) a.add(frame_of(s, 1, 100)), b.add(frame_of(s, 1, 120));
  EXPECT_TRUE(merges(a, b));
}

TEST(PartRecord, ReplicasWithTheSameFixedWallNumberedFirstAreOtherFrames) {
  // Grains 1 to 20 are a wall, placed alike in every replica; the flowing grains differ.
  const auto with_wall = [](std::uint64_t seed) {
    Frame f = frame_of(500, seed);
    for (std::size_t i = 0; i < 20; ++i) f.real("x")[i] = static_cast<double>(i), f.real("y")[i] = 0.0;
    return f;
  };
  EXPECT_FALSE(FrameWitness::of(with_wall(1)).same_frame(FrameWitness::of(with_wall(2))));
  EXPECT_TRUE(FrameWitness::of(with_wall(1)).same_frame(FrameWitness::of(with_wall(1))));
}

TEST(PartRecord, AFrameWithoutATimeIsTheFrameWithOne) {
  Frame f = frame_of(40, 1), timeless = f;
  timeless.time = std::nan("");
  EXPECT_TRUE(FrameWitness::of(f).same_frame(FrameWitness::of(timeless)));
  Frame later = f;
  later.time += 1.0;
  EXPECT_FALSE(FrameWitness::of(f).same_frame(FrameWitness::of(later)));
}

TEST(PartRecord, FramesWithoutStepsAreOneRunOfTheirCount) {
  PartRecord a, b;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) a.add(frame_of(0, seed)), b.add(frame_of(0, seed + 10));
  EXPECT_EQ(a.frames(), 5);
  EXPECT_NE(a.to_text().find("0:0:0*5 "), std::string::npos) << a.to_text();
  EXPECT_EQ(PartRecord::from_text(a.to_text()), a);
  EXPECT_FALSE(merges(a, a));
  EXPECT_TRUE(merges(a, b));
}

TEST(PartRecord, ReplicasFromOnePackingShareTheirFirstFrameAndMerge) {
  PartRecord a, b;
  a.add(frame_of(0, 1)), b.add(frame_of(0, 1));
  for (std::int64_t s = 10; s <= 50; s += 10) a.add(frame_of(s, 1)), b.add(frame_of(s, 2));
  EXPECT_TRUE(merges(a, b));
  EXPECT_FALSE(merges(a, a));
}

TEST(PartRecord, FramesOfOneStepAreToldApartByTheirTimes) {
  // Frames all of step 0 (a file that says so) at times k: a part of them is refused, a
  // replica's (other frames at the same times) merges.
  const auto run = [](std::uint64_t seed, int from, int to) {
    PartRecord r;
    for (int k = from; k < to; ++k) {
      Frame f = frame_of(k, seed);
      f.step = 0;
      r.add(f);
    }
    return r;
  };
  EXPECT_FALSE(merges(run(1, 0, 20), run(1, 6, 20)));
  EXPECT_TRUE(merges(run(1, 0, 20), run(2, 0, 20)));
}

TEST(PartRecord, TablesOfOneGridWithOtherValuesAreOtherFrames) {
  // A table read as frames: rows are cells (no ids), their x and y the grid's, alike in every run.
  const auto table = [](double scale) {
    Frame f;
    f.dim = 2;
    f.resize(50);
    auto x = f.add_real("x"), y = f.add_real("y"), v = f.add_real("mean_vx");
    for (std::size_t i = 0; i < 50; ++i) {
      x[i] = static_cast<double>(i % 10), y[i] = static_cast<double>(i / 10);
      v[i] = scale * std::sin(static_cast<double>(i));
    }
    return f;
  };
  EXPECT_FALSE(FrameWitness::of(table(1.0)).same_frame(FrameWitness::of(table(2.0))));
  EXPECT_TRUE(FrameWitness::of(table(1.0)).same_frame(FrameWitness::of(table(1.0))));
}

TEST(PartRecord, ATablesRowsAndFramesOfGrainsAreRefusedTogether) {
  Frame rows = frame_of(0, 1);
  rows.remove("id");
  PartRecord table, grains;
  table.add(rows);
  grains.add(frame_of(0, 1));
  EXPECT_FALSE(merges(table, grains));
  EXPECT_FALSE(merges(grains, table));
  EXPECT_TRUE(merges(table, PartRecord{}));
}

TEST(PartRecord, AMalformedRecordIsRefused) {
  for (const char* text : {"0:9", "0:9:1", "0:9:2 [0 t=0 n=1 ids=0000000000000001 r=]", "9:0:1 [9 t=0 n=1 ids=0 r=]",
                           "0:9:1 [3 t=0 n=1 ids=0000000000000001 r=1/2]", "0:0:0 [0 t=0 n=1 ids=0000000000000001 r=]",
                           "0:1:0*2 [0 t=0 n=1 ids=0000000000000001 r=]", "0:0:1 [0 t=0 n=-1 ids=0000000000000001 r=]",
                           "0:0:1 [0 t=0 n=1 ids=1 r=]",
                           "-9223372036854775808:9223372036854775807:1 [-9223372036854775808 t=0 n=1 "
                           "ids=0000000000000001 r=]",
                           "0:0:0*99999999999999999 [0 t=0 n=1 ids=0000000000000001 r=]"}) {
    EXPECT_THROW(PartRecord::from_text(text), Error) << text;
  }
}

}  // namespace
}  // namespace kin

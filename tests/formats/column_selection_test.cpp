// Reader::select_columns: frames hold the asked-for columns and the positions, with the same
// values as a full read; what is passed over is not parsed, but a row still needs its fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "support/io.hpp"
#include "support/random_frame.hpp"
#include "support/temp_dir.hpp"

namespace kin {
namespace {

using formats::Format;

std::vector<Frame> read_selected(const std::string& path, const std::vector<std::string>& columns) {
  auto r = formats::open_reader(path);
  r->select_columns(columns);
  std::vector<Frame> frames;
  Frame f;
  while (r->next(f)) frames.push_back(f);
  return frames;
}

// A full read with the columns a selection passes over taken out.
Frame without_unkept(Frame f, const std::vector<std::string>& keep) {
  std::vector<std::string> gone;
  for (const auto& c : f.columns()) {
    if (std::find(keep.begin(), keep.end(), c.name) == keep.end()) gone.push_back(c.name);
  }
  for (const auto& name : gone) f.remove(name);
  return f;
}

struct Case {
  Format format;
  const char* file;
  int dim;
};

class ColumnSelection : public ::testing::TestWithParam<Case> {
 protected:
  test::TempDir dir_;
};

TEST_P(ColumnSelection, KeepsTheAskedColumnsAndPositionsWithTheirValues) {
  const Case c = GetParam();
  std::vector<Frame> original;
  for (std::uint64_t k = 0; k < 3; ++k) {
    original.push_back(test::random_frame({.dim = c.dim, .tilted = true, .n = 300, .seed = 7 + k}));
  }
  const std::string path = dir_.file(c.file);
  test::write_all(path, c.format, original);
  const auto full = test::read_all(path);
  const auto some = read_selected(path, {"vy", "mol"});
  ASSERT_EQ(some.size(), full.size());
  // The ids are always kept (they identify a frame); a dump also keeps vz, which decides whether
  // its frames are 2D.
  std::vector<std::string> keep{"id", "x", "y", "z", "vy", "mol"};
  if (c.format == Format::LammpsDump) keep.push_back("vz");
  for (std::size_t k = 0; k < full.size(); ++k) {
    EXPECT_FALSE(some[k].has("vx"));
    EXPECT_TRUE(some[k].has("id"));
    EXPECT_FALSE(some[k].has("radius"));
    EXPECT_EQ(some[k], without_unkept(full[k], keep)) << "frame " << k;
  }
  // No selection: everything.
  const auto all = read_selected(path, {});
  for (std::size_t k = 0; k < full.size(); ++k) EXPECT_EQ(all[k], full[k]) << "frame " << k;
}

INSTANTIATE_TEST_SUITE_P(Formats, ColumnSelection,
                         ::testing::Values(Case{Format::ExtXyz, "a.xyz", 2}, Case{Format::ExtXyz, "a.xyz", 3},
                                           Case{Format::LammpsDump, "a.dump", 2}, Case{Format::LammpsDump, "a.dump", 3},
                                           Case{Format::H5md, "a.h5", 2}, Case{Format::H5md, "a.h5", 3}));

TEST(ColumnSelectionText, PassesOverBadNumbersButNotMissingFields) {
  test::TempDir dir;
  const std::string head = "2\nLattice=\"4 0 0 0 4 0 0 0 1\" Properties=pos:R:2:vx:R:1:vy:R:1 dimension=2\n";
  const std::string bad_vx = dir.file("bad_vx.xyz"), short_row = dir.file("short.xyz");
  std::ofstream(bad_vx) << head << "1 1 oops 0.5\n2 2 0.25 -0.5\n";
  std::ofstream(short_row) << head << "1 1 0.5\n2 2 0.25 -0.5\n";
  const auto frames = read_selected(bad_vx, {"vy"});
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].real("vy")[0], 0.5);
  EXPECT_EQ(frames[0].real("vy")[1], -0.5);
  EXPECT_NE(test::error_of([&] { test::read_all(bad_vx); }).find("oops"), std::string::npos);
  EXPECT_NE(test::error_of([&] { read_selected(short_row, {"vy"}); }).find("3 fields"), std::string::npos);
}

}  // namespace
}  // namespace kin

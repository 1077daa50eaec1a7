// A run's several outputs (kin/formats/output_stage.hpp): none replaces a file, nor removes
// one, until all are made.
#include "kin/formats/output_stage.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "kin/formats/format.hpp"
#include "kin/formats/table.hpp"
#include "support/io.hpp"
#include "support/random_frame.hpp"
#include "support/temp_dir.hpp"

namespace kin {
namespace {

std::size_t files_in(const test::TempDir& dir) {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir.path()), {}));
}

Table sample() {
  Table t;
  t.add_real("x") = {1.5};
  return t;
}

TEST(OutputStage, TablesClosedUnderItAppearOnlyWhenItCommits) {
  test::TempDir dir;
  formats::write_table(sample(), dir.file("a.tsv"));
  const std::string before = test::read_file(dir.file("a.tsv"));
  const auto two_tables = [&](formats::OutputStage& stage, bool commit) {
    for (const char* name : {"a.tsv", "b.tsv"}) {
      formats::TableWriter t("kin-stage", dir.file(name));
      t.columns({{"x", ColumnType::Real}});
      t.cell(1.0).end_row();
      t.close();
    }
    EXPECT_EQ(test::read_file(dir.file("a.tsv")), before);
    EXPECT_FALSE(std::filesystem::exists(dir.file("b.tsv")));
    if (commit) stage.commit();
  };
  {
    formats::OutputStage stage;
    two_tables(stage, false);  // the run failed: its stage goes without commit()
  }
  EXPECT_EQ(test::read_file(dir.file("a.tsv")), before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("b.tsv")));
  EXPECT_EQ(files_in(dir), 1u) << "temporaries left";
  {
    formats::OutputStage stage;
    two_tables(stage, true);
  }
  EXPECT_EQ(formats::read_table(dir.file("a.tsv")).meta_text("tool"), "kin-stage");
  EXPECT_EQ(formats::read_table(dir.file("b.tsv")).meta_text("tool"), "kin-stage");
}

// A VTK file whose box changes kind (.vtr for an orthogonal box, .vtu for a tilted one)
// removes the earlier box file: only when the stage puts the new one in place.
TEST(OutputStage, AnEarlierVtkBoxFileIsRemovedOnlyWhenItCommits) {
  test::TempDir dir;
  const std::string out = dir.file("one.vtp");
  test::write_all(out, formats::Format::Vtk, {test::random_frame({.dim = 3, .n = 20, .seed = 1})});
  ASSERT_TRUE(std::filesystem::exists(dir.file("one_boundingBox.vtr")));
  const std::string before = test::read_file(out);
  const Frame tilted = test::random_frame({.dim = 3, .tilted = true, .n = 20, .seed = 2});
  {
    formats::OutputStage stage;
    test::write_all(out, formats::Format::Vtk, {tilted});
  }
  EXPECT_EQ(test::read_file(out), before);
  EXPECT_TRUE(std::filesystem::exists(dir.file("one_boundingBox.vtr")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("one_boundingBox.vtu")));
  EXPECT_EQ(files_in(dir), 2u) << "temporaries left";
  {
    formats::OutputStage stage;
    test::write_all(out, formats::Format::Vtk, {tilted});
    stage.commit();
  }
  EXPECT_NE(test::read_file(out), before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("one_boundingBox.vtr")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("one_boundingBox.vtu")));
}

}  // namespace
}  // namespace kin

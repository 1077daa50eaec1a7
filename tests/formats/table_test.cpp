// kin's table protocol: typed tables written and read back as they were, errors naming the line.
#include "kin/formats/table.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <limits>

#include "kin/error.hpp"
#include "support/temp_dir.hpp"

namespace kin {
namespace {

Table sample() {
  Table t;
  t.meta.set("tool", "kin-test");
  t.meta.set("frames", 3.0);
  t.meta.set("cells", "tiled: n = max(1, round(L/W)) per edge");  // spaces and '=' in a value
  auto& name = t.add_text("column");
  auto& count = t.add_integer("count");
  auto& x = t.add_real("x");
  name = {"dvy", "dvy", "eps_s"};
  count = {0, -7, std::numeric_limits<std::int64_t>::max()};
  x = {0.1, std::numeric_limits<double>::quiet_NaN(), -1e-300};
  return t;
}

std::string error_of(const std::string& text) {
  try {
    formats::read_table_from_memory(text, "t.tsv");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Table, TextIntegersRealsAndNaNRoundTripWithTheirTypes) {
  const Table t = sample();
  const std::string text = formats::table_text(t);
  EXPECT_NE(text.find("# types=text integer real\ncolumn\tcount\tx\n"), std::string::npos) << text;
  const Table back = formats::read_table_from_memory(text, "t.tsv");
  EXPECT_EQ(back, t);
  EXPECT_EQ(back.column("count").type(), ColumnType::Integer);
  EXPECT_TRUE(std::isnan(back.real("x")[1]));
  EXPECT_EQ(back.meta_text("cells"), "tiled: n = max(1, round(L/W)) per edge");
  // And the text is the same written again: a table through kin is bit-identical.
  EXPECT_EQ(formats::table_text(back), text);
}

TEST(Table, ARealColumnOfWholeNumbersStaysReal) {
  // 2, 3, 4 print as integers; the types line keeps the column real.
  Table t;
  t.add_real("W") = {2.0, 3.0, 4.0};
  const Table back = formats::read_table_from_memory(formats::table_text(t), "t.tsv");
  EXPECT_EQ(back.column("W").type(), ColumnType::Real);
  EXPECT_EQ(back, t);
}

TEST(Table, AnEmptyTableRoundTrips) {
  Table t;
  t.meta.set("frames", 0.0);
  t.add_text("column");
  t.add_integer("count");
  const Table back = formats::read_table_from_memory(formats::table_text(t), "t.tsv");
  EXPECT_EQ(back, t);
  EXPECT_EQ(back.rows(), 0u);
}

TEST(Table, ATableWithoutTypesGetsThemFromItsCells) {
  // Other programs' tables: space separated, no types line.
  const Table t = formats::read_table_from_memory("# units=lj\nname n x\na 1 1.5\nb 2 nan\n", "t.tsv");
  EXPECT_EQ(t.column("name").type(), ColumnType::Text);
  EXPECT_EQ(t.column("n").type(), ColumnType::Integer);
  EXPECT_EQ(t.column("x").type(), ColumnType::Real);
  EXPECT_EQ(t.numbers("n"), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(t.meta_text("units"), "lj");
}

TEST(Table, GzipAndFilesReadLikeFrames) {
  test::TempDir dir;
  const std::string text = formats::table_text(sample());
  formats::write_table(sample(), dir.file("t.tsv"));
  EXPECT_EQ(formats::read_table(dir.file("t.tsv")), sample());
  gzFile gz = gzopen(dir.file("t.tsv.gz").c_str(), "wb");
  gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
  gzclose(gz);
  EXPECT_EQ(formats::read_table(dir.file("t.tsv.gz")), sample());
}

TEST(Table, MalformedTablesAreOneLineNamingTheLine) {
  EXPECT_EQ(error_of("# types=real\na\n1\nx\n"), "t.tsv:4: column 'a': 'x' is not a number");
  EXPECT_EQ(error_of("# types=integer\na\n1.5\n"), "t.tsv:3: column 'a': '1.5' is not an integer");
  EXPECT_EQ(error_of("a\tb\n1\t2\n3\n"), "t.tsv:3: a row of 1 cells, the table names 2 columns");
  EXPECT_EQ(error_of("a\n1\n# frame=2\n2\n"), "t.tsv:3: a '#' line among the rows (a table's header lines come first)");
  EXPECT_EQ(error_of("# types=real real\na\n"), "t.tsv:1: the types line gives 2 types for 1 columns");
  EXPECT_EQ(error_of("# types=float\na\n"), "t.tsv:1: 'float' is not a column type (real, integer, text)");
  EXPECT_EQ(error_of("a\ta\n"), "t.tsv:1: column 'a' is named twice in the table's line of names");
  EXPECT_EQ(error_of("# only=header\n"), "t.tsv:1: a table with no line of column names");
}

TEST(Table, CellsThatWouldBreakTheFormAreRefusedWhenWriting) {
  for (const char* bad : {"a\tb", "a\nb", "", "#x"}) {
    Table t;
    t.add_text("column") = {bad};
    EXPECT_THROW(formats::table_text(t), Error) << bad;
  }
  Table t;
  t.meta.set("a key", "v");
  EXPECT_THROW(formats::table_text(t), Error);
  Table u;
  u.meta.set("types", "real");
  EXPECT_THROW(formats::table_text(u), Error);
}

TEST(Table, TheWriterChecksEachCellAgainstItsColumn) {
  test::TempDir dir;
  formats::TableWriter w("kin-test", dir.file("w.tsv"));
  w.columns({{"name", ColumnType::Text}, {"n", ColumnType::Integer}});
  EXPECT_THROW(w.cell(1.5), Error);  // a real in a text column
  formats::TableWriter v("kin-test", dir.file("v.tsv"));
  v.columns({{"name", ColumnType::Text}, {"n", ColumnType::Integer}});
  v.cell("a");
  EXPECT_THROW(v.end_row(), Error);  // a row short of a cell
}

// LAMMPS's fix ave/time file: its columns named by the comment line before the first row.
TEST(Table, ALammpsFixAveTimeFileReadsWithTheNamesOfItsCommentLine) {
  const Table t = formats::read_table_from_memory(
      "# Time-averaged data for fix rheology\n# TimeStep v_mu v_phi\n 1000 0.35 0.80\n 2000 0.375 0.8125\n", "r");
  ASSERT_EQ(t.names(), (std::vector<std::string>{"TimeStep", "v_mu", "v_phi"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.integer("TimeStep")[1], 2000);
  EXPECT_EQ(t.real("v_mu")[0], 0.35);
  EXPECT_EQ(t.real("v_phi")[1], 0.8125);
  // A kin table's own line of names is still its names, the comment before it a comment.
  const Table k = formats::read_table_from_memory("# a b\n# n=1\nx\ty\n1\t2\n", "k");
  EXPECT_EQ(k.names(), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(k.rows(), 1u);
}

}  // namespace
}  // namespace kin

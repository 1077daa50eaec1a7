#pragma once
// kin's result tables in text (TSV), the one table protocol of every tool:
//
//   # tool=kin-pdf                 header lines, '# key=value', one key a line
//   # version=0.1.0
//   # frames=60
//   # types=text real real integer  the columns' types, written by kin (other tables may omit it)
//   column  x  pdf  count          one line of names (tab-separated)
//   dvy  -0.5  0.01  3             rows, tab-separated; nothing but blank lines among them
//
// Numbers in shortest round-trip form; NaN as "nan". Read back by read_table with its types
// (from '# types=', or for a table without it: a column of integers is integer, of numbers
// real, else text); gnuplot, pandas (comment="#", sep="\t") and awk read them as they are.
// Tables are read like frames: a path, '-' for stdin, gzip or zstd by their magic, errors as
// "file:line: ...".
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "kin/formats/format.hpp"
#include "kin/table.hpp"

namespace kin::formats {

Table read_table(const std::string& path);
Table read_table_from_memory(std::string bytes, const std::string& name);

// The text of a table (what write_table writes); throws kin::Error on a text cell or a key that
// would break the form (a tab, a newline; a key with '=' or a space).
std::string table_text(const Table& table);
// Writes a table to path ('-': stdout) whole or not at all.
void write_table(const Table& table, const std::string& path);

// A table written as it is made: header lines, then the columns, then cells row by row. It goes
// to stdout or to a file written whole or not at all: nothing is written until close(), but for
// a table too big to hold (over 1 MB), whose rows go out as they come.
class TableWriter {
 public:
  // Starts the table with "# tool=NAME" and "# version=..."; path "-" is stdout. A file that
  // cannot be created is an error now, before any work is done.
  explicit TableWriter(std::string_view tool, const std::string& path = "-");
  TableWriter(const TableWriter&) = delete;
  TableWriter& operator=(const TableWriter&) = delete;

  // A header line; a key given twice (or "tool", "version", "types") throws.
  void meta(std::string_view key, std::string_view value);
  void meta(std::string_view key, double value);
  void meta(std::string_view key, std::int64_t value);
  // The '# types=' line and the names; after it only cells.
  void columns(const std::vector<std::pair<std::string, ColumnType>>& columns);
  // A cell of the next column: a real column takes doubles (or integers, written as numbers),
  // an integer column integers, a text column text; anything else throws.
  TableWriter& cell(double v);
  TableWriter& cell(std::int64_t v);
  TableWriter& cell(std::string_view v);
  TableWriter& cell(const char* v) { return cell(std::string_view(v)); }
  void end_row();  // throws unless every column got its cell
  // A whole table after the header lines given so far: its metadata, columns and rows (a
  // statistic's table() after "# tool=" and "# inputs=").
  void write(const Table& table);
  void blank_line();  // between rows (gnuplot's blocks); readers pass over it
  // Writes what is held and commits the file (while an OutputStage lives, the stage puts it
  // in place, or writes what is held for stdout, with the run's other outputs). A table
  // destroyed without close() leaves no file, and nothing on stdout that was still held.
  void close();

 private:
  ColumnType next_type();
  TextFile out_;
  std::string buf_;
  std::unordered_set<std::string> keys_;  // a key given twice is refused on reading: never written
  std::vector<ColumnType> types_;
  std::size_t next_ = 0;
};

}  // namespace kin::formats

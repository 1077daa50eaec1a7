#pragma once
// Table: a result table as every kin tool writes one — '# key=value' metadata, named columns of
// real, integer or text cells, all of one length, in the order they were added. Its text form
// (kin/formats/table.hpp) is TSV: the metadata lines, a '# types=' line, one line of names,
// then the rows; no '#' lines among the rows.
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "kin/frame.hpp"
#include "kin/name_index.hpp"

namespace kin {

class Table {
 public:
  Metadata meta;

  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  // (A deque: the views add_real and the others return stay valid as columns are added.)
  const std::deque<Column>& columns() const { return columns_; }
  std::vector<std::string> names() const;
  bool has(std::string_view name) const;
  // Throws kin::Error "no column 'name'" (the table's names listed).
  const Column& column(std::string_view name) const;

  // Adds a column after the others, sized to the rows; throws if the name is taken.
  Column& add(std::string name, ColumnType type);
  std::vector<double>& add_real(std::string name);
  std::vector<std::int64_t>& add_integer(std::string name);
  std::vector<std::string>& add_text(std::string name);
  // Throws kin::Error unless every column has the same length.
  void check() const;

  // Typed views; throw kin::Error naming the column when it is missing or of another type.
  std::span<const double> real(std::string_view name) const;
  std::span<const std::int64_t> integer(std::string_view name) const;
  std::span<const std::string> text(std::string_view name) const;
  // A real or integer column's values as doubles (integers exactly up to 2^53).
  std::vector<double> numbers(std::string_view name) const;

  // A metadata value; throws kin::Error "no 'key' in the table's header" when absent (and, for
  // meta_number, when not a number).
  const std::string& meta_text(std::string_view key) const;
  double meta_number(std::string_view key) const;

  // Equal metadata, names, types and cells: reals bit for bit (so -0 differs from 0), any NaN equal
  // to any NaN (the text form has one "nan").
  friend bool operator==(const Table&, const Table&);

 private:
  std::deque<Column> columns_;
  NameIndex index_;  // of columns_' names
};

}  // namespace kin

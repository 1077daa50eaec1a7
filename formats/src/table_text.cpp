// kin tables in text: read whole with their types, written whole or row by row.
#include <cmath>

#include "backends.hpp"
#include "kin/error.hpp"
#include "kin/formats/table.hpp"
#include "kin/number_format.hpp"
#include "output_stage_hold.hpp"
#include "table_header.hpp"

namespace kin::formats {

namespace {

// Held until close() up to this size; a bigger table streams (it cannot fail half-way for
// want of memory, and a pipe downstream starts early).
constexpr std::size_t kHeld = 1 << 20;

void check_key(std::string_view key) {
  if (key.empty() || key.find_first_of("= \t\n\r") != std::string_view::npos) {
    throw Error("table metadata key '" + printable(key) + "' is empty or holds '=', a space, a tab or a newline");
  }
  if (key == "types") throw Error("'types' is the table's own header key (its columns' types)");
}

void check_value(std::string_view key, std::string_view value) {
  if (value.find_first_of("\n\r") != std::string_view::npos) {
    throw Error("table metadata '" + std::string(key) + "' holds a newline");
  }
}

void check_text(std::string_view cell) {
  if (cell.empty()) throw Error("an empty text cell (a table's cells are never empty: readers would shift columns)");
  if (cell.find_first_of("\t\n\r") != std::string_view::npos) {
    throw Error("text cell '" + printable(cell) + "' holds a tab or a newline");
  }
  if (cell.front() == '#') throw Error("text cell '" + printable(cell) + "' starts with '#' (a header line's mark)");
}

void append_header_line(std::string& out, std::string_view key, std::string_view value) {
  check_key(key);
  check_value(key, value);
  out += "# ";
  out += key;
  out += '=';
  out += value;
  out += '\n';
}

void append_columns(std::string& out, const std::vector<std::pair<std::string, ColumnType>>& columns) {
  std::string types, names;
  for (const auto& [name, type] : columns) {
    if (name.empty() || name.find_first_of(" \t\n\r") != std::string::npos || name.front() == '#') {
      throw Error("table column name '" + printable(name) + "' is empty or holds white space or starts with '#'");
    }
    if (!types.empty()) types += ' ', names += '\t';
    types += to_string(type);
    names += name;
  }
  out += "# types=" + types + "\n" + names + "\n";
}

Table read(LineReader& in) {
  const TableHeader h = read_table_header(in);
  Table t;
  t.meta = h.meta;
  const std::size_t n = h.names.size();
  // Cells are kept as text until the types are known (from the header, or from every row).
  std::vector<std::vector<std::string>> text(n);
  std::vector<std::int64_t> line_of_row;
  std::string_view line;
  while (in.next(line)) {
    if (trim(line).empty()) continue;  // gnuplot's blank lines between blocks
    if (line.front() == '#') in.fail("a '#' line among the rows (a table's header lines come first)");
    const auto cells = split_row(line, h.tabs);
    if (cells.size() != n) {
      in.fail("a row of " + std::to_string(cells.size()) + " cells, the table names " + std::to_string(n) + " columns");
    }
    for (std::size_t k = 0; k < n; ++k) text[k].emplace_back(cells[k]);
    line_of_row.push_back(in.line_number());
  }
  for (std::size_t k = 0; k < n; ++k) {
    ColumnType type = ColumnType::Real;  // a column with no rows says nothing else
    if (!h.types.empty()) {
      type = h.types[k];
    } else if (!text[k].empty()) {
      type = ColumnType::Integer;
      for (const auto& cell : text[k]) {
        const ColumnType c = cell_type(cell);
        if (c == ColumnType::Text) type = ColumnType::Text;
        if (c == ColumnType::Real && type == ColumnType::Integer) type = ColumnType::Real;
      }
    }
    Column& column = t.add(h.names[k], type);
    column.resize(text[k].size());
    auto bad = [&](std::size_t row, const char* what) {
      in.fail_at(line_of_row[row], "column '" + h.names[k] + "': '" + printable(text[k][row]) + "' is not " + what);
    };
    std::visit(
        [&](auto& values) {
          using V = typename std::decay_t<decltype(values)>::value_type;
          for (std::size_t row = 0; row < text[k].size(); ++row) {
            if constexpr (std::is_same_v<V, std::string>) {
              values[row] = std::move(text[k][row]);
            } else if constexpr (std::is_same_v<V, std::int64_t>) {
              const auto v = parse_int(text[k][row]);
              if (!v) bad(row, "an integer");
              values[row] = *v;
            } else {
              const auto v = parse_double(text[k][row]);
              if (!v) bad(row, "a number");
              values[row] = *v;
            }
          }
        },
        column.data);
  }
  return t;
}

}  // namespace

Table read_table(const std::string& path) {
  auto in = open_text_lines(path);
  return read(*in);
}

Table read_table_from_memory(std::string bytes, const std::string& name) {
  auto in = open_text_lines_from_memory(std::move(bytes), name);
  return read(*in);
}

std::string table_text(const Table& table) {
  table.check();
  std::string out;
  for (const auto& [key, value] : table.meta.entries()) append_header_line(out, key, value);
  std::vector<std::pair<std::string, ColumnType>> columns;
  for (const auto& c : table.columns()) columns.emplace_back(c.name, c.type());
  append_columns(out, columns);
  for (std::size_t row = 0; row < table.rows(); ++row) {
    for (std::size_t k = 0; k < table.columns().size(); ++k) {
      if (k > 0) out += '\t';
      std::visit(
          [&](const auto& values) {
            using V = typename std::decay_t<decltype(values)>::value_type;
            if constexpr (std::is_same_v<V, std::string>) {
              check_text(values[row]);
              out += values[row];
            } else {
              append_number(out, values[row]);
            }
          },
          table.columns()[k].data);
    }
    out += '\n';
  }
  return out;
}

void write_table(const Table& table, const std::string& path) {
  TextFile out(path);
  out.write(table_text(table));
  out.close();
}

TableWriter::TableWriter(std::string_view tool, const std::string& path) : out_(path), keys_{"tool", "version"} {
  append_header_line(buf_, "tool", tool);
  append_header_line(buf_, "version", KIN_VERSION);
}

void TableWriter::meta(std::string_view key, std::string_view value) {
  if (!types_.empty()) throw Error("table metadata '" + std::string(key) + "' after the columns");
  if (!keys_.emplace(key).second) throw Error("table metadata '" + printable(key) + "' given twice");
  append_header_line(buf_, key, value);
}

void TableWriter::meta(std::string_view key, double value) { meta(key, format_number(value)); }

void TableWriter::meta(std::string_view key, std::int64_t value) { meta(key, std::to_string(value)); }

void TableWriter::columns(const std::vector<std::pair<std::string, ColumnType>>& columns) {
  if (!types_.empty()) throw Error("a table's columns given twice");
  if (columns.empty()) throw Error("a table with no columns");
  append_columns(buf_, columns);
  for (const auto& c : columns) types_.push_back(c.second);
}

ColumnType TableWriter::next_type() {
  if (types_.empty()) throw Error("a table cell before its columns");
  if (next_ == types_.size()) throw Error("a table row with more cells than columns");
  if (next_ > 0) buf_ += '\t';
  return types_[next_++];
}

TableWriter& TableWriter::cell(double v) {
  if (next_type() != ColumnType::Real) throw Error("a real number in a table's integer or text column");
  append_number(buf_, v);
  return *this;
}

TableWriter& TableWriter::cell(std::int64_t v) {
  if (next_type() == ColumnType::Text) throw Error("an integer in a table's text column");
  append_number(buf_, v);
  return *this;
}

TableWriter& TableWriter::cell(std::string_view v) {
  if (next_type() != ColumnType::Text) throw Error("text in a table's number column");
  check_text(v);
  buf_ += v;
  return *this;
}

void TableWriter::end_row() {
  if (next_ != types_.size()) throw Error("a table row with fewer cells than columns");
  buf_ += '\n';
  next_ = 0;
  if (buf_.size() > kHeld) {
    out_.write(buf_);
    buf_.clear();
  }
}

void TableWriter::write(const Table& table) {
  table.check();
  for (const auto& [key, value] : table.meta.entries()) meta(key, value);
  std::vector<std::pair<std::string, ColumnType>> names;
  for (const auto& c : table.columns()) names.emplace_back(c.name, c.type());
  columns(names);
  for (std::size_t row = 0; row < table.rows(); ++row) {
    for (const auto& c : table.columns()) {
      std::visit(
          [&](const auto& values) {
            using V = typename std::decay_t<decltype(values)>::value_type;
            if constexpr (std::is_same_v<V, std::string>) {
              cell(std::string_view(values[row]));
            } else {
              cell(values[row]);
            }
          },
          c.data);
    }
    end_row();
  }
}

void TableWriter::blank_line() {
  if (next_ != 0) throw Error("a blank line inside a table row");
  buf_ += '\n';
}

void TableWriter::close() {
  // While an OutputStage lives, a table for stdout or a pipe waits for the run's other outputs.
  if (out_.direct() && hold_text(out_, buf_)) return;
  out_.write(buf_);
  buf_.clear();
  out_.close();
}

}  // namespace kin::formats

// kin-table: cells, columns and header values of kin tables by name, rows selected by value,
// and two tables joined on a key, so that scripts never dig them out with awk or sed.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/outputs.hpp"
#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/formats/table.hpp"
#include "kin/number_format.hpp"

namespace {

// A cell as the table's text has it (numbers in shortest round-trip form).
std::string cell_text(const kin::Column& column, std::size_t row) {
  return std::visit(
      [row](const auto& values) -> std::string {
        using V = typename std::decay_t<decltype(values)>::value_type;
        if constexpr (std::is_same_v<V, std::string>) {
          return values[row];
        } else if constexpr (std::is_same_v<V, std::int64_t>) {
          return std::to_string(values[row]);
        } else {
          return kin::format_number(values[row]);
        }
      },
      column.data);
}

// Whether a cell is the value asked for: the same text, or the same number.
bool matches(const kin::Column& column, std::size_t row, const std::string& value) {
  const std::string text = cell_text(column, row);
  if (text == value) return true;
  const auto a = kin::parse_double(text), b = kin::parse_double(value);
  return a && b && *a == *b;
}

struct Selection {
  std::vector<std::pair<std::string, std::string>> where;  // NAME=VALUE
  std::string largest;                                     // --max COLUMN
  bool first = false;
};

std::vector<std::pair<std::string, std::string>> parse_where(const std::vector<std::string>& items) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw CLI::ValidationError("--where", "'" + item + "' is not NAME=VALUE");
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return out;
}

std::string where_text(const Selection& s) {
  std::string out;
  for (const auto& [name, value] : s.where) out += (out.empty() ? "" : ", ") + name + "=" + value;
  return out;
}

// The rows the selection keeps, in order; an error naming the selection when --first or --max
// finds none.
std::vector<std::size_t> selected_rows(const kin::Table& table, const Selection& s) {
  std::vector<const kin::Column*> columns;
  for (const auto& [name, value] : s.where) columns.push_back(&table.column(name));
  std::vector<std::size_t> rows;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    bool keep = true;
    for (std::size_t k = 0; k < columns.size() && keep; ++k) keep = matches(*columns[k], row, s.where[k].second);
    if (keep) rows.push_back(row);
  }
  if (rows.empty() && (s.first || !s.largest.empty())) {
    throw kin::Error(s.where.empty() ? std::string("no rows") : "no row with " + where_text(s));
  }
  if (!s.largest.empty()) {
    const auto values = table.numbers(s.largest);
    std::size_t best = rows.front();
    for (const std::size_t row : rows) {
      if (values[row] > values[best]) best = row;
    }
    return std::vector<std::size_t>(1, best);
  }
  if (s.first) return std::vector<std::size_t>(1, rows.front());
  return rows;
}

// "NEW=OLD" or "NAME" items of -c: (output name, column of the table).
std::vector<std::pair<std::string, std::string>> output_columns(const std::string& list) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& item : kin::tools::column_list("--columns", list)) {
    const auto eq = item.find('=');
    if (eq == 0 || eq + 1 == item.size())
      throw CLI::ValidationError("--columns", "'" + item + "' is not NAME or NEW=OLD");
    if (eq == std::string::npos) {
      out.emplace_back(item, item);
    } else {
      out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
  }
  return out;
}

// The table made of the selected rows of the named columns (renamed), for --table.
kin::Table subtable(const kin::Table& table, const std::vector<std::pair<std::string, std::string>>& columns,
                    const std::vector<std::size_t>& rows) {
  kin::Table out;
  for (const auto& [name, from] : columns) {
    const kin::Column& source = table.column(from);
    kin::Column& column = out.add(name, source.type());
    std::visit(
        [&](auto& values) {
          const auto& all = std::get<std::decay_t<decltype(values)>>(source.data);
          values.clear();
          for (const std::size_t row : rows) values.push_back(all[row]);
        },
        column.data);
  }
  return out;
}

// A table's name in messages.
std::string shown(const std::string& path) { return path == "-" ? "stdin" : path; }

// A column of a table, or an error naming the table's file.
const kin::Column& column_of(const kin::Table& table, const std::string& path, const std::string& name) {
  try {
    return table.column(name);
  } catch (const kin::Error& e) {
    throw kin::Error(shown(path) + ": " + e.what());
  }
}

// The rows of a and b (read from the files path_a and path_b, which errors name) with the same
// key, a's columns then b's others (a name both have, but the key, gets b's as NAME_2). Rows
// in a's order; a key twice in b is an error.
kin::Table join(const kin::Table& a, const std::string& path_a, const kin::Table& b, const std::string& path_b,
                const std::string& key) {
  const kin::Column& ka = column_of(a, path_a, key);
  const kin::Column& kb = column_of(b, path_b, key);
  std::vector<std::size_t> rows_a, rows_b;
  for (std::size_t i = 0; i < a.rows(); ++i) {
    const std::string k = cell_text(ka, i);
    std::optional<std::size_t> found;
    for (std::size_t j = 0; j < b.rows(); ++j) {
      if (!matches(kb, j, k)) continue;
      if (found) {
        throw kin::Error(shown(path_b) + ": two rows have " + key + "=" + k +
                         " (--join needs each key once in the second table)");
      }
      found = j;
    }
    if (found) rows_a.push_back(i), rows_b.push_back(*found);
  }
  std::vector<std::pair<std::string, std::string>> columns_a, columns_b;
  for (const auto& name : a.names()) columns_a.emplace_back(name, name);
  for (const auto& name : b.names()) {
    if (name != key) columns_b.emplace_back(a.has(name) ? name + "_2" : name, name);
  }
  kin::Table out = subtable(a, columns_a, rows_a);
  const kin::Table more = subtable(b, columns_b, rows_b);
  for (const auto& c : more.columns()) {
    kin::Column& column = out.add(c.name, c.type());
    column.data = c.data;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Read kin tables by name: header values (-k), a column's index (--index), the names (--names), or the "
      "cells of columns (-c) of the rows --where selects (every NAME=VALUE holding: the same text, or the same "
      "number), the first of them (--first) or the one where a column is largest (--max). Cells go out "
      "tab-separated, a row a line, for `read` in a shell and `system()` in gnuplot; with --table as a kin "
      "table (-c NEW=OLD renames). --join KEY takes two tables and writes the kin table of their rows with the "
      "same KEY. A key, column or row that is not there is an error naming it (exit 1).",
      "kin-table"};
  std::vector<std::string> paths, where;
  std::string keys, columns, index, join_key, output = "-";
  Selection selection;
  bool names = false, as_table = false;
  kin::tools::Verbosity verbosity;
  app.add_option("tables", paths, "The table ('-' for stdin), or two with --join")->required();
  app.add_option("-k,--keys", keys, "Header values '# KEY=...' to print (comma-separated), on one line");
  app.add_option("-c,--columns", columns, "Columns to print (comma-separated; NEW=OLD renames with --table)");
  app.add_option("-w,--where", where, "Keep the rows whose column NAME holds VALUE (repeatable: all must hold)")
      ->type_name("NAME=VALUE");
  app.add_flag("--first", selection.first, "Only the first row kept (an error when there is none)");
  app.add_option("--max", selection.largest, "Only the row kept whose COLUMN is largest")->type_name("COLUMN");
  app.add_option("--index", index, "Print the 1-based position of COLUMN (gnuplot's 'using')")->type_name("COLUMN");
  app.add_flag("--names", names, "Print the column names, one a line");
  app.add_flag("--table", as_table, "Write -c's columns of the rows kept as a kin table");
  app.add_option("--join", join_key, "Two tables: their rows with the same KEY, as a kin table")->type_name("KEY");
  app.add_option("-o,--output", output, "Write to FILE instead of stdout")->capture_default_str();
  kin::tools::declare_output(app, "-o", output);
  kin::tools::add_verbosity(app, verbosity);
  return kin::tools::run(app, argc, argv, [&] {
    kin::tools::check_outputs(paths);
    selection.where = parse_where(where);
    const int asks = !keys.empty() + !columns.empty() + !index.empty() + names + !join_key.empty();
    if (asks != 1) throw CLI::ValidationError("tables", "ask for one of -k, -c, --index, --names, --join");
    if (!join_key.empty() != (paths.size() == 2)) {
      throw CLI::ValidationError("tables",
                                 join_key.empty() ? "give one table (two with --join)" : "--join takes two tables");
    }
    const auto wanted_keys = keys.empty() ? std::vector<std::string>() : kin::tools::column_list("--keys", keys);
    const kin::Table table = kin::formats::read_table(paths[0]);
    if (!join_key.empty()) {  // its errors name the table they are about
      kin::tools::TableWriter out("kin-table", output);
      out.meta("inputs", kin::tools::inputs_text(paths, "tables"));
      out.write(join(table, paths[0], kin::formats::read_table(paths[1]), paths[1], join_key));
      out.close();
      return 0;
    }
    std::string text;
    try {
      if (!keys.empty()) {
        std::vector<std::string> values;
        for (const auto& key : wanted_keys) values.push_back(table.meta_text(key));
        text = kin::join(values, '\t') + "\n";
      } else if (!index.empty()) {
        const auto all = table.names();
        const auto at = std::find(all.begin(), all.end(), index);
        if (at == all.end()) table.column(index);  // its error names the columns there are
        text = std::to_string(at - all.begin() + 1) + "\n";
      } else if (names) {
        for (const auto& name : table.names()) text += name + "\n";
      } else {
        const auto wanted = output_columns(columns);
        const auto rows = selected_rows(table, selection);
        const kin::Table part = subtable(table, wanted, rows);
        if (as_table) {
          kin::tools::TableWriter out("kin-table", output);
          out.meta("inputs", kin::tools::inputs_text(paths, "tables"));
          out.write(part);
          out.close();
          return 0;
        }
        for (std::size_t row = 0; row < part.rows(); ++row) {
          for (std::size_t k = 0; k < part.columns().size(); ++k) {
            text += (k ? "\t" : "") + cell_text(part.columns()[k], row);
          }
          text += '\n';
        }
      }
    } catch (const kin::Error& e) {
      throw kin::Error(shown(paths[0]) + ": " + e.what());
    }
    kin::formats::TextFile out(output);
    out.write(text);
    out.close();
    return 0;
  });
}

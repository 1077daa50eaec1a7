#include "table_header.hpp"

#include <algorithm>

#include "kin/error.hpp"
#include "kin/name_index.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

namespace {

std::optional<ColumnType> type_named(std::string_view name) {
  if (name == "real") return ColumnType::Real;
  if (name == "integer") return ColumnType::Integer;
  if (name == "text") return ColumnType::Text;
  return std::nullopt;
}

}  // namespace

std::vector<std::string_view> split_row(std::string_view line, bool tabs) {
  if (!tabs) return split_fields(line);
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const auto tab = line.find('\t', start);
    cells.push_back(line.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start));
    if (tab == std::string_view::npos) break;
    start = tab + 1;
  }
  return cells;
}

ColumnType cell_type(std::string_view cell) {
  if (parse_int(cell)) return ColumnType::Integer;
  if (parse_double(cell)) return ColumnType::Real;
  return ColumnType::Text;
}

TableHeader read_table_header(LineReader& in) {
  TableHeader h;
  std::string_view line;
  std::optional<std::string> types;
  std::int64_t types_line = 0;
  // Each header key and its line: a key given twice has no one value (other readers keep the
  // first or the last).
  std::vector<std::pair<std::string, std::int64_t>> key_lines;
  NameIndex keys;
  const auto key_of = [](const std::pair<std::string, std::int64_t>& k) -> std::string_view { return k.first; };
  // The words of the last '#' line that is no "key=value": LAMMPS's fix ave/time names its
  // columns so ("# TimeStep v_mu v_phi"), and its first row of numbers follows.
  std::vector<std::string> comment_words;
  // pandas (to_csv(encoding="utf-8-sig")) and Excel start a UTF-8 file with a byte order mark;
  // it is passed over, as pandas reads with utf-8-sig, not taken as part of a name or a key.
  in.skip_byte_order_mark();
  while (in.peek(line)) {
    if (trim(line).empty() || line.front() == '#') in.next(line);
    if (trim(line).empty()) continue;
    if (line.front() == '#') {
      // "# key=value" lines; other comments are not metadata.
      const auto body = trim(line.substr(1));
      const auto eq = body.find('=');
      if (eq == std::string_view::npos) {
        comment_words.clear();
        for (const auto word : split_fields(body)) comment_words.emplace_back(word);
      }
      if (eq == std::string_view::npos || eq == 0) continue;
      const auto key = body.substr(0, eq);
      if (key.find_first_of(" \t") != std::string_view::npos) continue;
      if (const auto first = keys.find(key_lines, key_of, key)) {
        in.fail("header key '" + printable(key) + "' is given twice (first on line " +
                std::to_string(key_lines[*first].second) + ")");
      }
      key_lines.emplace_back(key, in.line_number());
      keys.add(key_lines, key_of);
      if (key == "types") {
        types = std::string(body.substr(eq + 1));
        types_line = in.line_number();
      } else {
        h.meta.set(std::string(key), std::string(body.substr(eq + 1)));
      }
      continue;
    }
    const auto fields = split_fields(line);
    const bool numbers = std::all_of(fields.begin(), fields.end(), [](std::string_view f) { return parse_double(f); });
    const bool named = std::none_of(comment_words.begin(), comment_words.end(),
                                    [](const std::string& w) { return parse_double(w).has_value(); });
    if (numbers && named && !types && fields.size() == comment_words.size()) {
      h.tabs = line.find('\t') != std::string_view::npos;
      h.names = comment_words;  // and the line, not read, is the first row
      return h;
    }
    in.next(line);
    h.tabs = line.find('\t') != std::string_view::npos;
    for (const auto name : split_row(line, h.tabs)) {
      const auto n = trim(name);
      if (n.empty()) in.fail("an empty column name in the table's line of names");
      h.names.emplace_back(n);
    }
    if (const auto twice = first_repeated(h.names, [](std::string_view n) { return n; })) {
      in.fail("column '" + printable(h.names[*twice]) + "' is named twice in the table's line of names");
    }
    if (types) {
      for (const auto t : split_fields(*types)) {
        const auto type = type_named(t);
        if (!type) in.fail_at(types_line, "'" + printable(t) + "' is not a column type (real, integer, text)");
        h.types.push_back(*type);
      }
      if (h.types.size() != h.names.size()) {
        in.fail_at(types_line, "the types line gives " + std::to_string(h.types.size()) + " types for " +
                                   std::to_string(h.names.size()) + " columns");
      }
    }
    return h;
  }
  if (in.line_number() == 0) {
    std::string message = in.name();  // (not name() + "...": GCC 12 warns a false -Wrestrict on it)
    throw Error(message.append(": empty input"));
  }
  in.fail("a table with no line of column names");
}

}  // namespace kin::formats

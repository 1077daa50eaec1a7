#include "text_cells.hpp"

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

void append_cell(std::string& out, const Column& c, std::size_t i, std::string_view where) {
  switch (c.type()) {
    case ColumnType::Real: append_number(out, std::get<std::vector<double>>(c.data)[i]); return;
    case ColumnType::Integer: append_number(out, std::get<std::vector<std::int64_t>>(c.data)[i]); return;
    case ColumnType::Text: {
      const std::string& s = std::get<std::vector<std::string>>(c.data)[i];
      if (s.empty() || s.find_first_of(" \t\r\n") != std::string::npos) {
        throw Error(std::string(where) + ": text '" + s + "' in column '" + c.name +
                    "' cannot be written as one field (empty or has spaces)");
      }
      out += s;
      return;
    }
  }
}

void write_rows(std::string& buf, TextOutput& out, const std::vector<const Column*>& columns, std::size_t n,
                std::string_view where) {
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (k > 0) buf += ' ';
      if (columns[k] == nullptr) {
        buf += '0';
      } else {
        append_cell(buf, *columns[k], i, where);
      }
    }
    buf += '\n';
    if (buf.size() > (1 << 20)) {
      out.write(buf);
      buf.clear();
    }
  }
}

}  // namespace kin::formats

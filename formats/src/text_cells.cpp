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

}  // namespace kin::formats

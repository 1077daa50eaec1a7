// kin's tables in Python: kin.read_table (any kin table, with the types of its "# types=" line)
// and the conversion every statistic's table() goes through; the package makes DataFrames of
// them (python/kin/__init__.py).
#include "bindings.hpp"
#include "kin/formats/table.hpp"

namespace kin::python {

py::tuple table_to_python(const Table& table) {
  py::list meta, columns;
  for (const auto& [key, value] : table.meta.entries()) meta.append(py::make_tuple(key, value));
  for (const auto& column : table.columns()) {
    py::object values;
    switch (column.type()) {
      case ColumnType::Real: {
        const auto& v = std::get<std::vector<double>>(column.data);
        values = py::array_t<double>(v.size(), v.data());
        break;
      }
      case ColumnType::Integer: {
        const auto& v = std::get<std::vector<std::int64_t>>(column.data);
        values = py::array_t<std::int64_t>(v.size(), v.data());
        break;
      }
      case ColumnType::Text: values = py::cast(std::get<std::vector<std::string>>(column.data)); break;
    }
    columns.append(py::make_tuple(column.name, std::string(to_string(column.type())), values));
  }
  return py::make_tuple(meta, columns);
}

void bind_tables(py::module_& m) {
  m.def(
      "_read_table",
      [](const std::string& path) { return table_to_python(without_gil([&] { return formats::read_table(path); })); },
      py::arg("path"));
  m.def(
      "_table_text_of",
      [](const std::string& path) {
        return formats::table_text(without_gil([&] { return formats::read_table(path); }));
      },
      py::arg("path"), "A kin table's text as kin writes it (gzip and zstd read by their magic)");
}

}  // namespace kin::python

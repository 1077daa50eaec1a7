#include "kin/table.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "kin/error.hpp"

namespace kin {

namespace {

const std::string& name_of(const Column& c) { return c.name; }

template <class T>
const std::vector<T>& typed(const Column& c, ColumnType want) {
  if (c.type() != want) {
    throw Error("table column '" + c.name + "' is " + std::string(to_string(c.type())) + ", not " +
                std::string(to_string(want)));
  }
  return std::get<std::vector<T>>(c.data);
}

}  // namespace

std::vector<std::string> Table::names() const {
  std::vector<std::string> out;
  for (const auto& c : columns_) out.push_back(c.name);
  return out;
}

bool Table::has(std::string_view name) const { return index_.find(columns_, name_of, name).has_value(); }

const Column& Table::column(std::string_view name) const {
  if (const auto i = index_.find(columns_, name_of, name)) return columns_[*i];
  std::string have;
  for (const auto& c : columns_) have += (have.empty() ? "" : ", ") + c.name;
  throw Error("no column '" + std::string(name) + "' in the table (it has " + (have.empty() ? "none" : have) + ")");
}

Column& Table::add(std::string name, ColumnType type) {
  if (has(name)) throw Error("table column '" + name + "' added twice");
  Column c{std::move(name), {}};
  switch (type) {
    case ColumnType::Integer: c.data = std::vector<std::int64_t>(); break;
    case ColumnType::Real: c.data = std::vector<double>(); break;
    case ColumnType::Text: c.data = std::vector<std::string>(); break;
  }
  c.resize(rows());
  columns_.push_back(std::move(c));
  index_.add(columns_, name_of);
  return columns_.back();
}

std::vector<double>& Table::add_real(std::string name) {
  return std::get<std::vector<double>>(add(std::move(name), ColumnType::Real).data);
}

std::vector<std::int64_t>& Table::add_integer(std::string name) {
  return std::get<std::vector<std::int64_t>>(add(std::move(name), ColumnType::Integer).data);
}

std::vector<std::string>& Table::add_text(std::string name) {
  return std::get<std::vector<std::string>>(add(std::move(name), ColumnType::Text).data);
}

void Table::check() const {
  for (const auto& c : columns_) {
    if (c.size() != rows()) {
      throw Error("table column '" + c.name + "' has " + std::to_string(c.size()) + " cells, '" +
                  columns_.front().name + "' " + std::to_string(rows()));
    }
  }
}

std::span<const double> Table::real(std::string_view name) const {
  return typed<double>(column(name), ColumnType::Real);
}

std::span<const std::int64_t> Table::integer(std::string_view name) const {
  return typed<std::int64_t>(column(name), ColumnType::Integer);
}

std::span<const std::string> Table::text(std::string_view name) const {
  return typed<std::string>(column(name), ColumnType::Text);
}

std::vector<double> Table::numbers(std::string_view name) const {
  const Column& c = column(name);
  if (c.type() == ColumnType::Text) throw Error("table column '" + c.name + "' is text, not numbers");
  if (c.type() == ColumnType::Real) {
    const auto& v = std::get<std::vector<double>>(c.data);
    return {v.begin(), v.end()};
  }
  const auto& v = std::get<std::vector<std::int64_t>>(c.data);
  return {v.begin(), v.end()};
}

const std::string& Table::meta_text(std::string_view key) const {
  const std::string* v = meta.find(key);
  if (v == nullptr) throw Error("no '" + std::string(key) + "' in the table's header");
  return *v;
}

double Table::meta_number(std::string_view key) const {
  const auto v = meta.number(key);
  if (!v) throw Error("no '" + std::string(key) + "' in the table's header");
  return *v;
}

bool operator==(const Table& a, const Table& b) {
  if (!(a.meta == b.meta) || a.columns_.size() != b.columns_.size()) return false;
  for (std::size_t k = 0; k < a.columns_.size(); ++k) {
    const Column& ca = a.columns_[k];
    const Column& cb = b.columns_[k];
    if (ca.name != cb.name || ca.type() != cb.type() || ca.size() != cb.size()) return false;
    if (ca.type() != ColumnType::Real) {
      if (ca.data != cb.data) return false;
      continue;
    }
    const auto& x = std::get<std::vector<double>>(ca.data);
    const auto& y = std::get<std::vector<double>>(cb.data);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (std::isnan(x[i]) && std::isnan(y[i])) continue;
      if (std::bit_cast<std::uint64_t>(x[i]) != std::bit_cast<std::uint64_t>(y[i])) return false;
    }
  }
  return true;
}

}  // namespace kin

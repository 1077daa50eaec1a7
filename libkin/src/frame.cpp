#include "kin/frame.hpp"

#include <algorithm>
#include <array>
#include <bit>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

// omegax and omegay (3D) sit beside omegaz: a LAMMPS omegax omegay omegaz came out ordered
// omegaz omegax omegay, which no writer can keep as one angular-velocity vector.
constexpr std::array<std::string_view, 12> kCanonical = {"id", "type", "x",      "y",      "z",      "vx",
                                                         "vy", "vz",   "radius", "omegax", "omegay", "omegaz"};

const std::string& key_of(const Metadata::Entry& e) { return e.first; }
const std::string& name_of(const Column& c) { return c.name; }

template <class T>
std::span<T> typed(Column& c, ColumnType want) {
  if (c.type() != want) {
    throw Error("column '" + c.name + "' is " + std::string(to_string(c.type())) + ", not " +
                std::string(to_string(want)));
  }
  return std::get<std::vector<T>>(c.data);
}

template <class T>
std::span<const T> typed(const Column& c, ColumnType want) {
  return typed<T>(const_cast<Column&>(c), want);
}

}  // namespace

std::string_view to_string(ColumnType type) {
  switch (type) {
    case ColumnType::Integer: return "integer";
    case ColumnType::Real: return "real";
    case ColumnType::Text: return "text";
  }
  return "?";
}

std::size_t Column::size() const {
  return std::visit([](const auto& v) { return v.size(); }, data);
}

void Column::resize(std::size_t n) {
  std::visit([n](auto& v) { v.resize(n); }, data);
}

std::optional<int> canonical_rank(std::string_view name) {
  const auto it = std::find(kCanonical.begin(), kCanonical.end(), name);
  if (it == kCanonical.end()) return std::nullopt;
  return static_cast<int>(it - kCanonical.begin());
}

void Metadata::set(std::string key, std::string value) {
  if (const auto i = index_.find(entries_, key_of, key)) {
    entries_[*i].second = std::move(value);
    return;
  }
  entries_.emplace_back(std::move(key), std::move(value));
  index_.add(entries_, key_of);
}

void Metadata::set(std::string key, double value) { set(std::move(key), format_number(value)); }

const std::string* Metadata::find(std::string_view key) const {
  const auto i = index_.find(entries_, key_of, key);
  return i ? &entries_[*i].second : nullptr;
}

std::optional<double> Metadata::number(std::string_view key) const {
  const std::string* v = find(key);
  if (v == nullptr) return std::nullopt;
  const auto x = parse_double(*v);
  if (!x) throw Error("metadata '" + std::string(key) + "' is not a number: '" + *v + "'");
  return x;
}

void Metadata::erase(std::string_view key) {
  if (std::erase_if(entries_, [key](const Entry& e) { return e.first == key; }) > 0) index_.rebuild(entries_, key_of);
}

void Metadata::clear() {
  entries_.clear();
  index_.clear();
}

void Frame::resize(std::size_t n) {
  n_ = n;
  for (auto& c : columns_) c.resize(n);
}

void Frame::clear() {
  for (Column& c : columns_) {
    if (auto* v = std::get_if<std::vector<double>>(&c.data)) {
      spares_.reals.push_back(std::move(*v));
    } else if (auto* k = std::get_if<std::vector<std::int64_t>>(&c.data)) {
      spares_.integers.push_back(std::move(*k));
    }
  }
  columns_.clear();
  index_.clear();
  meta.clear();
  n_ = 0;
  step = 0;
  time = std::numeric_limits<double>::quiet_NaN();
  box = Box{};
  dim = 3;
}

std::optional<std::size_t> Frame::index_of(std::string_view name) const { return index_.find(columns_, name_of, name); }

const Column& Frame::column(std::string_view name) const {
  const auto i = index_of(name);
  if (!i) throw Error("no column '" + std::string(name) + "' in the frame");
  return columns_[*i];
}

Column& Frame::column_mut(std::string_view name) { return const_cast<Column&>(column(name)); }

Column& Frame::add(std::string_view name, ColumnType type) {
  if (const auto i = index_of(name)) {
    Column& c = columns_[*i];
    if (c.type() != type) {
      throw Error("column '" + std::string(name) + "' exists as " + std::string(to_string(c.type())) + ", not " +
                  std::string(to_string(type)));
    }
    return c;
  }
  Column c{std::string(name), {}};
  // New columns are zero (or empty), in storage left by clear() when there is some.
  auto from_spares = [this](auto& pool) {
    auto v = std::move(pool.back());
    pool.pop_back();
    v.assign(n_, 0);
    return v;
  };
  switch (type) {
    case ColumnType::Integer:
      c.data = spares_.integers.empty() ? std::vector<std::int64_t>(n_) : from_spares(spares_.integers);
      break;
    case ColumnType::Real: c.data = spares_.reals.empty() ? std::vector<double>(n_) : from_spares(spares_.reals); break;
    case ColumnType::Text: c.data = std::vector<std::string>(n_); break;
  }
  // Canonical columns go before the first column of higher rank and before every extra one.
  auto pos = columns_.end();
  if (const auto rank = canonical_rank(name)) {
    pos = std::find_if(columns_.begin(), columns_.end(), [&](const Column& other) {
      const auto r = canonical_rank(other.name);
      return !r || *r > *rank;
    });
  }
  if (pos == columns_.end()) {
    columns_.push_back(std::move(c));
    index_.add(columns_, name_of);
    return columns_.back();
  }
  const auto inserted = columns_.insert(pos, std::move(c));
  index_.rebuild(columns_, name_of);  // the columns after it moved
  return *inserted;
}

std::span<double> Frame::add_real(std::string_view name) {
  return typed<double>(add(name, ColumnType::Real), ColumnType::Real);
}

std::span<std::int64_t> Frame::add_integer(std::string_view name) {
  return typed<std::int64_t>(add(name, ColumnType::Integer), ColumnType::Integer);
}

void Frame::remove(std::string_view name) {
  if (std::erase_if(columns_, [name](const Column& c) { return c.name == name; }) > 0) {
    index_.rebuild(columns_, name_of);
  }
}

void Frame::select(const std::vector<std::string>& names) {
  for (const auto& n : names) column(n);  // throws on a missing one
  std::erase_if(columns_,
                [&](const Column& c) { return std::find(names.begin(), names.end(), c.name) == names.end(); });
  index_.rebuild(columns_, name_of);
}

std::span<const double> Frame::real(std::string_view name) const {
  return typed<double>(column(name), ColumnType::Real);
}
std::span<double> Frame::real(std::string_view name) { return typed<double>(column_mut(name), ColumnType::Real); }
std::span<const std::int64_t> Frame::integer(std::string_view name) const {
  return typed<std::int64_t>(column(name), ColumnType::Integer);
}
std::span<std::int64_t> Frame::integer(std::string_view name) {
  return typed<std::int64_t>(column_mut(name), ColumnType::Integer);
}
std::span<const std::string> Frame::text(std::string_view name) const {
  return typed<std::string>(column(name), ColumnType::Text);
}
std::span<std::string> Frame::text(std::string_view name) {
  return typed<std::string>(column_mut(name), ColumnType::Text);
}

namespace {
// Bitwise comparison of reals, so that NaN == NaN and -0 != +0: "bit-identical" means this.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) {
           return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
         });
}
}  // namespace

bool operator==(const Frame& a, const Frame& b) {
  if (a.step != b.step || a.dim != b.dim || a.n_ != b.n_ || !(a.box == b.box) || !(a.meta == b.meta) ||
      a.columns_.size() != b.columns_.size()) {
    return false;
  }
  if (std::bit_cast<std::uint64_t>(a.time) != std::bit_cast<std::uint64_t>(b.time)) return false;
  for (std::size_t i = 0; i < a.columns_.size(); ++i) {
    const Column& ca = a.columns_[i];
    const Column& cb = b.columns_[i];
    if (ca.name != cb.name || ca.type() != cb.type()) return false;
    if (ca.type() == ColumnType::Real) {
      if (!same_bits(std::get<1>(ca.data), std::get<1>(cb.data))) return false;
    } else if (ca.data != cb.data) {
      return false;
    }
  }
  return true;
}

std::span<const double> Frame::numbers(std::string_view name, std::vector<double>& converted) const {
  const Column& c = column(name);
  if (const auto* integers = std::get_if<std::vector<std::int64_t>>(&c.data)) {
    converted.assign(integers->begin(), integers->end());
    return converted;
  }
  return real(name);
}

}  // namespace kin

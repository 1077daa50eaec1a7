#pragma once
// Frame: one snapshot of a particle system, as structure of arrays.
//
// Columns are named and typed (integer, real or text) and kept in a stable order: the
// canonical columns first (id type x y z vx vy vz radius omegax omegay omegaz), then every other column in
// the order it was added. A tool adds its columns and passes the frame on.
// Metadata is an ordered string map with typed accessors; documented keys: pressure, density,
// mean_diameter, strain, inertial_number, and ids=order where the reader numbered the rows (the
// file holds no ids). The Lees-Edwards shear rate lives on the Box.
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "kin/box.hpp"
#include "kin/name_index.hpp"

namespace kin {

enum class ColumnType { Integer, Real, Text };

std::string_view to_string(ColumnType type);

struct Column {
  std::string name;
  std::variant<std::vector<std::int64_t>, std::vector<double>, std::vector<std::string>> data;

  ColumnType type() const { return static_cast<ColumnType>(data.index()); }
  std::size_t size() const;
  void resize(std::size_t n);
};

// Rank of a canonical column name (0..11), or nullopt for any other name.
std::optional<int> canonical_rank(std::string_view name);

class Metadata {
 public:
  using Entry = std::pair<std::string, std::string>;

  void set(std::string key, std::string value);
  void set(std::string key, double value);  // shortest round-trip text
  bool has(std::string_view key) const { return find(key) != nullptr; }
  const std::string* find(std::string_view key) const;
  // The value as a number; throws kin::Error if present but not numeric.
  std::optional<double> number(std::string_view key) const;
  void erase(std::string_view key);
  const std::vector<Entry>& entries() const { return entries_; }
  bool empty() const { return entries_.empty(); }
  void clear();
  friend bool operator==(const Metadata& a, const Metadata& b) { return a.entries_ == b.entries_; }

 private:
  std::vector<Entry> entries_;  // insertion order, keys unique
  NameIndex index_;             // of entries_' keys
};

class Frame {
 public:
  std::int64_t step = 0;
  double time = std::numeric_limits<double>::quiet_NaN();  // NaN: the source had no time
  Box box;
  int dim = 3;
  Metadata meta;

  std::size_t size() const { return n_; }
  // Sets the particle count; every column is resized (new entries zero or empty).
  void resize(std::size_t n);
  // Room for this many columns, so that adding them moves none (a reader adding 10^5).
  void reserve(std::size_t columns) { columns_.reserve(columns); }
  // Removes all columns and metadata. Their storage is kept for the columns added next (a
  // reader filling the same Frame frame after frame allocates nothing after the first).
  void clear();

  bool has(std::string_view name) const { return index_of(name).has_value(); }
  const std::vector<Column>& columns() const { return columns_; }
  const Column& column(std::string_view name) const;
  std::optional<std::size_t> index_of(std::string_view name) const;

  // Adds a column of the given type (sized n) at its stable place, or returns the existing one
  // if it has that type; throws if it exists with another type. Adding or removing a column
  // leaves the other columns' data where it is: views into them stay valid (resize() does not).
  Column& add(std::string_view name, ColumnType type);
  std::span<double> add_real(std::string_view name);
  std::span<std::int64_t> add_integer(std::string_view name);
  void remove(std::string_view name);
  // Keeps only the named columns (in their stable order); throws on a name not present.
  void select(const std::vector<std::string>& names);

  // Typed views; throw kin::Error naming the column when it is missing or of another type.
  std::span<const double> real(std::string_view name) const;
  std::span<double> real(std::string_view name);
  std::span<const std::int64_t> integer(std::string_view name) const;
  std::span<std::int64_t> integer(std::string_view name);
  std::span<const std::string> text(std::string_view name) const;
  std::span<std::string> text(std::string_view name);
  // A real or integer column's values as doubles: a view of a real column, an integer one's
  // values converted into `converted` (integers exactly up to 2^53). Throws as real() does.
  std::span<const double> numbers(std::string_view name, std::vector<double>& converted) const;

  friend bool operator==(const Frame&, const Frame&);

 private:
  Column& column_mut(std::string_view name);
  // Storage of cleared columns, reused by add(); never copied with the frame.
  struct Spares {
    std::vector<std::vector<double>> reals;
    std::vector<std::vector<std::int64_t>> integers;
    Spares() = default;
    Spares(const Spares&) {}
    Spares& operator=(const Spares&) { return *this; }
    Spares(Spares&&) noexcept = default;
    Spares& operator=(Spares&&) noexcept = default;
  };
  std::size_t n_ = 0;
  std::vector<Column> columns_;
  NameIndex index_;  // of columns_' names
  Spares spares_;
};

}  // namespace kin

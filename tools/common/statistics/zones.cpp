// kin-zones' report: per pair of columns the outliers of each and of both (exact counts), and
// the grains counted, beside the fractions and coincidences.
#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

void ZonesResult::write(TableWriter& table) const {
  const Coincidence& c = *counts;
  write_part(table, part);
  table.meta("k", k);
  table.meta("grains", c.grains());
  table.columns({{"a", ColumnType::Text},
                 {"b", ColumnType::Text},
                 {"fraction_a", ColumnType::Real},
                 {"fraction_b", ColumnType::Real},
                 {"coincidence", ColumnType::Real},
                 {"chance", ColumnType::Real},
                 {"ratio", ColumnType::Real},
                 {"outliers_a", ColumnType::Integer},
                 {"outliers_b", ColumnType::Integer},
                 {"both", ColumnType::Integer}});
  for (std::size_t a = 0; a < columns.size(); ++a) {
    for (std::size_t b = a; b < columns.size(); ++b) {
      const double coincidence = c.coincidence(a, b), chance = c.chance(a, b);
      table.cell(columns[a]).cell(columns[b]).cell(c.fraction(a)).cell(c.fraction(b));
      table.cell(coincidence).cell(chance).cell(coincidence / chance);
      table.cell(c.outliers(a)).cell(c.outliers(b)).cell(c.both(a, b));
      table.end_row();
    }
  }
}

ZonesResult ZonesResult::read(const Table& t) {
  ZonesResult r;
  r.k = t.meta_number("k");
  const auto a = t.text("a"), b = t.text("b");
  const auto out_a = t.integer("outliers_a"), both = t.integer("both");
  // Rows are the pairs (a, b), b from a on: the diagonal rows name the columns in order.
  for (std::size_t row = 0; row < a.size(); ++row) {
    if (a[row] == b[row]) r.columns.push_back(a[row]);
  }
  const std::size_t n = r.columns.size();
  if (a.size() != n * (n + 1) / 2) throw Error("the report's pairs are not every pair of its columns");
  std::vector<std::int64_t> outliers(n, 0);
  std::vector<std::vector<std::int64_t>> pairs(n, std::vector<std::int64_t>(n, 0));
  std::size_t row = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i; j < n; ++j, ++row) {
      if (a[row] != r.columns[i] || b[row] != r.columns[j]) throw Error("the report's pairs are out of order");
      if (i == j) outliers[i] = out_a[row];
      pairs[i][j] = pairs[j][i] = both[row];
    }
  }
  r.counts = Coincidence::from_counts(static_cast<std::int64_t>(t.meta_number("grains")), std::move(outliers), pairs);
  r.part = read_part(t);
  return r;
}

void ZonesResult::merge(const ZonesResult& o) {
  require_same("k", format_number(o.k), format_number(k));
  require_same("columns", join(o.columns), join(columns));
  merge_parts(part, o.part);
  counts->merge(*o.counts);
}

}  // namespace kin::tools

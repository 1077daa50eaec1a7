// The zones' report: per pair of columns the outliers of each and of both (exact counts), and
// the grains counted, beside the fractions and coincidences.
#include "kin/statistics/zones.hpp"

#include <cmath>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

ZonesStatistic::ZonesStatistic(ZonesSettings settings)
    : settings_(std::move(settings)), counts_(settings_.columns.size()) {}

void ZonesStatistic::reset() {
  counts_.reset();
  set_part(std::nullopt);
}

ZonesStatistic::Flags ZonesStatistic::flags(const Frame& frame) const {
  Flags f;
  for (const auto& name : settings_.columns) {
    if (!frame.has(name)) throw Error("no column '" + name + "'");
    const auto values = frame.real(name);
    f.zone.push_back(outlier_flags(values, settings_.k));
    f.valid.emplace_back(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) f.valid.back()[i] = !std::isnan(values[i]);
  }
  return f;
}

void ZonesStatistic::add_flags(const Flags& flags) { counts_.add(flags.zone, flags.valid); }

void ZonesStatistic::add(const Frame& frame) { add_flags(flags(frame)); }

Table ZonesStatistic::table() const {
  const Coincidence& c = counts_;
  const auto& columns = settings_.columns;
  Table t;
  set_meta(t, "statistic", std::string(kName));
  write_part(t);
  set_meta(t, "k", settings_.k);
  set_meta(t, "grains", c.grains());
  auto& a_col = t.add_text("a");
  auto& b_col = t.add_text("b");
  auto& fraction_a = t.add_real("fraction_a");
  auto& fraction_b = t.add_real("fraction_b");
  auto& coincidence = t.add_real("coincidence");
  auto& chance = t.add_real("chance");
  auto& ratio = t.add_real("ratio");
  auto& outliers_a = t.add_integer("outliers_a");
  auto& outliers_b = t.add_integer("outliers_b");
  auto& both = t.add_integer("both");
  for (std::size_t a = 0; a < columns.size(); ++a) {
    for (std::size_t b = a; b < columns.size(); ++b) {
      a_col.push_back(columns[a]);
      b_col.push_back(columns[b]);
      fraction_a.push_back(c.fraction(a));
      fraction_b.push_back(c.fraction(b));
      coincidence.push_back(c.coincidence(a, b));
      chance.push_back(c.chance(a, b));
      ratio.push_back(c.coincidence(a, b) / c.chance(a, b));
      outliers_a.push_back(c.outliers(a));
      outliers_b.push_back(c.outliers(b));
      both.push_back(c.both(a, b));
    }
  }
  return t;
}

std::unique_ptr<Statistic> ZonesStatistic::from_table(const Table& t) {
  ZonesSettings settings;
  settings.k = t.meta_number("k");
  const auto a = t.text("a"), b = t.text("b");
  const auto out_a = t.integer("outliers_a"), both = t.integer("both");
  // Rows are the pairs (a, b), b from a on: the diagonal rows name the columns in order.
  for (std::size_t row = 0; row < a.size(); ++row) {
    if (a[row] == b[row]) settings.columns.push_back(a[row]);
  }
  const std::size_t n = settings.columns.size();
  if (a.size() != n * (n + 1) / 2) throw Error("the report's pairs are not every pair of its columns");
  std::vector<std::int64_t> outliers(n, 0);
  std::vector<std::vector<std::int64_t>> pairs(n, std::vector<std::int64_t>(n, 0));
  std::size_t row = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i; j < n; ++j, ++row) {
      if (a[row] != settings.columns[i] || b[row] != settings.columns[j]) {
        throw Error("the report's pairs are out of order");
      }
      if (i == j) outliers[i] = out_a[row];
      pairs[i][j] = pairs[j][i] = both[row];
    }
  }
  auto r = std::make_unique<ZonesStatistic>(std::move(settings));
  r->counts_ = Coincidence::from_counts(static_cast<std::int64_t>(t.meta_number("grains")), std::move(outliers), pairs);
  r->read_part(t);
  return r;
}

void ZonesStatistic::merge(const Statistic& other) {
  const auto& o = same_statistic<ZonesStatistic>(*this, other);
  require_same("k", format_number(o.settings_.k), format_number(settings_.k));
  require_same("columns", join(o.settings_.columns), join(settings_.columns));
  merge_part(o);
  counts_.merge(o.counts_);
}

}  // namespace kin

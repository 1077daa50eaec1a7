// kin-rev's table: per column and width, the sum of the cells' sigma and the count of cells
// (exact), beside <sigma>, the ratio to the largest width and W0.
#include <cmath>
#include <cstdio>

#include "common/cli.hpp"
#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

void RevResult::write(TableWriter& table) const {
  const bool three = dimension == 3;
  write_part(table, part);
  table.meta("ddof", static_cast<std::int64_t>(ddof));
  table.meta("diameter", diameter);
  table.meta("dimension", static_cast<std::int64_t>(dimension));
  table.meta("cells", cells);
  table.meta("thresholds", threshold_text);
  if (!widths_cut.empty()) table.meta("widths_cut", widths_cut);
  for (const auto& e : entries) {
    const auto& r = e.curve;
    std::vector<double> mean(r.widths.size());
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] = r.mean_sigma(k);
    table.meta(e.column + ".frames", r.frames);
    table.meta(e.column + ".values", r.values);
    table.meta(e.column + ".nan", r.nan_values);
    for (const double t : thresholds) {
      const auto w0 = rev_size(r.widths, mean, t);
      char key[160];
      std::snprintf(key, sizeof key, "%s.W0_%g", e.column.c_str(), t);
      table.meta(key, w0 ? *w0 : std::nan(""));
      if (!w0) warn(e.column + ": the curve never reaches " + std::to_string(t) + " of its last value");
    }
  }
  std::vector<std::pair<std::string, ColumnType>> names{{"column", ColumnType::Text}, {"W", ColumnType::Real},
                                                        {"sigma", ColumnType::Real},  {"cells", ColumnType::Integer},
                                                        {"ratio", ColumnType::Real},  {"cell_x", ColumnType::Real},
                                                        {"cell_y", ColumnType::Real}};
  if (three) names.emplace_back("cell_z", ColumnType::Real);
  for (const char* n : {"sigma_sum"}) names.emplace_back(n, ColumnType::Real);
  for (const char* n : {"frames", "values", "nan"}) names.emplace_back(n, ColumnType::Integer);
  table.columns(names);
  for (const auto& e : entries) {
    const auto& r = e.curve;
    std::size_t last = 0;
    for (std::size_t k = 0; k < r.widths.size(); ++k) {
      if (r.widths[k] > r.widths[last]) last = k;
    }
    const double top = r.mean_sigma(last);
    for (std::size_t k = 0; k < r.widths.size(); ++k) {
      table.cell(e.column).cell(r.widths[k]).cell(r.mean_sigma(k)).cell(r.cells[k]).cell(r.mean_sigma(k) / top);
      table.cell(r.cell_x[k]).cell(r.cell_y[k]);
      if (three) table.cell(r.cell_z[k]);
      table.cell(r.sigma_sum[k]).cell(r.frames).cell(r.values).cell(r.nan_values);
      table.end_row();
    }
  }
}

RevResult RevResult::read(const Table& t) {
  RevResult r;
  r.ddof = static_cast<int>(t.meta_number("ddof"));
  r.diameter = t.meta_number("diameter");
  r.dimension = static_cast<int>(t.meta_number("dimension"));
  r.cells = t.meta_text("cells");
  r.threshold_text = t.meta_text("thresholds");
  if (const auto* cut = t.meta.find("widths_cut")) r.widths_cut = *cut;
  r.part = read_part(t);
  for (const auto& item : split_list(r.threshold_text)) {
    const auto v = parse_double(item);
    if (!v) throw Error("threshold '" + item + "' is not a number");
    r.thresholds.push_back(*v);
  }
  const auto names = t.text("column");
  const auto w = t.numbers("W"), sums = t.numbers("sigma_sum"), cx = t.numbers("cell_x"), cy = t.numbers("cell_y");
  const auto cz = t.has("cell_z") ? t.numbers("cell_z") : std::vector<double>(names.size(), 0.0);
  const auto cells = t.integer("cells"), frames = t.integer("frames"), values = t.integer("values"),
             nan = t.integer("nan");
  for (std::size_t row = 0; row < names.size(); ++row) {
    if (r.entries.empty() || r.entries.back().column != names[row]) {
      for (const auto& e : r.entries) {
        if (e.column == names[row]) throw Error("column '" + names[row] + "''s widths come in two runs of rows");
      }
      r.entries.push_back({names[row], {}});
      auto& c = r.entries.back().curve;
      c.frames = frames[row], c.values = values[row], c.nan_values = nan[row];
    }
    auto& c = r.entries.back().curve;
    c.widths.push_back(w[row]);
    c.sigma_sum.push_back(sums[row]);
    c.cells.push_back(cells[row]);
    c.cell_x.push_back(cx[row]);
    c.cell_y.push_back(cy[row]);
    c.cell_z.push_back(cz[row]);
  }
  return r;
}

void RevResult::merge(const RevResult& o) {
  require_same("ddof", std::to_string(o.ddof), std::to_string(ddof));
  require_same("diameter", format_number(o.diameter), format_number(diameter));
  require_same("dimension", std::to_string(o.dimension), std::to_string(dimension));
  require_same("cells", o.cells, cells);
  require_same("thresholds", o.threshold_text, threshold_text);
  std::vector<std::string> mine, theirs;
  for (const auto& e : entries) mine.push_back(e.column);
  for (const auto& e : o.entries) theirs.push_back(e.column);
  require_same("columns", join(theirs), join(mine));
  for (std::size_t k = 0; k < entries.size(); ++k) {
    require_same("widths", join(o.entries[k].curve.widths), join(entries[k].curve.widths));
  }
  merge_parts(part, o.part);  // after the settings: their message says more
  for (std::size_t k = 0; k < entries.size(); ++k) entries[k].curve.merge(o.entries[k].curve);
}

}  // namespace kin::tools

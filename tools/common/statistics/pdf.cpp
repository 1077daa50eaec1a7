// kin-pdf's table: the moments' exact state (count, nan, mean, m2, m3, m4, min, max) and the
// histogram's counts (rows, and below/above) beside the derived numbers.
#include <cmath>
#include <numbers>

#include "common/statistics.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

namespace {

std::string range_text(const std::optional<std::pair<double, double>>& range) {
  return range ? format_number(range->first) + ":" + format_number(range->second) : "auto";
}

}  // namespace

void PdfResult::write(TableWriter& table) const {
  write_part(table, part);
  table.meta("frames", frames);
  table.meta("units", units);
  if (!unit_scales.empty()) table.meta("unit_scales", unit_scales);
  table.meta("bins", static_cast<std::int64_t>(bins));
  table.meta("range", range_text(range));
  table.meta("ddof", std::int64_t{0});
  for (const auto& e : entries) {
    const auto& m = e.moments;
    const auto s = m.state();
    const auto& h = e.histogram;
    table.meta(e.column + ".count", m.count());
    table.meta(e.column + ".nan", m.nan_count());
    table.meta(e.column + ".mean", m.mean());
    table.meta(e.column + ".std", m.stddev());
    table.meta(e.column + ".skewness", m.skewness());
    table.meta(e.column + ".kurtosis", m.kurtosis());
    table.meta(e.column + ".min", m.min());
    table.meta(e.column + ".max", m.max());
    table.meta(e.column + ".outside", h.below() + h.above());
    // The exact state, for kin-merge.
    table.meta(e.column + ".m2", s.m2);
    table.meta(e.column + ".m3", s.m3);
    table.meta(e.column + ".m4", s.m4);
    table.meta(e.column + ".lo", h.lo());
    table.meta(e.column + ".hi", h.hi());
    table.meta(e.column + ".below", h.below());
    table.meta(e.column + ".above", h.above());
  }
  std::vector<std::pair<std::string, ColumnType>> header{
      {"column", ColumnType::Text}, {"x", ColumnType::Real}, {"pdf", ColumnType::Real}, {"count", ColumnType::Integer}};
  if (fits) {
    header.emplace_back("normal", ColumnType::Real);
    header.emplace_back("laplace", ColumnType::Real);
  }
  table.columns(header);
  for (const auto& e : entries) {
    const auto& h = e.histogram;
    const double mean = e.moments.mean(), sd = e.moments.stddev(), b = sd / std::numbers::sqrt2;
    for (int k = 0; k < h.bins(); ++k) {
      const double x = h.centre(k);
      table.cell(e.column).cell(x).cell(h.density(k)).cell(h.count(k));
      if (fits) {
        table.cell(std::exp(-0.5 * (x - mean) * (x - mean) / (sd * sd)) / (sd * std::sqrt(2.0 * std::numbers::pi)));
        table.cell(std::exp(-std::abs(x - mean) / b) / (2.0 * b));
      }
      table.end_row();
    }
  }
}

PdfResult PdfResult::read(const Table& t) {
  PdfResult r;
  r.frames = static_cast<std::int64_t>(t.meta_number("frames"));
  r.units = t.meta_text("units");
  if (const auto* scales = t.meta.find("unit_scales")) r.unit_scales = *scales;
  r.part = read_part(t);
  if (r.part && r.part->frames() != r.frames) {
    throw Error("frames=" + std::to_string(r.frames) + ", but its part record holds " +
                std::to_string(r.part->frames()) + " frames");
  }
  r.bins = static_cast<int>(t.meta_number("bins"));
  const std::string range = t.meta_text("range");
  if (range != "auto") {
    const auto colon = range.find(':');
    const auto lo = parse_double(range.substr(0, colon));
    const auto hi = colon == std::string::npos ? std::nullopt : parse_double(range.substr(colon + 1));
    if (!lo || !hi) throw Error("range '" + range + "' is not LO:HI");
    r.range = std::pair{*lo, *hi};
  }
  r.fits = t.has("normal");
  const auto names = t.text("column");
  const auto counts = t.integer("count");
  const auto xs = t.real("x");
  std::vector<std::string> order;
  for (const auto& n : names) {
    if (order.empty() || order.back() != n) order.push_back(n);
  }
  std::size_t row = 0;
  for (const auto& c : order) {
    Moments::State s;
    s.count = static_cast<std::int64_t>(t.meta_number(c + ".count"));
    s.nan = static_cast<std::int64_t>(t.meta_number(c + ".nan"));
    s.mean = t.meta_number(c + ".mean");
    s.m2 = t.meta_number(c + ".m2");
    s.m3 = t.meta_number(c + ".m3");
    s.m4 = t.meta_number(c + ".m4");
    s.min = t.meta_number(c + ".min");
    s.max = t.meta_number(c + ".max");
    std::vector<std::int64_t> bins;
    const std::size_t first = row;
    for (; row < names.size() && names[row] == c; ++row) bins.push_back(counts[row]);
    if (static_cast<int>(bins.size()) != r.bins) {
      throw Error("column '" + c + "' has " + std::to_string(bins.size()) + " bins, the header says " +
                  std::to_string(r.bins));
    }
    const auto below = static_cast<std::int64_t>(t.meta_number(c + ".below"));
    const auto above = static_cast<std::int64_t>(t.meta_number(c + ".above"));
    // A table edited or put together by hand must not merge into a wrong answer: the count is the
    // histogram's (every value is in a bin or outside it), the rows are the bins in order.
    std::int64_t binned = below + above;
    for (const auto n : bins) binned += n;
    if (binned != s.count) {
      throw Error(c + ".count is " + std::to_string(s.count) + ", but its histogram holds " + std::to_string(binned) +
                  " values (bins, below and above)");
    }
    auto histogram = Histogram::from_counts(t.meta_number(c + ".lo"), t.meta_number(c + ".hi"), std::move(bins), below,
                                            above, r.range ? s.nan : 0);
    for (int k = 0; k < r.bins; ++k) {
      const double want = histogram.centre(k), got = xs[first + static_cast<std::size_t>(k)];
      if (std::abs(got - want) > 1e-9 * std::max(1.0, std::abs(want))) {
        throw Error("row " + std::to_string(first + static_cast<std::size_t>(k) + 1) + " of column '" + c +
                    "' has x = " + format_number(got) + ", bin " + std::to_string(k) + "'s centre is " +
                    format_number(want) + " (rows out of order?)");
      }
    }
    r.entries.push_back({c, Moments::from_state(s), std::move(histogram)});
  }
  if (row != names.size()) throw Error("a column's bins come in two runs of rows");
  return r;
}

void PdfResult::merge(const PdfResult& o) {
  if (!range || !o.range) {
    throw Error(
        "a table made without --range has bins over its own min:max, which other parts' do not share: "
        "give the same --range to every part to merge them");
  }
  require_same("range", range_text(o.range), range_text(range));
  require_same("bins", std::to_string(o.bins), std::to_string(bins));
  require_same("units", o.units, units);
  require_same("unit_scales", o.unit_scales.empty() ? "none" : o.unit_scales,
               unit_scales.empty() ? "none" : unit_scales);
  require_same("fits", o.fits ? "yes" : "no", fits ? "yes" : "no");
  std::vector<std::string> mine, theirs;
  for (const auto& e : entries) mine.push_back(e.column);
  for (const auto& e : o.entries) theirs.push_back(e.column);
  require_same("columns", join(theirs), join(mine));
  merge_parts(part, o.part);  // after the settings: their message says more
  for (std::size_t k = 0; k < entries.size(); ++k) {
    entries[k].moments.merge(o.entries[k].moments);
    entries[k].histogram.merge(o.entries[k].histogram);
  }
  frames += o.frames;
}

}  // namespace kin::tools

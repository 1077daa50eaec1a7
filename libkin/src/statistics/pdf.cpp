// The PDF's table: the moments' exact state (count, nan, mean, m2, m3, m4, min, max) and the
// histogram's counts (rows, and below/above) beside the derived numbers.
#include "kin/statistics/pdf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/pairs.hpp"

namespace kin {

namespace {

std::string range_text(const std::optional<std::pair<double, double>>& range) {
  return range ? format_number(range->first) + ":" + format_number(range->second) : "auto";
}

std::optional<std::pair<double, double>> parse_range(const std::string& range) {
  if (range == "auto") return std::nullopt;
  const auto colon = range.find(':');
  const auto lo = parse_double(range.substr(0, colon));
  const auto hi = colon == std::string::npos ? std::nullopt : parse_double(range.substr(colon + 1));
  if (!lo || !hi) throw Error("range '" + range + "' is not LO:HI");
  return std::pair{*lo, *hi};
}

}  // namespace

PdfStatistic::PdfStatistic(PdfSettings settings)
    : settings_(std::move(settings)), unit_scales_(unit_scales(settings_.units)), entries_(settings_.columns.size()) {
  reset();
}

void PdfStatistic::reset() {
  for (auto& e : entries_) {
    e = Entry{};
    if (settings_.range) e.histogram.emplace(settings_.range->first, settings_.range->second, settings_.bins);
  }
  frames_ = 0;
  rows_.reset(), pairs_cutoff_.reset(), pairs_shear_rate_.reset();
  set_part(std::nullopt);
}

void PdfStatistic::add(const Frame& frame) {
  ++frames_;
  const PairRows rows = pair_rows(frame);
  rows_.observe(rows.rows);
  if (rows.rows == "pairs") pairs_cutoff_.observe(rows.cutoff), pairs_shear_rate_.observe(rows.shear_rate);
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const std::string& name = settings_.columns[k];
    if (!frame.has(name)) throw Error("no column '" + name + "'");
    const double factor = unit_factor(settings_.units, frame, name);
    std::vector<double> converted;
    const auto values = frame.numbers(name, converted);
    auto& e = entries_[k];
    for (const double value : values) {
      const double v = factor * value;
      e.moments.add(v);
      if (e.histogram) {
        e.histogram->add(v);
      } else if (!std::isnan(v)) {
        e.values.push_back(v);
      }
    }
  }
}

Histogram PdfStatistic::histogram(std::size_t column) const {
  const Entry& e = entries_[column];
  if (e.histogram) return *e.histogram;
  const double lo = e.moments.count() ? e.moments.min() : 0.0;
  double hi = e.moments.count() ? e.moments.max() : 1.0;
  if (!(hi > lo)) hi = lo + 1.0;
  Histogram h(lo, hi, settings_.bins);
  for (const double v : e.values) h.add(v);
  return h;
}

void PdfStatistic::require_result() const {
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const Moments& m = entries_[k].moments;
    if (m.count() > 0) continue;
    const std::string why = m.nan_count() > 0 ? "all " + std::to_string(m.nan_count()) + " of its values are NaN"
                                              : "the frames have no grains";
    throw Error("column '" + settings_.columns[k] + "' has nothing to histogram: " + why);
  }
}

std::vector<std::string> PdfStatistic::warnings() const {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < entries_.size() && settings_.fits; ++k) {
    if (!(entries_[k].moments.stddev() > 0.0)) {
      out.push_back("--fits: column '" + settings_.columns[k] +
                    "' has standard deviation 0 (every value equal): its normal and Laplace densities are nan");
    }
  }
  return out;
}

Table PdfStatistic::table() const {
  Table t;
  set_meta(t, "statistic", std::string(kName));
  write_part(t);
  set_meta(t, "frames", frames_);
  set_meta(t, "rows", rows_.text("grains"));
  if (pairs_cutoff_.seen()) set_meta(t, "pairs_cutoff", pairs_cutoff_.text());
  if (pairs_shear_rate_.seen()) set_meta(t, "pairs_shear_rate", pairs_shear_rate_.text());
  set_meta(t, "units", settings_.units.system);
  if (!unit_scales_.empty()) set_meta(t, "unit_scales", unit_scales_);
  set_meta(t, "bins", std::int64_t{settings_.bins});
  set_meta(t, "range", range_text(settings_.range));
  set_meta(t, "ddof", std::int64_t{0});
  std::vector<Histogram> histograms;
  for (std::size_t k = 0; k < entries_.size(); ++k) histograms.push_back(histogram(k));
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const std::string& c = settings_.columns[k];
    const auto& m = entries_[k].moments;
    const auto s = m.state();
    const auto& h = histograms[k];
    set_meta(t, c + ".count", m.count());
    set_meta(t, c + ".nan", m.nan_count());
    set_meta(t, c + ".mean", m.mean());
    set_meta(t, c + ".std", m.stddev());
    set_meta(t, c + ".skewness", m.skewness());
    set_meta(t, c + ".kurtosis", m.kurtosis());
    set_meta(t, c + ".min", m.min());
    set_meta(t, c + ".max", m.max());
    set_meta(t, c + ".outside", h.below() + h.above());
    // The exact state, for a merge.
    set_meta(t, c + ".m2", s.m2);
    set_meta(t, c + ".m3", s.m3);
    set_meta(t, c + ".m4", s.m4);
    set_meta(t, c + ".lo", h.lo());
    set_meta(t, c + ".hi", h.hi());
    set_meta(t, c + ".below", h.below());
    set_meta(t, c + ".above", h.above());
  }
  auto& column = t.add_text("column");
  auto& x = t.add_real("x");
  auto& pdf = t.add_real("pdf");
  auto& count = t.add_integer("count");
  std::vector<double>* normal = settings_.fits ? &t.add_real("normal") : nullptr;
  std::vector<double>* laplace = settings_.fits ? &t.add_real("laplace") : nullptr;
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const auto& h = histograms[k];
    const auto& m = entries_[k].moments;
    const double mean = m.mean(), sd = m.stddev(), b = sd / std::numbers::sqrt2;
    for (int bin = 0; bin < h.bins(); ++bin) {
      const double centre = h.centre(bin);
      column.push_back(settings_.columns[k]);
      x.push_back(centre);
      pdf.push_back(h.density(bin));
      count.push_back(h.count(bin));
      if (settings_.fits) {
        normal->push_back(std::exp(-0.5 * (centre - mean) * (centre - mean) / (sd * sd)) /
                          (sd * std::sqrt(2.0 * std::numbers::pi)));
        laplace->push_back(std::exp(-std::abs(centre - mean) / b) / (2.0 * b));
      }
    }
  }
  return t;
}

std::unique_ptr<Statistic> PdfStatistic::from_table(const Table& t) {
  PdfSettings settings;
  settings.units.system = t.meta_text("units");
  settings.bins = static_cast<int>(t.meta_number("bins"));
  settings.range = parse_range(t.meta_text("range"));
  settings.fits = t.has("normal");
  const auto names = t.text("column");
  for (const auto& n : names) {
    if (settings.columns.empty() || settings.columns.back() != n) settings.columns.push_back(n);
  }
  auto r = std::make_unique<PdfStatistic>(settings);
  r->unit_scales_.clear();
  if (const auto* scales = t.meta.find("unit_scales")) r->unit_scales_ = *scales;
  r->frames_ = static_cast<std::int64_t>(t.meta_number("frames"));
  // (Tables from before the rows were said hold grains: a pair PDF was kin-pairs | kin-pdf's.)
  const auto* rows = t.meta.find("rows");
  r->rows_.set(rows ? *rows : "grains");
  for (auto [key, setting] :
       {std::pair{"pairs_cutoff", &r->pairs_cutoff_}, {"pairs_shear_rate", &r->pairs_shear_rate_}}) {
    if (const auto* v = t.meta.find(key)) setting->set(*v);
  }
  r->read_part(t);
  if (r->part() && r->part()->frames() != r->frames_) {
    throw Error("frames=" + std::to_string(r->frames_) + ", but its part record holds " +
                std::to_string(r->part()->frames()) + " frames");
  }
  const auto counts = t.integer("count");
  const auto xs = t.real("x");
  std::size_t row = 0;
  for (std::size_t k = 0; k < settings.columns.size(); ++k) {
    const std::string& c = settings.columns[k];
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
    if (static_cast<int>(bins.size()) != settings.bins) {
      throw Error("column '" + c + "' has " + std::to_string(bins.size()) + " bins, the header says " +
                  std::to_string(settings.bins));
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
                                            above, settings.range ? s.nan : 0);
    for (int bin = 0; bin < settings.bins; ++bin) {
      const double want = histogram.centre(bin), got = xs[first + static_cast<std::size_t>(bin)];
      if (std::abs(got - want) > 1e-9 * std::max(1.0, std::abs(want))) {
        throw Error("row " + std::to_string(first + static_cast<std::size_t>(bin) + 1) + " of column '" + c +
                    "' has x = " + format_number(got) + ", bin " + std::to_string(bin) + "'s centre is " +
                    format_number(want) + " (rows out of order?)");
      }
    }
    // (A table of a run without a range holds its bins, not its values: it is read to be
    // written again, and refuses to merge.)
    r->entries_[k].moments = Moments::from_state(s);
    r->entries_[k].histogram = std::move(histogram);
  }
  if (row != names.size()) throw Error("a column's bins come in two runs of rows");
  return r;
}

void PdfStatistic::merge(const Statistic& other) {
  const auto& o = same_statistic<PdfStatistic>(*this, other);
  const auto& mine = settings_;
  const auto& theirs = o.settings_;
  if (!mine.range || !theirs.range) {
    throw Error(
        "a table made without --range has bins over its own min:max, which other parts' do not share: "
        "give the same --range to every part to merge them");
  }
  require_same("range", range_text(theirs.range), range_text(mine.range));
  require_same("bins", std::to_string(theirs.bins), std::to_string(mine.bins));
  require_same("units", theirs.units.system, mine.units.system);
  require_same("unit_scales", o.unit_scales_.empty() ? "none" : o.unit_scales_,
               unit_scales_.empty() ? "none" : unit_scales_);
  require_same("fits", theirs.fits ? "yes" : "no", mine.fits ? "yes" : "no");
  require_same("columns", join(theirs.columns), join(mine.columns));
  rows_.merge(o.rows_, "rows");
  pairs_cutoff_.merge(o.pairs_cutoff_, "pairs_cutoff");
  pairs_shear_rate_.merge(o.pairs_shear_rate_, "pairs_shear_rate");
  merge_part(o);  // after the settings: their message says more
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    entries_[k].moments.merge(o.entries_[k].moments);
    entries_[k].histogram->merge(*o.entries_[k].histogram);
  }
  frames_ += o.frames_;
}

}  // namespace kin

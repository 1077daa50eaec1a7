// The REV table: per column and width, the sum of the cells' sigma and the count of cells
// (exact), beside <sigma>, the ratio to the largest width and W0.
#include "kin/statistics/rev.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "kin/defaults.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/settings_text.hpp"

namespace kin {

RevStatistic::RevStatistic(RevSettings settings) : settings_(std::move(settings)) { cells_ = cells_text(); }

std::string RevStatistic::cells_text() const {
  const auto& o = settings_.options;
  return o.cells == RevCells::Tiled ? "tiled: n = max(1, round(L/W)) per edge, those with >= 2 grains"
         : o.keep_partial
             ? "exact: side W from the lower corner, the strip kept as partial cells, those with >= 2 grains"
             : "exact: side W from the lower corner, the strip dropped, those with >= 2 grains";
}

void RevStatistic::reset() {
  live_.clear();
  held_.clear();
  set_part(std::nullopt);
}

// Exact cells of side W need W <= every edge of the box: a width past that has no whole cell and
// its curve is NaN (and W0, normalised by the largest width, with it). Asked for: refused with
// the box's size; the default 2:40:1 on a smaller box (a 12.6 d 3D box): cut to what fits, said.
void RevStatistic::fit_widths_to_box(const Frame& frame) {
  double fits = std::numeric_limits<double>::infinity();
  std::string size;
  for (int a = 0; a < frame.dim; ++a) {
    const double edge = frame.box.length(a) / diameter_;
    fits = std::min(fits, edge);
    size += (a ? " x " : "") + readable(edge);
  }
  size += " d";
  auto& widths = settings_.widths;
  std::vector<double> kept;
  for (const double w : widths) {
    if (w <= fits) kept.push_back(w);
  }
  if (kept.size() == widths.size()) return;
  const double too_big = *std::max_element(widths.begin(), widths.end());
  if (settings_.part_of_split_run && settings_.default_widths && !kept.empty()) {
    throw UsageError("--widths: the default " + settings_.width_text + " reaches past this part's box (" + size +
                     "): give every part of a --shard run the same --widths (at most " + readable(fits) + " d here)");
  }
  if (!settings_.default_widths || kept.empty()) {
    throw UsageError("--widths: W = " + readable(too_big) + " d has no whole cell in the box (" + size +
                     "): the largest width that fits is " + readable(fits) + " d (or --partial, or --cells tiled)");
  }
  widths_cut_ =
      "the default " + settings_.width_text + " cut to W <= " + readable(kept.back()) + " d: the box is " + size;
  widths = kept;
}

void RevStatistic::add(const Frame& frame) {
  for (const auto& name : settings_.columns) {
    if (!frame.has(name)) throw Error("no column '" + name + "'");
  }
  if (dimension_ == 0) {
    diameter_ = resolve_diameter(frame, settings_.diameter).value;
    dimension_ = frame.dim;
    const auto& o = settings_.options;
    if (o.cells == RevCells::Exact && !o.keep_partial) fit_widths_to_box(frame);
  }
  if (frame.dim != dimension_) {
    throw Error("the frame is " + std::to_string(frame.dim) + "D, the first was " + std::to_string(dimension_) + "D");
  }
  if (live_.empty()) {
    std::vector<double> widths;
    for (const double w : settings_.widths) widths.push_back(w * diameter_);
    for (std::size_t k = 0; k < settings_.columns.size(); ++k) live_.emplace_back(widths, settings_.options);
  }
  for (std::size_t k = 0; k < settings_.columns.size(); ++k) live_[k].add(frame, settings_.columns[k]);
}

std::vector<RevCurve> RevStatistic::curves() const {
  std::vector<RevCurve> out = held_;
  for (std::size_t k = 0; k < live_.size(); ++k) {
    // Widths in d from here on (the requested ones, exactly).
    RevCurve curve = live_[k].curve();
    curve.widths = settings_.widths;
    for (auto* v : {&curve.cell_x, &curve.cell_y, &curve.cell_z}) {
      for (double& w : *v) w /= diameter_;
    }
    if (out.size() <= k) {
      out.push_back(std::move(curve));
    } else {
      out[k].merge(curve);
    }
  }
  if (out.empty()) {
    // No frame yet: curves of no cells.
    const std::size_t n = settings_.widths.size();
    RevCurve none;
    none.widths = settings_.widths;
    none.sigma_sum.assign(n, 0.0);
    none.cells.assign(n, 0);
    for (auto* v : {&none.cell_x, &none.cell_y, &none.cell_z}) v->assign(n, 0.0);
    out.assign(settings_.columns.size(), none);
  }
  return out;
}

std::vector<std::string> RevStatistic::warnings() const {
  std::vector<std::string> out;
  const auto all = curves();
  for (std::size_t k = 0; k < all.size(); ++k) {
    const auto& r = all[k];
    std::vector<double> mean(r.widths.size());
    for (std::size_t w = 0; w < mean.size(); ++w) mean[w] = r.mean_sigma(w);
    for (const double t : settings_.thresholds) {
      if (!rev_size(r.widths, mean, t)) {
        out.push_back(settings_.columns[k] + ": the curve never reaches " + std::to_string(t) + " of its last value");
      }
    }
  }
  return out;
}

Table RevStatistic::table() const {
  const bool three = dimension_ == 3;
  const auto all = curves();
  Table t;
  set_meta(t, "statistic", std::string(kName));
  write_part(t);
  set_meta(t, "ddof", std::int64_t{settings_.options.ddof});
  set_meta(t, "diameter", diameter_);
  set_meta(t, "dimension", std::int64_t{dimension_});
  set_meta(t, "cells", cells_);
  set_meta(t, "thresholds", settings_.threshold_text);
  if (!widths_cut_.empty()) set_meta(t, "widths_cut", widths_cut_);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const auto& r = all[k];
    const std::string& c = settings_.columns[k];
    std::vector<double> mean(r.widths.size());
    for (std::size_t w = 0; w < mean.size(); ++w) mean[w] = r.mean_sigma(w);
    set_meta(t, c + ".frames", r.frames);
    set_meta(t, c + ".values", r.values);
    set_meta(t, c + ".nan", r.nan_values);
    for (const double threshold : settings_.thresholds) {
      const auto w0 = rev_size(r.widths, mean, threshold);
      char key[160];
      std::snprintf(key, sizeof key, "%s.W0_%g", c.c_str(), threshold);
      set_meta(t, key, w0 ? *w0 : std::nan(""));
    }
  }
  auto& column = t.add_text("column");
  auto& width = t.add_real("W");
  auto& sigma = t.add_real("sigma");
  auto& cells = t.add_integer("cells");
  auto& ratio = t.add_real("ratio");
  auto& cell_x = t.add_real("cell_x");
  auto& cell_y = t.add_real("cell_y");
  std::vector<double>* cell_z = three ? &t.add_real("cell_z") : nullptr;
  auto& sigma_sum = t.add_real("sigma_sum");
  auto& frames = t.add_integer("frames");
  auto& values = t.add_integer("values");
  auto& nan = t.add_integer("nan");
  for (std::size_t k = 0; k < all.size(); ++k) {
    const auto& r = all[k];
    std::size_t last = 0;
    for (std::size_t w = 0; w < r.widths.size(); ++w) {
      if (r.widths[w] > r.widths[last]) last = w;
    }
    const double top = r.mean_sigma(last);
    for (std::size_t w = 0; w < r.widths.size(); ++w) {
      column.push_back(settings_.columns[k]);
      width.push_back(r.widths[w]);
      sigma.push_back(r.mean_sigma(w));
      cells.push_back(r.cells[w]);
      ratio.push_back(r.mean_sigma(w) / top);
      cell_x.push_back(r.cell_x[w]);
      cell_y.push_back(r.cell_y[w]);
      if (three) cell_z->push_back(r.cell_z[w]);
      sigma_sum.push_back(r.sigma_sum[w]);
      frames.push_back(r.frames);
      values.push_back(r.values);
      nan.push_back(r.nan_values);
    }
  }
  return t;
}

std::unique_ptr<Statistic> RevStatistic::from_table(const Table& t) {
  RevSettings settings;
  settings.options.ddof = static_cast<int>(t.meta_number("ddof"));
  settings.threshold_text = t.meta_text("thresholds");
  for (const auto& item : split_list(settings.threshold_text)) {
    const auto v = parse_double(item);
    if (!v) throw Error("threshold '" + item + "' is not a number");
    settings.thresholds.push_back(*v);
  }
  const auto names = t.text("column");
  const auto w = t.numbers("W"), sums = t.numbers("sigma_sum"), cx = t.numbers("cell_x"), cy = t.numbers("cell_y");
  const auto cz = t.has("cell_z") ? t.numbers("cell_z") : std::vector<double>(names.size(), 0.0);
  const auto cells = t.integer("cells"), frames = t.integer("frames"), values = t.integer("values"),
             nan = t.integer("nan");
  std::vector<RevCurve> curves;
  for (std::size_t row = 0; row < names.size(); ++row) {
    if (settings.columns.empty() || settings.columns.back() != names[row]) {
      for (const auto& c : settings.columns) {
        if (c == names[row]) throw Error("column '" + names[row] + "''s widths come in two runs of rows");
      }
      settings.columns.push_back(names[row]);
      curves.emplace_back();
      auto& c = curves.back();
      c.frames = frames[row], c.values = values[row], c.nan_values = nan[row];
    }
    auto& c = curves.back();
    c.widths.push_back(w[row]);
    c.sigma_sum.push_back(sums[row]);
    c.cells.push_back(cells[row]);
    c.cell_x.push_back(cx[row]);
    c.cell_y.push_back(cy[row]);
    c.cell_z.push_back(cz[row]);
  }
  if (!curves.empty()) settings.widths = curves.front().widths;
  settings.diameter = t.meta_number("diameter");
  auto r = std::make_unique<RevStatistic>(std::move(settings));
  r->diameter_ = t.meta_number("diameter");
  r->dimension_ = static_cast<int>(t.meta_number("dimension"));
  r->cells_ = t.meta_text("cells");
  if (const auto* cut = t.meta.find("widths_cut")) r->widths_cut_ = *cut;
  r->held_ = std::move(curves);
  r->read_part(t);
  return r;
}

void RevStatistic::merge(const Statistic& other) {
  const auto& o = same_statistic<RevStatistic>(*this, other);
  require_same("ddof", std::to_string(o.settings_.options.ddof), std::to_string(settings_.options.ddof));
  require_same("diameter", format_number(o.diameter_), format_number(diameter_));
  require_same("dimension", std::to_string(o.dimension_), std::to_string(dimension_));
  require_same("cells", o.cells_, cells_);
  require_same("thresholds", o.settings_.threshold_text, settings_.threshold_text);
  require_same("columns", join(o.settings_.columns), join(settings_.columns));
  auto mine = curves();
  const auto theirs = o.curves();
  for (std::size_t k = 0; k < mine.size(); ++k) {
    require_same("widths", join(theirs[k].widths), join(mine[k].widths));
  }
  merge_part(o);  // after the settings: their message says more
  for (std::size_t k = 0; k < mine.size(); ++k) mine[k].merge(theirs[k]);
  held_ = std::move(mine);
  live_.clear();
}

}  // namespace kin

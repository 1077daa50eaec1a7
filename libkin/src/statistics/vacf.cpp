// The VACF table: per lag, the pairs and the sum of v(0) v(lag) per column and block of origins
// (exact, for merges), beside the correlation, C and, in the header, their integrals.
#include "kin/statistics/vacf.hpp"

#include <cmath>
#include <limits>

#include "kin/block_average.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "lags.hpp"

namespace kin {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string block_column(const std::string& what, int block) { return what + "_b" + std::to_string(block + 1); }

}  // namespace

VacfStatistic::VacfStatistic(VacfSettings settings) : settings_(std::move(settings)) {
  if (settings_.columns.empty()) throw UsageError("give the columns to correlate");
  check_lag_settings(settings_);
  reset();
}

void VacfStatistic::reset() {
  ids_.clear();
  index_.clear();
  window_.clear();
  const std::size_t n = slot(settings_.blocks, 0);
  pairs_.assign(n, 0);
  origins_.assign(n, 0);
  sums_.assign(settings_.columns.size(), std::vector<double>(n, 0.0));
  nan_.assign(settings_.columns.size(), 0);
  frames_ = 0;
  set_part(std::nullopt);
}

int VacfStatistic::block_of(std::int64_t origin) const {
  return origin_block(origin, settings_.blocks, settings_.run_frames);
}

void VacfStatistic::add(const Frame& frame) {
  if (!frame.has("id")) throw Error("the frame has no id column: grains are followed by id");
  for (const auto& c : settings_.columns) {
    if (!frame.has(c)) throw Error("no column '" + c + "'");
  }
  const auto id = frame.integer("id");
  // A time between frames given wins over the frames' own (whose text may be too short for them).
  double t = frame.time;
  if (settings_.dt) {
    t = static_cast<double>(frames_) * *settings_.dt;
  } else if (std::isnan(t)) {
    throw Error("the frame carries no time: give the time between frames (--dt)");
  }
  const std::int64_t k = frames_;
  if (k == 0) {
    ids_.assign(id.begin(), id.end());
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      if (!index_.emplace(ids_[i], i).second) throw Error("id " + std::to_string(ids_[i]) + " is in the frame twice");
    }
  }
  spacing_.add(k, frame.step, t, frame.time);
  ++frames_;
  Held now{k, std::vector<std::vector<double>>(settings_.columns.size(), std::vector<double>(ids_.size(), kNaN)),
           std::vector<char>(ids_.size(), 0)};
  std::vector<double> converted;
  std::size_t common = 0;
  for (std::size_t c = 0; c < settings_.columns.size(); ++c) {
    const auto values = frame.numbers(settings_.columns[c], converted);
    for (std::size_t j = 0; j < id.size(); ++j) {
      const auto it = index_.find(id[j]);
      if (it == index_.end()) continue;
      now.values[c][it->second] = values[j];
      now.present[it->second] = 1;
      common += c == 0;
    }
  }
  if (common == 0) throw Error("the frame has no id in common with the first frame");
  if (settings_.owns(k)) {
    record_frame(frame);  // the part record holds the origins
  }
  window_.push_back(std::move(now));
  if (static_cast<std::int64_t>(window_.size()) > settings_.max_lag + 1) window_.pop_front();
  const Held& last = window_.back();
  for (const Held& then : window_) {
    const std::int64_t lag = k - then.index, origin = then.index;
    if (!settings_.owns(origin)) continue;
    const std::size_t s = slot(block_of(origin), lag);
    ++origins_[s];
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      if (!then.present[i] || !last.present[i]) continue;
      bool numbers = true;
      for (std::size_t c = 0; c < settings_.columns.size(); ++c) {
        if (std::isnan(then.values[c][i]) || std::isnan(last.values[c][i])) ++nan_[c], numbers = false;
      }
      if (!numbers) continue;
      ++pairs_[s];
      for (std::size_t c = 0; c < settings_.columns.size(); ++c) sums_[c][s] += then.values[c][i] * last.values[c][i];
    }
  }
}

double VacfStatistic::correlation(std::size_t column, std::int64_t lag) const {
  std::int64_t n = 0;
  double sum = 0.0;
  for (int b = 0; b < settings_.blocks; ++b) n += pairs_[slot(b, lag)], sum += sums_[column][slot(b, lag)];
  return n ? sum / static_cast<double>(n) : kNaN;
}

double VacfStatistic::normalised(std::size_t column, std::int64_t lag) const {
  return correlation(column, lag) / correlation(column, 0);
}

double VacfStatistic::integral(std::size_t column, int block) const {
  const auto value = [&](std::int64_t lag) {
    if (block < 0) return correlation(column, lag);
    const auto n = pairs_[slot(block, lag)];
    return n ? sums_[column][slot(block, lag)] / static_cast<double>(n) : kNaN;
  };
  double s = 0.0;
  for (std::int64_t lag = 1; lag <= settings_.max_lag; ++lag) s += 0.5 * spacing_.dt() * (value(lag - 1) + value(lag));
  return s;
}

double VacfStatistic::integral_error(std::size_t column) const {
  if (settings_.blocks < 2) return kNaN;
  std::vector<double> values;
  for (int b = 0; b < settings_.blocks; ++b) values.push_back(integral(column, b));
  return block_estimate(values).error;
}

double VacfStatistic::integral_time(std::size_t column) const { return integral(column) / correlation(column, 0); }

void VacfStatistic::require_result() const {
  if (settings_.shard_n > 1) return;
  for (std::int64_t lag = 0; lag <= settings_.max_lag; ++lag) {
    std::int64_t n = 0;
    for (int b = 0; b < settings_.blocks; ++b) n += pairs_[slot(b, lag)];
    if (n == 0) throw Error("no grain pair at a lag of " + std::to_string(lag) + " frames");
  }
}

Table VacfStatistic::table() const {
  Table t;
  set_meta(t, "statistic", std::string(kName));
  write_part(t);
  set_meta(t, "columns", join(settings_.columns));
  set_meta(t, "dt", spacing_.dt());
  set_meta(t, "run_steps", spacing_.steps());
  set_meta(t, "max_lag", settings_.max_lag);
  set_meta(t, "run_frames", settings_.run_frames);
  set_meta(t, "blocks", std::int64_t{settings_.blocks});
  for (std::size_t c = 0; c < settings_.columns.size(); ++c) {
    const std::string& name = settings_.columns[c];
    set_meta(t, name + ".integral", integral(c));
    set_meta(t, name + ".integral_error", integral_error(c));
    set_meta(t, name + ".integral_time", integral_time(c));
    set_meta(t, name + ".nan", nan_[c]);
  }
  auto& lag = t.add_integer("lag");
  auto& tau = t.add_real("tau");
  std::vector<std::vector<double>*> corr, norm;
  for (const auto& c : settings_.columns) corr.push_back(&t.add_real("vacf_" + c));
  for (const auto& c : settings_.columns) norm.push_back(&t.add_real("C_" + c));
  auto& pairs = t.add_integer("pairs");
  std::vector<std::vector<std::int64_t>*> block_pairs, block_origins;
  std::vector<std::vector<std::vector<double>*>> block_sums(settings_.columns.size());
  for (int b = 0; b < settings_.blocks; ++b) {
    block_pairs.push_back(&t.add_integer(block_column("pairs", b)));
    block_origins.push_back(&t.add_integer(block_column("origins", b)));
    for (std::size_t c = 0; c < settings_.columns.size(); ++c) {
      block_sums[c].push_back(&t.add_real(block_column("sum_" + settings_.columns[c], b)));
    }
  }
  for (std::int64_t l = 0; l <= settings_.max_lag; ++l) {
    lag.push_back(l);
    tau.push_back(static_cast<double>(l) * spacing_.dt());
    std::int64_t n = 0;
    for (std::size_t c = 0; c < settings_.columns.size(); ++c) {
      corr[c]->push_back(correlation(c, l));
      norm[c]->push_back(normalised(c, l));
    }
    for (int b = 0; b < settings_.blocks; ++b) {
      const std::size_t s = slot(b, l);
      n += pairs_[s];
      block_pairs[static_cast<std::size_t>(b)]->push_back(pairs_[s]);
      block_origins[static_cast<std::size_t>(b)]->push_back(origins_[s]);
      for (std::size_t c = 0; c < settings_.columns.size(); ++c) {
        block_sums[c][static_cast<std::size_t>(b)]->push_back(sums_[c][s]);
      }
    }
    pairs.push_back(n);
  }
  return t;
}

std::unique_ptr<Statistic> VacfStatistic::from_table(const Table& t) {
  VacfSettings settings;
  for (std::size_t start = 0;;) {
    const std::string all = t.meta_text("columns");
    const auto comma = all.find(',', start);
    settings.columns.push_back(all.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  settings.max_lag = static_cast<std::int64_t>(t.meta_number("max_lag"));
  settings.run_frames = static_cast<std::int64_t>(t.meta_number("run_frames"));
  settings.blocks = static_cast<int>(t.meta_number("blocks"));
  auto r = std::make_unique<VacfStatistic>(settings);
  {
    const auto* steps = t.meta.find("run_steps");
    r->spacing_.set(t.meta_number("dt"), steps ? *steps : "");
  }
  if (t.rows() != static_cast<std::size_t>(settings.max_lag + 1)) throw Error("the table's lags are not 0..max_lag");
  for (std::size_t c = 0; c < settings.columns.size(); ++c) {
    // (Tables from before NaN pairs were counted say nothing of them.)
    if (t.meta.has(settings.columns[c] + ".nan")) {
      r->nan_[c] = static_cast<std::int64_t>(t.meta_number(settings.columns[c] + ".nan"));
    }
  }
  for (int b = 0; b < settings.blocks; ++b) {
    const auto pairs = t.integer(block_column("pairs", b)), origins = t.integer(block_column("origins", b));
    for (std::int64_t l = 0; l <= settings.max_lag; ++l) {
      const std::size_t s = r->slot(b, l), row = static_cast<std::size_t>(l);
      r->pairs_[s] = pairs[row], r->origins_[s] = origins[row];
      for (std::size_t c = 0; c < settings.columns.size(); ++c) {
        r->sums_[c][s] = t.real(block_column("sum_" + settings.columns[c], b))[row];
      }
    }
  }
  r->read_part(t);
  return r;
}

void VacfStatistic::merge(const Statistic& other) {
  const auto& o = same_statistic<VacfStatistic>(*this, other);
  require_same("columns", join(o.settings_.columns), join(settings_.columns));
  require_same("max_lag", std::to_string(o.settings_.max_lag), std::to_string(settings_.max_lag));
  require_same("run_frames", std::to_string(o.settings_.run_frames), std::to_string(settings_.run_frames));
  require_same("blocks", std::to_string(o.settings_.blocks), std::to_string(settings_.blocks));
  spacing_.require_same(o.spacing_);
  merge_part(o);
  for (std::size_t s = 0; s < pairs_.size(); ++s) {
    pairs_[s] += o.pairs_[s], origins_[s] += o.origins_[s];
    for (std::size_t c = 0; c < sums_.size(); ++c) sums_[c][s] += o.sums_[c][s];
  }
  for (std::size_t c = 0; c < nan_.size(); ++c) nan_[c] += o.nan_[c];
}

std::vector<std::string> VacfStatistic::warnings() const {
  std::vector<std::string> out;
  for (std::size_t c = 0; c < nan_.size(); ++c) {
    if (nan_[c] > 0) {
      out.push_back(std::to_string(nan_[c]) + " grain pairs left out: a NaN value of " + settings_.columns[c] +
                    " in a frame of the pair (" + settings_.columns[c] + ".nan)");
    }
  }
  return out;
}

}  // namespace kin

// The MSD table: per lag, the pairs and the sums of d^2 and d^4 per component and block of
// origins (exact, for merges), beside msd, alpha2 and, in the header, D and its error.
#include "kin/statistics/msd.hpp"

#include <cmath>
#include <limits>

#include "kin/block_average.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "lags.hpp"

namespace kin {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kAxes = "xyz";

std::string block_column(const char* what, int block) { return std::string(what) + "_b" + std::to_string(block + 1); }

}  // namespace

MsdStatistic::MsdStatistic(MsdSettings settings) : settings_(settings), tracker_({.dt = settings.dt}) {
  check_lag_settings(settings_.max_lag, settings_.run_frames, settings_.blocks, settings_.shard_k, settings_.shard_n);
  if (!(settings_.fit_from >= 0.0 && settings_.fit_from < 1.0)) throw UsageError("the fit must start below max_lag");
  reset();
}

void MsdStatistic::reset() {
  tracker_ = GrainTracker({.dt = settings_.dt});
  window_.clear();
  sums_.assign(static_cast<std::size_t>(settings_.blocks * settings_.max_lag), Sums{});
  frames_ = skipped_ = 0;
  set_part(std::nullopt);
}

int MsdStatistic::block_of(std::int64_t origin) const {
  return origin_block(origin, settings_.blocks, settings_.run_frames);
}

void MsdStatistic::add(const Frame& frame) { add(frame, "frames", frames_); }

void MsdStatistic::add(const Frame& frame, const std::string& source, std::int64_t index) {
  tracker_.add(frame);
  const std::int64_t k = frames_++;
  if (k == 0) dim_ = frame.dim;
  check_even_time(k, tracker_.time(), first_time_, dt_);
  const bool mine = k % settings_.shard_n == settings_.shard_k - 1 && (!settings_.first_origin_only || k == 0);
  if (mine) own_part().add(source, index);
  window_.push_back({k, tracker_.positions(), tracker_.present()});
  if (static_cast<std::int64_t>(window_.size()) > settings_.max_lag + 1) window_.pop_front();
  const Held& now = window_.back();
  for (const Held& then : window_) {
    const std::int64_t lag = k - then.index, origin = then.index;
    if (lag == 0) continue;
    if (origin % settings_.shard_n != settings_.shard_k - 1) continue;
    if (settings_.first_origin_only && origin != 0) continue;
    Sums& s = at(block_of(origin), lag);
    ++s.origins;
    for (std::size_t i = 0; i < now.positions.size(); ++i) {
      if (!now.present[i] || !then.present[i]) {
        ++skipped_;
        continue;
      }
      ++s.pairs;
      for (int a = 0; a < dim_; ++a) {
        const double d = now.positions[i][a] - then.positions[i][a];
        s.d2[a] += d * d;
        s.d4[a] += d * d * d * d;
      }
    }
  }
}

MsdStatistic::Sums MsdStatistic::total(std::int64_t lag) const {
  Sums t;
  for (int b = 0; b < settings_.blocks; ++b) {
    const Sums& s = at(b, lag);
    t.pairs += s.pairs, t.origins += s.origins;
    for (int a = 0; a < 3; ++a) t.d2[a] += s.d2[a], t.d4[a] += s.d4[a];
  }
  return t;
}

std::int64_t MsdStatistic::pairs(std::int64_t lag) const { return total(lag).pairs; }

double MsdStatistic::msd(int axis, std::int64_t lag) const {
  const Sums t = total(lag);
  return t.pairs ? t.d2[axis] / static_cast<double>(t.pairs) : kNaN;
}

double MsdStatistic::alpha2(int axis, std::int64_t lag) const {
  const Sums t = total(lag);
  if (!t.pairs) return kNaN;
  const double m2 = t.d2[axis] / static_cast<double>(t.pairs), m4 = t.d4[axis] / static_cast<double>(t.pairs);
  return m4 / (3.0 * m2 * m2) - 1.0;
}

// The least-squares slope of msd against tau over the fitted lags, of one block's origins or
// (block -1) of all.
double MsdStatistic::slope(int axis, int block) const {
  const auto first = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::ceil(settings_.fit_from * static_cast<double>(settings_.max_lag))));
  double n = 0, st = 0, sm = 0, stt = 0, stm = 0;
  for (std::int64_t lag = first; lag <= settings_.max_lag; ++lag) {
    const Sums s = block < 0 ? total(lag) : at(block, lag);
    if (!s.pairs) continue;
    const double tau = static_cast<double>(lag) * dt_, m = s.d2[axis] / static_cast<double>(s.pairs);
    n += 1, st += tau, sm += m, stt += tau * tau, stm += tau * m;
  }
  if (n < 2) return kNaN;
  return (n * stm - st * sm) / (n * stt - st * st);
}

double MsdStatistic::diffusion(int axis) const { return slope(axis, -1) / 2.0; }

double MsdStatistic::diffusion_error(int axis) const {
  if (settings_.blocks < 2) return kNaN;
  std::vector<double> values;
  for (int b = 0; b < settings_.blocks; ++b) values.push_back(slope(axis, b) / 2.0);
  return block_estimate(values).error;
}

void MsdStatistic::require_result() const {
  if (settings_.shard_n > 1) return;  // a part of the origins may hold no pair at the longest lags
  for (std::int64_t lag = 1; lag <= settings_.max_lag; ++lag) {
    if (pairs(lag) == 0) {
      throw Error("no grain pair at a lag of " + std::to_string(lag) + " frames (" + std::to_string(frames_) +
                  " frames read)");
    }
  }
}

std::vector<std::string> MsdStatistic::warnings() const {
  std::vector<std::string> out;
  if (skipped_ > 0) {
    out.push_back(std::to_string(skipped_) + " grain pairs left out: a frame of the pair lacked the grain");
  }
  return out;
}

Table MsdStatistic::table() const {
  Table t;
  set_meta(t, "statistic", std::string(kName));
  write_part(t);
  set_meta(t, "dimension", std::int64_t{dim_});
  set_meta(t, "dt", dt_);
  set_meta(t, "max_lag", settings_.max_lag);
  set_meta(t, "origins", std::string(settings_.first_origin_only ? "first" : "all"));
  set_meta(t, "run_frames", settings_.run_frames);
  set_meta(t, "blocks", std::int64_t{settings_.blocks});
  set_meta(t, "fit_from", settings_.fit_from);
  set_meta(t, "skipped_pairs", skipped_);
  for (int a = 0; a < dim_; ++a) {
    set_meta(t, std::string("D_") + kAxes[a], diffusion(a));
    set_meta(t, std::string("D_") + kAxes[a] + "_error", diffusion_error(a));
  }
  auto& lag = t.add_integer("lag");
  auto& tau = t.add_real("tau");
  std::vector<std::vector<double>*> msd, alpha;
  for (int a = 0; a < dim_; ++a) msd.push_back(&t.add_real(std::string("msd_") + kAxes[a]));
  for (int a = 0; a < dim_; ++a) alpha.push_back(&t.add_real(std::string("alpha2_") + kAxes[a]));
  auto& origins = t.add_integer("origins");
  auto& pairs_column = t.add_integer("pairs");
  struct BlockColumns {
    std::vector<std::int64_t>* pairs;
    std::vector<std::int64_t>* origins;
    std::vector<std::vector<double>*> d2, d4;
  };
  std::vector<BlockColumns> blocks;
  for (int b = 0; b < settings_.blocks; ++b) {
    BlockColumns c{&t.add_integer(block_column("pairs", b)), &t.add_integer(block_column("origins", b)), {}, {}};
    for (int a = 0; a < dim_; ++a)
      c.d2.push_back(&t.add_real(block_column((std::string("d2_") + kAxes[a]).c_str(), b)));
    for (int a = 0; a < dim_; ++a)
      c.d4.push_back(&t.add_real(block_column((std::string("d4_") + kAxes[a]).c_str(), b)));
    blocks.push_back(c);
  }
  for (std::int64_t l = 1; l <= settings_.max_lag; ++l) {
    const Sums s = total(l);
    lag.push_back(l);
    tau.push_back(static_cast<double>(l) * dt_);
    for (int a = 0; a < dim_; ++a) msd[static_cast<std::size_t>(a)]->push_back(this->msd(a, l));
    for (int a = 0; a < dim_; ++a) alpha[static_cast<std::size_t>(a)]->push_back(alpha2(a, l));
    origins.push_back(s.origins);
    pairs_column.push_back(s.pairs);
    for (int b = 0; b < settings_.blocks; ++b) {
      const Sums& bs = at(b, l);
      blocks[static_cast<std::size_t>(b)].pairs->push_back(bs.pairs);
      blocks[static_cast<std::size_t>(b)].origins->push_back(bs.origins);
      for (int a = 0; a < dim_; ++a) {
        blocks[static_cast<std::size_t>(b)].d2[static_cast<std::size_t>(a)]->push_back(bs.d2[a]);
        blocks[static_cast<std::size_t>(b)].d4[static_cast<std::size_t>(a)]->push_back(bs.d4[a]);
      }
    }
  }
  return t;
}

std::unique_ptr<Statistic> MsdStatistic::from_table(const Table& t) {
  MsdSettings settings;
  settings.max_lag = static_cast<std::int64_t>(t.meta_number("max_lag"));
  settings.first_origin_only = t.meta_text("origins") == "first";
  settings.run_frames = static_cast<std::int64_t>(t.meta_number("run_frames"));
  settings.blocks = static_cast<int>(t.meta_number("blocks"));
  settings.fit_from = t.meta_number("fit_from");
  auto r = std::make_unique<MsdStatistic>(settings);
  r->dim_ = static_cast<int>(t.meta_number("dimension"));
  r->dt_ = t.meta_number("dt");
  r->skipped_ = static_cast<std::int64_t>(t.meta_number("skipped_pairs"));
  if (t.rows() != static_cast<std::size_t>(settings.max_lag)) {
    throw Error("the table has " + std::to_string(t.rows()) + " lags, max_lag says " +
                std::to_string(settings.max_lag));
  }
  for (int b = 0; b < settings.blocks; ++b) {
    const auto pairs = t.integer(block_column("pairs", b));
    const auto origins = t.integer(block_column("origins", b));
    for (std::int64_t l = 1; l <= settings.max_lag; ++l) {
      Sums& s = r->at(b, l);
      const auto row = static_cast<std::size_t>(l - 1);
      s.pairs = pairs[row], s.origins = origins[row];
      for (int a = 0; a < r->dim_; ++a) {
        s.d2[a] = t.real(block_column((std::string("d2_") + kAxes[a]).c_str(), b))[row];
        s.d4[a] = t.real(block_column((std::string("d4_") + kAxes[a]).c_str(), b))[row];
      }
    }
  }
  r->read_part(t);
  return r;
}

void MsdStatistic::merge(const Statistic& other) {
  const auto& o = same_statistic<MsdStatistic>(*this, other);
  require_same("max_lag", std::to_string(o.settings_.max_lag), std::to_string(settings_.max_lag));
  require_same("origins", o.settings_.first_origin_only ? "first" : "all",
               settings_.first_origin_only ? "first" : "all");
  require_same("run_frames", std::to_string(o.settings_.run_frames), std::to_string(settings_.run_frames));
  require_same("blocks", std::to_string(o.settings_.blocks), std::to_string(settings_.blocks));
  require_same("fit_from", format_number(o.settings_.fit_from), format_number(settings_.fit_from));
  require_same("dimension", std::to_string(o.dim_), std::to_string(dim_));
  require_same("dt", format_number(o.dt_), format_number(dt_));
  merge_part(o);
  for (std::size_t k = 0; k < sums_.size(); ++k) {
    Sums& s = sums_[k];
    const Sums& x = o.sums_[k];
    s.pairs += x.pairs, s.origins += x.origins;
    for (int a = 0; a < 3; ++a) s.d2[a] += x.d2[a], s.d4[a] += x.d4[a];
  }
  skipped_ += o.skipped_;
}

}  // namespace kin

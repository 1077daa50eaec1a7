// The MSD table: per lag, the pairs and the sums of d^2 and d^4 per component and block of
// origins (exact, for merges), beside msd, alpha2 and, in the header, D and its error.
#include "kin/statistics/msd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kin/affine.hpp"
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

MsdStatistic::MsdStatistic(MsdSettings settings)
    : settings_(settings), tracker_({.dt = settings.dt, .remove_drift = settings.remove_drift}) {
  check_lag_settings(settings_);
  if (!(settings_.fit_from >= 0.0 && settings_.fit_from < 1.0)) throw UsageError("the fit must start below max_lag");
  reset();
}

void MsdStatistic::reset() {
  tracker_ = GrainTracker({.dt = settings_.dt, .remove_drift = settings_.remove_drift});
  ring_.clear(), present_.clear(), complete_.clear();
  grains_ = slots_ = 0;
  sums_.assign(static_cast<std::size_t>(settings_.blocks * settings_.max_lag), Sums{});
  frames_ = skipped_ = taken_ = 0;
  flow_.reset();
  set_part(std::nullopt);
}

int MsdStatistic::block_of(std::int64_t origin) const {
  return origin_block(origin, settings_.blocks, settings_.run_frames);
}

void MsdStatistic::add(const Frame& frame) {
  // (The pending batch first: this frame's slot may be an origin of its frames.)
  if (frames_ - taken_ == kBatch) take_pending();
  tracker_.add(frame);
  flow_.observe(format_number(affine_shear_rate(frame)));
  const std::int64_t k = frames_++;
  if (k == 0) dim_ = frame.dim;
  spacing_.add(k, frame.step, tracker_.time(), frame.time);
  const bool mine = settings_.owns(k) && (!settings_.first_origin_only || k == 0);
  if (mine) record_frame(frame);  // the part record holds the origins
  if (k == 0) {
    grains_ = tracker_.ids().size();
    slots_ = static_cast<std::size_t>(settings_.max_lag + kBatch);
    ring_.assign(slots_ * 3 * grains_, 0.0);
    present_.assign(slots_ * grains_, 0.0);
    complete_.assign(slots_, 0);
  }
  const std::size_t slot = static_cast<std::size_t>(k) % slots_;
  double* r = &ring_[slot * 3 * grains_];
  double* p = &present_[slot * grains_];
  const auto& positions = tracker_.positions();
  const auto& present = tracker_.present();
  bool complete = true;
  for (std::size_t i = 0; i < grains_; ++i) {
    for (int a = 0; a < 3; ++a) r[static_cast<std::size_t>(a) * grains_ + i] = positions[i][a];
    p[i] = present[i] ? 1.0 : 0.0;
    complete = complete && present[i];
  }
  complete_[slot] = complete;
}

namespace {

// Grains a lag's pair of frames takes at a time: the batch's frames and the lags' origins of
// this many grains stay in the cache (256 to 1024 ran alike on 10^4 grains x 500 frames, 4096
// 18% slower).
constexpr std::size_t kGrainChunk = 512;

// The sums of d^2 and d^4 per component over grains [lo, hi) between two frames (now, then: x
// of the n grains, then y, then z), grains missing from either (mask 0) left out. Cloned for
// AVX2, picked at load time where the processor has it: kin-msd on 10^4 grains x 500 frames,
// every lag, took 2.0 s against 2.4 s with SSE2's two lanes. The lanes change the order of the
// sums, by round-off.
__attribute__((target_clones("avx2", "default"))) void pair_sums(const double* now, const double* then, std::size_t n,
                                                                 int dim, const double* mask_now,
                                                                 const double* mask_then, bool complete, std::size_t lo,
                                                                 std::size_t hi, double* d2, double* d4) {
  const double *bx = now, *by = now + n, *bz = now + 2 * n, *ex = then, *ey = then + n, *ez = then + 2 * n;
  double x2 = 0.0, x4 = 0.0, y2 = 0.0, y4 = 0.0, z2 = 0.0, z4 = 0.0;
  if (complete && dim == 2) {
#pragma omp simd reduction(+ : x2, x4, y2, y4)
    for (std::size_t i = lo; i < hi; ++i) {
      const double dx = bx[i] - ex[i], dy = by[i] - ey[i], qx = dx * dx, qy = dy * dy;
      x2 += qx, x4 += qx * qx, y2 += qy, y4 += qy * qy;
    }
  } else if (complete) {
#pragma omp simd reduction(+ : x2, x4, y2, y4, z2, z4)
    for (std::size_t i = lo; i < hi; ++i) {
      const double dx = bx[i] - ex[i], dy = by[i] - ey[i], dz = bz[i] - ez[i];
      const double qx = dx * dx, qy = dy * dy, qz = dz * dz;
      x2 += qx, x4 += qx * qx, y2 += qy, y4 += qy * qy, z2 += qz, z4 += qz * qz;
    }
  } else {
#pragma omp simd reduction(+ : x2, x4, y2, y4, z2, z4)
    for (std::size_t i = lo; i < hi; ++i) {
      const double m = mask_now[i] * mask_then[i];
      const double dx = bx[i] - ex[i], dy = by[i] - ey[i], dz = dim == 3 ? bz[i] - ez[i] : 0.0;
      const double qx = dx * dx * m, qy = dy * dy * m, qz = dz * dz * m;
      x2 += qx, x4 += qx * dx * dx, y2 += qy, y4 += qy * dy * dy, z2 += qz, z4 += qz * dz * dz;
    }
  }
  d2[0] += x2, d4[0] += x4, d2[1] += y2, d4[1] += y4;
  if (dim == 3) d2[2] += z2, d4[2] += z4;
}

}  // namespace

void MsdStatistic::take_pending() const {
  if (taken_ == frames_) return;
  const std::int64_t first = taken_, end = frames_;
  const std::size_t n = grains_;
  std::int64_t skipped = 0;
  // A thread keeps the same lags throughout (the same static schedule each time, so no barrier
  // is needed): each (block, lag)'s sums are added by one thread, in one order.
#pragma omp parallel reduction(+ : skipped)
  for (std::size_t lo = 0; lo < n; lo += kGrainChunk) {
    const std::size_t hi = std::min(n, lo + kGrainChunk);
    for (std::int64_t k = first; k < end; ++k) {
      const std::size_t now = static_cast<std::size_t>(k) % slots_;
      const double* pn = &present_[now * n];
#pragma omp for schedule(static) nowait
      for (std::int64_t lag = 1; lag <= settings_.max_lag; ++lag) {
        const std::int64_t origin = k - lag;
        if (origin < 0 || !settings_.owns(origin)) continue;
        if (settings_.first_origin_only && origin != 0) continue;
        const std::size_t then = static_cast<std::size_t>(origin) % slots_;
        Sums& s = sums_[static_cast<std::size_t>(block_of(origin) * settings_.max_lag + lag - 1)];
        if (lo == 0) ++s.origins;
        const double* pt = &present_[then * n];
        const bool complete = complete_[now] && complete_[then];
        std::int64_t count = static_cast<std::int64_t>(hi - lo);
        if (!complete) {
          count = 0;
          for (std::size_t i = lo; i < hi; ++i) count += pn[i] * pt[i] != 0.0;
        }
        s.pairs += count;
        skipped += static_cast<std::int64_t>(hi - lo) - count;
        pair_sums(&ring_[now * 3 * n], &ring_[then * 3 * n], n, dim_, pn, pt, complete, lo, hi, s.d2, s.d4);
      }
    }
  }
  skipped_ += skipped;
  taken_ = end;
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
    const double tau = static_cast<double>(lag) * spacing_.dt(), m = s.d2[axis] / static_cast<double>(s.pairs);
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
  take_pending();
  std::vector<std::string> out;
  if (skipped_ > 0) {
    out.push_back(std::to_string(skipped_) + " grain pairs left out: a frame of the pair lacked the grain");
  }
  return out;
}

Table MsdStatistic::table() const {
  take_pending();
  Table t;
  set_meta(t, "statistic", std::string(kName));
  write_part(t);
  set_meta(t, "dimension", std::int64_t{dim_});
  set_meta(t, "dt", spacing_.dt());
  set_meta(t, "run_steps", spacing_.steps());
  set_meta(t, "max_lag", settings_.max_lag);
  set_meta(t, "origins", std::string(settings_.first_origin_only ? "first" : "all"));
  set_meta(t, "run_frames", settings_.run_frames);
  set_meta(t, "blocks", std::int64_t{settings_.blocks});
  set_meta(t, "fit_from", settings_.fit_from);
  set_meta(t, "drift", std::string(settings_.remove_drift ? "removed" : "kept"));
  set_meta(t, "affine_shear_rate", flow_.text("none"));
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
    tau.push_back(static_cast<double>(l) * spacing_.dt());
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
  // (Tables from before the option kept the drift.)
  const std::string* drift = t.meta.find("drift");
  settings.remove_drift = drift && *drift == "removed";
  auto r = std::make_unique<MsdStatistic>(settings);
  r->dim_ = static_cast<int>(t.meta_number("dimension"));
  {
    const auto* steps = t.meta.find("run_steps");
    r->spacing_.set(t.meta_number("dt"), steps ? *steps : "");
  }
  r->skipped_ = static_cast<std::int64_t>(t.meta_number("skipped_pairs"));
  if (const auto* flow = t.meta.find("affine_shear_rate"); flow && *flow != "none") r->flow_.set(*flow);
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
  require_same("drift", o.settings_.remove_drift ? "removed" : "kept", settings_.remove_drift ? "removed" : "kept");
  require_same("dimension", std::to_string(o.dim_), std::to_string(dim_));
  spacing_.require_same(o.spacing_);
  flow_.merge(o.flow_, "affine_shear_rate");
  merge_part(o);
  take_pending();
  o.take_pending();
  for (std::size_t k = 0; k < sums_.size(); ++k) {
    Sums& s = sums_[k];
    const Sums& x = o.sums_[k];
    s.pairs += x.pairs, s.origins += x.origins;
    for (int a = 0; a < 3; ++a) s.d2[a] += x.d2[a], s.d4[a] += x.d4[a];
  }
  skipped_ += o.skipped_;
}

}  // namespace kin

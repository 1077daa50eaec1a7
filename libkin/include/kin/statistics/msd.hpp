#pragma once
// MsdStatistic ("msd", kin-msd): the mean-square nonaffine displacement of grains followed
// through time (GrainTracker), per component and lag tau = 1..max_lag frames, over every time
// origin (or the first alone, as LAMMPS's compute msd), with the non-Gaussian parameter
// alpha2 = <d^4> / (3 <d^2>^2) - 1 per component and the diffusion coefficients
// D = (slope of msd over the fitted lags) / 2 per component. D's error: the spread of the same
// slope over blocks of origins (the origins split into `blocks` runs of consecutive origins
// of the run's frames), sd / sqrt(blocks). Grain pairs (origin, origin + tau) in which a frame
// lacks the grain take no part, and are counted. Frames must be evenly spaced in time. The affine
// flow taken off is the frames' (kin::affine_shear_rate), its rate in the table.
// Parts of a run split by origins (shard_k of shard_n, by stride) merge into the whole run's
// statistic: each part is given every frame, and its part record holds its origins.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kin/frame_setting.hpp"
#include "kin/statistic.hpp"
#include "kin/statistics/lag_settings.hpp"
#include "kin/tracking.hpp"

namespace kin {

struct MsdSettings : LagSettings {
  bool first_origin_only = false;  // LAMMPS's compute msd: every lag from the first frame
  double fit_from = 0.5;           // D fits the lags from fit_from max_lag to max_lag
  // GrainTracker::Options::remove_drift; kept (false) for LAMMPS's compute msd and MDAnalysis.
  bool remove_drift = true;
};

class MsdStatistic final : public Statistic {
 public:
  static constexpr std::string_view kName = "msd";
  explicit MsdStatistic(MsdSettings settings);
  static std::unique_ptr<Statistic> from_table(const Table& table);

  std::string_view name() const override { return kName; }
  void add(const Frame& frame) override;
  void merge(const Statistic& other) override;
  void reset() override;
  Table table() const override;
  void require_result() const override;  // some pair at every lag (of a whole run)
  std::vector<std::string> warnings() const override;

  const MsdSettings& settings() const { return settings_; }
  int dimension() const { return dim_; }
  double dt() const { return spacing_.dt(); }
  // <d_a^2>(lag) over every pair (a: 0 x, 1 y, 2 z), lag from 1; and D_a with its error.
  double msd(int axis, std::int64_t lag) const;
  double alpha2(int axis, std::int64_t lag) const;
  double diffusion(int axis) const;
  double diffusion_error(int axis) const;
  std::int64_t pairs(std::int64_t lag) const;
  // How the grains were followed (GrainTracker::notes).
  const std::vector<std::string>& notes() const { return tracker_.notes(); }

 private:
  struct Sums {
    std::int64_t pairs = 0, origins = 0;
    double d2[3] = {0, 0, 0}, d4[3] = {0, 0, 0};
  };
  Sums& at(int block, std::int64_t lag) { return sums_[static_cast<std::size_t>(block * settings_.max_lag + lag - 1)]; }
  const Sums& at(int block, std::int64_t lag) const {
    take_pending();
    return sums_[static_cast<std::size_t>(block * settings_.max_lag + lag - 1)];
  }
  Sums total(std::int64_t lag) const;
  int block_of(std::int64_t origin) const;
  double slope(int axis, int block) const;  // -1: every block

  MsdSettings settings_;
  GrainTracker tracker_;
  FrameSetting flow_;  // the frames' affine flow rate (kin::affine_shear_rate), in the table
  // Frames are taken in batches of kBatch (take_pending, also on every read of the sums): each
  // batch against every lag at once, a few hundred grains at a time, so that what the lags read
  // stays in the cache; frame by frame, each frame read the whole window from memory (with the
  // lags in parallel, SIMD sums and the tracker's shortcut, 6.6 s -> 1.6 s on 10^4 grains x 500
  // frames, every lag; bench/README.md). Each (block, lag)'s sums are added by one thread, in a
  // fixed order: the result does not depend on the thread count. The cost is direct,
  // O(grains x frames x max_lag): exact sums per block of origins, d^4 for alpha2, and memory
  // bounded by the window, where an FFT (O(grains x frames log frames)) would need every frame.
  static constexpr std::int64_t kBatch = 16;
  void take_pending() const;
  // The last max_lag + kBatch frames' nonaffine positions in a ring, a slot per frame: x of every
  // grain, then y, then z; whether each grain was in the frame (1 or 0); whether all were.
  std::vector<double> ring_, present_;
  std::vector<char> complete_;
  std::size_t grains_ = 0, slots_ = 0;
  mutable std::int64_t taken_ = 0;  // frames whose pairs (as a lag's end) are in sums_
  mutable std::vector<Sums> sums_;  // [block][lag - 1]
  int dim_ = 0;
  EvenSpacing spacing_;
  std::int64_t frames_ = 0;
  mutable std::int64_t skipped_ = 0;  // grain pairs without the grain in one frame
};

}  // namespace kin

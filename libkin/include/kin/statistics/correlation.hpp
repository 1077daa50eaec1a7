#pragma once
// CorrelationStatistic ("correlation", kin-corr): the spatial correlation of a column (the
// paper's appendix B), C(D) along y with its length ell, or the map C(dx, dy(, dz)) by FFT with
// the lengths along each axis; lengths in d. The first frame fixes d (the diameter given, else the
// frame's), the map's grid and, along y, the largest separation: past half a periodic box's
// height C is that of the image coming back, so a max asked for past it is refused
// (kin::UsageError) and the default is cut to it (said in the table's max_cut=), but not in a
// part of a split run, whose parts would each cut it to their own first box.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kin/correlation.hpp"
#include "kin/statistic.hpp"

namespace kin {

struct CorrelationSettings {
  std::string column;
  double width = 1.0;  // coarse-graining length l, in d
  double max = 20.0;   // largest separation, in d (the map's lengths go up to it)
  bool default_max = true;
  bool part_of_split_run = false;
  double step = 0.5;  // of the separations, in d
  bool map = false;
  double spacing = 0.5;             // the map's grid, in d
  std::array<int, 3> grid_cells{};  // the map's cells along each edge (0: from spacing)
  std::optional<double> diameter;   // else the first frame's
};

class CorrelationStatistic final : public Statistic {
 public:
  static constexpr std::string_view kName = "correlation";
  explicit CorrelationStatistic(CorrelationSettings settings);
  ~CorrelationStatistic() override;
  static std::unique_ptr<Statistic> from_table(const Table& table);

  std::string_view name() const override { return kName; }
  void add(const Frame& frame) override;
  void merge(const Statistic& other) override;
  void reset() override;
  Table table() const override;

  const CorrelationSettings& settings() const { return settings_; }
  double diameter() const { return diameter_; }
  std::int64_t frames() const { return frames_; }
  const std::string& max_cut() const { return max_cut_; }
  // Along y: the separations in d and C at each; ell (0 before a frame).
  const std::vector<double>& separations() const { return deltas_; }
  std::vector<double> correlation() const;
  // The map (nullptr along y, or before the first frame).
  const CorrelationMap* map() const { return map_.get(); }

 private:
  void start(const Frame& frame);
  CorrelationSettings settings_;
  double diameter_ = 0.0;
  int dimension_ = 0;
  std::int64_t frames_ = 0;
  std::string max_cut_;
  std::vector<double> deltas_;              // in d
  std::optional<CorrelationAlongY> along_;  // lengths as in the frames
  std::unique_ptr<CorrelationMap> map_;     // lengths as in the frames
};

}  // namespace kin

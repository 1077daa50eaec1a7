#pragma once
// PdfStatistic ("pdf", kin-pdf): per column, its moments (count, NaN count, mean, standard
// deviation with ddof 0, skewness, Pearson kurtosis) and its histogram. With a range, every
// column's bins span it, and parts merge; without one, each column's bins span its own
// min:max and its values are held until table() (such a statistic does not merge). The table says
// what its rows are (grains, or neighbour pairs with their cutoff and the images' shear rate:
// kin::pair_rows of the frames), and a merge compares it.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kin/frame_setting.hpp"
#include "kin/histogram.hpp"
#include "kin/moments.hpp"
#include "kin/statistic.hpp"
#include "kin/units.hpp"

namespace kin {

struct PdfSettings {
  std::vector<std::string> columns;
  int bins = 100;
  std::optional<std::pair<double, double>> range;
  bool fits = false;  // the table's normal and laplace columns: densities of the same mean and std
  Units units;        // the columns' values are scaled to them (unit_factor) as they are added
};

class PdfStatistic final : public Statistic {
 public:
  static constexpr std::string_view kName = "pdf";
  explicit PdfStatistic(PdfSettings settings);
  static std::unique_ptr<Statistic> from_table(const Table& table);

  std::string_view name() const override { return kName; }
  void add(const Frame& frame) override;
  void merge(const Statistic& other) override;
  void reset() override;
  Table table() const override;
  void require_result() const override;  // each column has a value that is not NaN
  std::vector<std::string> warnings() const override;

  const PdfSettings& settings() const { return settings_; }
  std::int64_t frames() const { return frames_; }
  const Moments& moments(std::size_t column) const { return entries_[column].moments; }
  // The histogram as table() writes it (over the values' min:max when no range was set).
  Histogram histogram(std::size_t column) const;

 private:
  struct Entry {
    Moments moments;
    std::optional<Histogram> histogram;  // with a range
    std::vector<double> values;          // without one
  };
  PdfSettings settings_;
  FrameSetting rows_, pairs_cutoff_, pairs_shear_rate_;  // from the frames (kin::pair_rows)
  std::string unit_scales_;                              // of a table read back: what its units took d, rho and P from
  std::vector<Entry> entries_;
  std::int64_t frames_ = 0;
};

}  // namespace kin

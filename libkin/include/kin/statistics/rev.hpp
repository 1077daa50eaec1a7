#pragma once
// RevStatistic ("rev", kin-rev): per column, its REV curve <sigma>(W) (the paper's section V),
// widths in d, with W0 at each threshold. The first frame fixes d (the diameter given, else the
// frame's) and, for exact cells, checks the widths against its box: a width past its shortest
// edge has no whole cell; asked for, it is refused (kin::UsageError), the default widths are cut
// to what fits (said in the table's widths_cut=), but not in a part of a split run, whose parts
// would each cut them to their own first box.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kin/rev.hpp"
#include "kin/statistic.hpp"

namespace kin {

// The widths and thresholds the tools and the Python module take when none are given.
inline constexpr const char* kRevDefaultWidths = "2:40:1";
inline constexpr const char* kRevDefaultThresholds = "0.95";

struct RevSettings {
  std::vector<std::string> columns;
  std::vector<double> widths;   // in d
  bool default_widths = false;  // widths not asked for: cut to the box when they reach past it
  std::string width_text;       // the widths as given (for the messages)
  bool part_of_split_run = false;
  RevOptions options;
  std::vector<double> thresholds;  // for W0
  std::string threshold_text;      // as given ("0.95,0.9")
  std::optional<double> diameter;  // else the first frame's
};

class RevStatistic final : public Statistic {
 public:
  static constexpr std::string_view kName = "rev";
  explicit RevStatistic(RevSettings settings);
  static std::unique_ptr<Statistic> from_table(const Table& table);

  std::string_view name() const override { return kName; }
  void add(const Frame& frame) override;
  void merge(const Statistic& other) override;
  void reset() override;
  Table table() const override;
  std::vector<std::string> warnings() const override;

  const RevSettings& settings() const { return settings_; }
  // The curves, widths and cell sides in d; and d (0 before the first frame).
  std::vector<RevCurve> curves() const;
  double diameter() const { return diameter_; }
  // How the default widths were cut to the box ("" when they were not).
  const std::string& widths_cut() const { return widths_cut_; }

 private:
  std::string cells_text() const;
  void fit_widths_to_box(const Frame& frame);
  RevSettings settings_;
  double diameter_ = 0.0;
  int dimension_ = 0;
  std::string cells_;  // of a table read back: how its cells were laid, as it says
  std::string widths_cut_;
  std::vector<RevAccumulator> live_;  // the frames added since the last merge, lengths as in the frames
  std::vector<RevCurve> held_;        // the rest (merged or read back), in d
};

}  // namespace kin

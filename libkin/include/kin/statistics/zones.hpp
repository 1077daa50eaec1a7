#pragma once
// ZonesStatistic ("zones", kin-zones' report): hot and cold zones (the paper's Fig. 6 j-l) of
// several columns, the outliers of each (beyond k standard deviations of the frame's mean) and,
// per pair of columns, the grains that are outliers of both, against what chance gives.
#include <cstdint>
#include <string>
#include <vector>

#include "kin/statistic.hpp"
#include "kin/zones.hpp"

namespace kin {

struct ZonesSettings {
  std::vector<std::string> columns;
  double k = 2.0;
};

class ZonesStatistic final : public Statistic {
 public:
  static constexpr std::string_view kName = "zones";
  explicit ZonesStatistic(ZonesSettings settings);
  static std::unique_ptr<Statistic> from_table(const Table& table);

  std::string_view name() const override { return kName; }
  void add(const Frame& frame) override;
  void merge(const Statistic& other) override;
  void reset() override;
  Table table() const override;

  // A frame's flags, one vector per column (+1 hot, -1 cold, 0), and which values are not NaN:
  // add() is add_flags(flags(frame)); a tool that also writes the flags makes them once.
  struct Flags {
    std::vector<std::vector<std::int8_t>> zone;
    std::vector<std::vector<bool>> valid;
  };
  Flags flags(const Frame& frame) const;
  void add_flags(const Flags& flags);

  const ZonesSettings& settings() const { return settings_; }
  const Coincidence& counts() const { return counts_; }

 private:
  ZonesSettings settings_;
  Coincidence counts_;
};

}  // namespace kin

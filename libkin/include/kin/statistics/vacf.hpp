#pragma once
// VacfStatistic ("vacf", kin-vacf): the Lagrangian autocorrelation of columns (the velocity
// fluctuations dvx, dvy, or any) of grains followed by id, per lag tau = 0..max_lag frames over
// every time origin: <v(t0) v(t0 + tau)> and, normalised by its value at 0, C(tau); with the
// integrals from 0 to max_lag by the trapezoid rule: of the unnormalised one (Green-Kubo: the
// diffusion coefficient of that component, to compare with kin-msd's D) and of C (the
// integral time), their errors from blocks of origins. Pairs a frame lacks the grain of take no
// part; a pair with a NaN value in a column takes no part either, and is counted (COL.nan, and a
// warning). Frames evenly spaced in time; parts of the origins (--shard) merge as kin-msd's do.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "kin/statistic.hpp"
#include "kin/statistics/lag_settings.hpp"

namespace kin {

struct VacfSettings : LagSettings {
  std::vector<std::string> columns;
};

class VacfStatistic final : public Statistic {
 public:
  static constexpr std::string_view kName = "vacf";
  explicit VacfStatistic(VacfSettings settings);
  static std::unique_ptr<Statistic> from_table(const Table& table);

  std::string_view name() const override { return kName; }
  void add(const Frame& frame) override;
  void merge(const Statistic& other) override;
  void reset() override;
  Table table() const override;
  void require_result() const override;
  std::vector<std::string> warnings() const override;

  const VacfSettings& settings() const { return settings_; }
  // <v(0) v(lag)> of a column (by its place in the settings), C(lag), and the integrals.
  double correlation(std::size_t column, std::int64_t lag) const;
  double normalised(std::size_t column, std::int64_t lag) const;
  double integral(std::size_t column, int block = -1) const;  // of <v(0) v(tau)> d tau
  double integral_error(std::size_t column) const;
  double integral_time(std::size_t column) const;  // of C d tau

 private:
  std::size_t slot(int block, std::int64_t lag) const {
    return static_cast<std::size_t>(block) * static_cast<std::size_t>(settings_.max_lag + 1) +
           static_cast<std::size_t>(lag);
  }
  int block_of(std::int64_t origin) const;
  VacfSettings settings_;
  std::vector<std::int64_t> ids_;
  std::unordered_map<std::int64_t, std::size_t> index_;
  struct Held {
    std::int64_t index;
    std::vector<std::vector<double>> values;  // per column, per grain (NaN when absent)
    std::vector<char> present;                // per grain
  };
  std::deque<Held> window_;
  // Per (block, lag): pairs and origins, and per column the sum of v(0) v(lag).
  std::vector<std::int64_t> pairs_, origins_;
  std::vector<std::vector<double>> sums_;
  // Per column, the grain pairs (of this part's origins) left out for a NaN value of it there.
  std::vector<std::int64_t> nan_;
  EvenSpacing spacing_;
  std::int64_t frames_ = 0;
};

}  // namespace kin

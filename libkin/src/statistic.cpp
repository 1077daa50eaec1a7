#include "kin/statistic.hpp"

#include <mutex>

#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/statistics/correlation.hpp"
#include "kin/statistics/msd.hpp"
#include "kin/statistics/pdf.hpp"
#include "kin/statistics/rev.hpp"
#include "kin/statistics/vacf.hpp"
#include "kin/statistics/zones.hpp"

namespace kin {

namespace {

template <class S>
StatisticKind kind_of(std::string tool) {
  return {std::string(S::kName), std::move(tool), [](const Table& t) { return S::from_table(t); }};
}

struct Registry {
  std::mutex lock;
  // libkin's statistics, one row each: a new one in libkin is its file and a row here.
  std::vector<StatisticKind> kinds{kind_of<PdfStatistic>("kin-pdf"),          kind_of<RevStatistic>("kin-rev"),
                                   kind_of<CorrelationStatistic>("kin-corr"), kind_of<ZonesStatistic>("kin-zones"),
                                   kind_of<MsdStatistic>("kin-msd"),          kind_of<VacfStatistic>("kin-vacf")};
};

Registry& registry() {
  static Registry r;  // made on first use: registrations at namespace scope in other files come first
  return r;
}

std::string known_names() {
  std::string out;
  for (const auto& k : statistic_kinds()) out += (out.empty() ? "" : ", ") + k.name;
  return out;
}

}  // namespace

void Statistic::merge_part(const Statistic& other) { merge_parts(part_, other.part_); }

void Statistic::write_part(Table& table) const {
  if (part_) table.meta.set("part", part_->to_text());
}

void Statistic::read_part(const Table& table) { part_ = kin::read_part(table); }

std::optional<PartRecord> read_part(const Table& table) {
  const auto* text = table.meta.find("part");
  if (text == nullptr) return std::nullopt;
  return PartRecord::from_text(*text);
}

void merge_parts(std::optional<PartRecord>& mine, const std::optional<PartRecord>& theirs) {
  if (!mine || !theirs) {
    mine.reset();
    return;
  }
  mine->merge(*theirs);
}

void Statistic::throw_other_statistic(const Statistic& self, const Statistic& other) {
  throw Error("a " + std::string(other.name()) + " statistic, the first is a " + std::string(self.name()) +
              " statistic");
}

void register_statistic(StatisticKind kind) {
  Registry& r = registry();
  const std::lock_guard guard(r.lock);
  for (const auto& k : r.kinds) {
    if (k.name == kind.name) throw Error("a statistic named '" + kind.name + "' is registered already");
  }
  r.kinds.push_back(std::move(kind));
}

std::vector<StatisticKind> statistic_kinds() {
  Registry& r = registry();
  const std::lock_guard guard(r.lock);
  return r.kinds;
}

std::optional<std::string> statistic_name(const Table& table) {
  if (const auto* name = table.meta.find("statistic")) return *name;
  const auto* tool = table.meta.find("tool");
  if (tool == nullptr) return std::nullopt;
  for (const auto& k : statistic_kinds()) {
    if (!k.tool.empty() && k.tool == *tool) return k.name;
  }
  return std::nullopt;
}

std::unique_ptr<Statistic> read_statistic(const Table& table) {
  const auto name = statistic_name(table);
  if (!name) {
    const auto* tool = table.meta.find("tool");
    throw Error(std::string(tool ? "a " + *tool + " table" : "a table of no tool") + " holds no statistic kin knows (" +
                known_names() + ")");
  }
  for (const auto& k : statistic_kinds()) {
    if (k.name == *name) return k.read(table);
  }
  throw Error("statistic '" + *name + "' is none kin knows (" + known_names() + ")");
}

void require_same(const std::string& setting, const std::string& theirs, const std::string& mine) {
  if (theirs != mine) throw Error(setting + " differs: " + theirs + " here, " + mine + " in the first table");
}

void set_meta(Table& table, const std::string& key, std::int64_t value) { table.meta.set(key, std::to_string(value)); }
void set_meta(Table& table, const std::string& key, double value) { table.meta.set(key, format_number(value)); }
void set_meta(Table& table, const std::string& key, const std::string& value) { table.meta.set(key, value); }

}  // namespace kin

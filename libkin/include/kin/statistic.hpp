#pragma once
// Statistic: what a run accumulates over frames, with one lifecycle for all of them. add() takes
// a frame; merge() adds another instance's sums (the same statistic with the same settings, of
// other frames: parts of a run split by --shard, Slurm array tasks, blocks of frames); reset()
// empties it, settings kept; table() gives its kin::Table: "# statistic=NAME", the part record
// (which frames of which inputs it holds), the settings, the exact sums and the numbers derived
// from them. read_statistic() makes the instance back from such a table, through a registry
// keyed by the "# statistic=" line, so a merge (kin-merge) needs no list of statistics: counts
// and histograms merge exactly, sums and what is derived from them to round-off, in any order
// and grouping. Instances with other settings refuse to merge, naming the setting.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kin/frame.hpp"
#include "kin/number_format.hpp"
#include "kin/part.hpp"
#include "kin/table.hpp"

namespace kin {

class Statistic {
 public:
  virtual ~Statistic() = default;

  // The registry's key: the table's "# statistic=" value.
  virtual std::string_view name() const = 0;
  virtual void add(const Frame& frame) = 0;
  // Throws kin::Error "<setting> differs: A here, B in the first table" when the settings
  // differ, and when other is another statistic or holds a frame this one holds.
  virtual void merge(const Statistic& other) = 0;
  virtual void reset() = 0;
  virtual Table table() const = 0;
  // Throws kin::Error when what was added makes no result (a PDF of a column all NaN).
  virtual void require_result() const {}
  // What a reader of the result should be told (a W0 its curve never reaches); the tools say
  // them on stderr.
  virtual std::vector<std::string> warnings() const { return {}; }

  // The frames it holds (nullopt for a table of a kin before parts were recorded: such tables
  // merge without the check, and the merge holds none).
  const std::optional<PartRecord>& part() const { return part_; }
  void set_part(std::optional<PartRecord> part) { part_ = std::move(part); }
  // Records a frame in the part record (made if there is none): what a front end that adds
  // frames itself records of them.
  void record_frame(const Frame& frame) { own_part().add(frame); }

 protected:
  // For merge(): other as this statistic's own type, or an error naming both.
  template <class S>
  static const S& same_statistic(const Statistic& self, const Statistic& other) {
    const auto* s = dynamic_cast<const S*>(&other);
    if (s == nullptr) throw_other_statistic(self, other);
    return *s;
  }
  // Adds other's part record to this one's; throws when a frame is in both.
  void merge_part(const Statistic& other);
  // The part record, made empty if there is none, for a statistic that records its frames itself.
  PartRecord& own_part() {
    if (!part_) part_.emplace();
    return *part_;
  }
  // The part record as "# part=" (when there is one); read back by read_part.
  void write_part(Table& table) const;
  void read_part(const Table& table);

 private:
  [[noreturn]] static void throw_other_statistic(const Statistic& self, const Statistic& other);
  std::optional<PartRecord> part_;
};

// A statistic the registry knows: its name, the tool whose tables before "# statistic=" lines
// hold it ("" for none), and how to make it from its table.
struct StatisticKind {
  std::string name;
  std::string tool;
  std::function<std::unique_ptr<Statistic>(const Table&)> read;
};

// Adds a kind; throws kin::Error when its name is taken. Statistics outside libkin register
// themselves with a StatisticRegistration at namespace scope in their file; libkin's own are in
// the registry from the start (a static library leaves out a file nothing calls, and a static
// object in it with it).
void register_statistic(StatisticKind kind);
struct StatisticRegistration {
  explicit StatisticRegistration(StatisticKind kind) { register_statistic(std::move(kind)); }
};
// The kinds registered, libkin's first.
std::vector<StatisticKind> statistic_kinds();

// The table's statistic: by its "# statistic=" line, or for a table without one (written by a
// kin before it) by its "# tool=" line. Throws kin::Error naming the statistics it knows when
// the table is none of theirs.
std::unique_ptr<Statistic> read_statistic(const Table& table);
// The name read_statistic goes by: "# statistic=", else the kind of "# tool=", else nullopt.
std::optional<std::string> statistic_name(const Table& table);

// A table's "# part=" record: nullopt for a table without one (see Statistic::part).
std::optional<PartRecord> read_part(const Table& table);
// Adds theirs to mine (mine becomes nullopt when either is); throws when a frame is in both.
void merge_parts(std::optional<PartRecord>& mine, const std::optional<PartRecord>& theirs);

// Helpers of the statistics' table forms and merges (and kin::join, kin/number_format.hpp).
// Throws "<setting> differs: A here, B in the first table" unless a == b.
void require_same(const std::string& setting, const std::string& theirs, const std::string& mine);
// meta values: integers as integers, reals in shortest round-trip form.
void set_meta(Table& table, const std::string& key, std::int64_t value);
void set_meta(Table& table, const std::string& key, double value);
void set_meta(Table& table, const std::string& key, const std::string& value);

}  // namespace kin

#pragma once
// The statistics tools' results (kin-pdf, kin-rev, kin-corr, kin-zones): what a run
// accumulates, written to its table with the exact sums beside the numbers derived from them,
// read back from such a table, and merged with another run's. A tool writes its result; kin-merge
// reads any number of tables of one tool, merges them in any order and grouping, and writes the
// same table the unsplit run writes (counts and histograms exactly, sums and derived numbers to
// round-off). Results taken with other settings refuse to merge, naming the setting.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kin/correlation.hpp"
#include "kin/formats/table.hpp"
#include "kin/histogram.hpp"
#include "kin/moments.hpp"
#include "kin/part.hpp"
#include "kin/rev.hpp"
#include "kin/table.hpp"
#include "kin/zones.hpp"

namespace kin::tools {

using formats::TableWriter;

// "# inputs=": the one input's name, or how many there were ("3 files", "7 tables").
std::string inputs_text(const std::vector<std::string>& paths, const std::string& what = "files");

// "a,b,c"; numbers in shortest round-trip form.
std::string join(const std::vector<std::string>& items, char separator = ',');
std::string join(const std::vector<double>& numbers, char separator = ',');

// Throws "<setting> differs: A here, B in the first table" unless a == b.
void require_same(const std::string& setting, const std::string& a, const std::string& b);

// "# part=": the frames of which inputs a table holds (kin::PartRecord); nullopt for a table of
// a kin before it was recorded, whose merges cannot be checked (and hold none either).
void write_part(TableWriter& table, const std::optional<PartRecord>& part);
std::optional<PartRecord> read_part(const Table& table);
// Adds theirs to mine; throws when a frame is in both (the same part twice, a copy of it).
void merge_parts(std::optional<PartRecord>& mine, const std::optional<PartRecord>& theirs);

// kin-pdf: per column, its moments and its histogram.
struct PdfResult {
  struct Entry {
    std::string column;
    Moments moments;
    Histogram histogram;
  };
  std::vector<Entry> entries;
  std::string units = "raw";
  int bins = 100;
  std::optional<std::pair<double, double>> range;  // --range (else each column's min:max)
  bool fits = false;
  std::int64_t frames = 0;
  std::string unit_scales;  // --units inertial: where d, rho and P came from (a merge needs them equal)
  std::optional<PartRecord> part;

  void write(TableWriter& table) const;  // after "# inputs="
  static PdfResult read(const Table& table);
  void merge(const PdfResult& other);
};

// kin-rev: per column, its REV curve (sums in d).
struct RevResult {
  struct Entry {
    std::string column;
    RevCurve curve;
  };
  std::vector<Entry> entries;
  int ddof = 0;
  double diameter = 0.0;
  int dimension = 2;
  std::string cells;               // how cells were laid, as the table says it
  std::vector<double> thresholds;  // for W0
  std::string threshold_text;      // as given (0.95,0.9)
  std::string widths_cut;          // when the default widths were cut to the box: how ("" when not)
  std::optional<PartRecord> part;

  void write(TableWriter& table) const;
  static RevResult read(const Table& table);
  void merge(const RevResult& other);
};

// kin-corr: C(D) along y (separations in d) or the map.
struct CorrResult {
  std::string column;
  double diameter = 0.0;
  double width = 1.0;   // coarse-graining length, in d
  double max = 20.0;    // largest separation, in d (the map's lengths go up to it)
  std::string max_cut;  // when the default max was cut to half the box: how ("" when not)
  std::optional<PartRecord> part;
  double spacing = 0.5;  // the map's grid, in d
  std::int64_t frames = 0;
  std::optional<CorrelationAlongY> along;  // separations and width in d
  std::shared_ptr<CorrelationMap> map;     // lengths as in the frames

  void write(TableWriter& table) const;
  static CorrResult read(const Table& table);
  void merge(const CorrResult& other);
};

// kin-zones' report: outlier counts per column and coincidences per pair.
struct ZonesResult {
  std::vector<std::string> columns;
  double k = 2.0;
  std::optional<Coincidence> counts;
  std::optional<PartRecord> part;

  void write(TableWriter& table) const;
  static ZonesResult read(const Table& table);
  void merge(const ZonesResult& other);
};

}  // namespace kin::tools

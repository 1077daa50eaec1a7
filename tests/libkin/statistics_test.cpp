// The statistics' one lifecycle, through the library alone (no tools/ code): a trajectory
// written and read back through the formats API, split into parts as --shard splits it, each
// part's statistics written to tables and read back through the registry, merged, and
// compared with the statistics of the whole run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

#include "kin/error.hpp"
#include "kin/formats/format.hpp"
#include "kin/formats/frame_source.hpp"
#include "kin/formats/table.hpp"
#include "kin/number_format.hpp"
#include "kin/statistic.hpp"
#include "kin/statistics/correlation.hpp"
#include "kin/statistics/pdf.hpp"
#include "kin/statistics/rev.hpp"
#include "kin/statistics/zones.hpp"
#include "support/parts.hpp"

namespace kin {
namespace {

// A toy statistic of the test tree: the frames and grains it saw. It registers itself; nothing
// in libkin names it.
class FrameCount final : public Statistic {
 public:
  static constexpr std::string_view kName = "test-frame-count";
  std::string_view name() const override { return kName; }
  void add(const Frame& frame) override {
    ++frames_;
    grains_ += static_cast<std::int64_t>(frame.size());
  }
  void merge(const Statistic& other) override {
    const auto& o = same_statistic<FrameCount>(*this, other);
    merge_part(o);
    frames_ += o.frames_;
    grains_ += o.grains_;
  }
  void reset() override {
    frames_ = grains_ = 0;
    set_part(std::nullopt);
  }
  Table table() const override {
    Table t;
    set_meta(t, "statistic", std::string(kName));
    write_part(t);
    auto& frames = t.add_integer("frames");
    auto& grains = t.add_integer("grains");
    frames.push_back(frames_);
    grains.push_back(grains_);
    return t;
  }
  static std::unique_ptr<Statistic> from_table(const Table& t) {
    auto s = std::make_unique<FrameCount>();
    s->frames_ = t.integer("frames")[0];
    s->grains_ = t.integer("grains")[0];
    s->read_part(t);
    return s;
  }
  std::int64_t frames() const { return frames_; }
  std::int64_t grains() const { return grains_; }

 private:
  std::int64_t frames_ = 0, grains_ = 0;
};

const StatisticRegistration kFrameCount{{std::string(FrameCount::kName), "", FrameCount::from_table}};

// A sheared 2D flow's frames: grains on a jittered lattice in a Lees-Edwards box 24 d x 24 d,
// d = 1, with independent normal dvx, dvy and eps_s, a column w correlated with eps_s, and a
// rate that drifts from frame to frame (so that parts differ).
Frame flow_frame(int index, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  Frame f;
  f.dim = 2;
  f.step = 100 * index;
  f.box.lengths = {24.0, 24.0, 1.0};
  f.box.periodic = {true, true, false};
  f.box.xy = 0.5 * index;
  f.box.set_shear(0.01);
  const int n = 24;
  f.resize(static_cast<std::size_t>(n * n));
  auto x = f.add_real("x"), y = f.add_real("y"), radius = f.add_real("radius");
  auto dvx = f.add_real("dvx"), dvy = f.add_real("dvy"), eps = f.add_real("eps_s"), w = f.add_real("w");
  auto id = f.add_integer("id");
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(j * n + i);
      id[k] = static_cast<std::int64_t>(k) + 1;
      x[k] = i + 0.5 + jitter(rng);
      y[k] = j + 0.5 + jitter(rng);
      radius[k] = 0.5;
      dvx[k] = normal(rng);
      dvy[k] = (1.0 + 0.1 * index) * normal(rng);
      eps[k] = 0.01 + 0.003 * normal(rng);
      w[k] = eps[k] + 0.002 * normal(rng);
    }
  }
  return f;
}

// Every libkin statistic with settings that let parts merge (the PDF with a range).
std::vector<std::unique_ptr<Statistic>> every_statistic() {
  std::vector<std::unique_ptr<Statistic>> s;
  s.push_back(std::make_unique<PdfStatistic>(PdfSettings{
      .columns = {"dvy", "eps_s", "dvx"}, .bins = 16, .range = std::pair{-4.0, 4.0}, .fits = true, .units = {}}));
  s.push_back(std::make_unique<RevStatistic>(RevSettings{.columns = {"eps_s", "w"},
                                                         .widths = {2, 3, 4, 6},
                                                         .default_widths = false,
                                                         .width_text = "2,3,4,6",
                                                         .part_of_split_run = true,
                                                         .options = {},
                                                         .thresholds = {0.9, 0.95},
                                                         .threshold_text = "0.9,0.95",
                                                         .diameter = std::nullopt}));
  CorrelationSettings along{.column = "dvy",
                            .width = 1.0,
                            .max = 6.0,
                            .default_max = false,
                            .part_of_split_run = true,
                            .step = 0.5,
                            .map = false,
                            .spacing = 0.5,
                            .grid_cells = {},
                            .diameter = std::nullopt};
  s.push_back(std::make_unique<CorrelationStatistic>(along));
  CorrelationSettings map = along;
  map.map = true;
  map.spacing = 1.5;
  s.push_back(std::make_unique<CorrelationStatistic>(map));
  s.push_back(std::make_unique<ZonesStatistic>(ZonesSettings{.columns = {"eps_s", "w", "dvy"}, .k = 1.5}));
  s.push_back(std::make_unique<FrameCount>());
  return s;
}

// Equal tables up to round-off: the same metadata keys, names and types, text and integers
// equal, reals within 1e-12 relative (or both NaN), also where metadata holds several numbers.
void expect_same_table(const Table& want, const Table& got, const std::string& what) {
  const auto near = [](const std::string& a, const std::string& b) {
    if (a == b) return true;
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
    if (*end_a != '\0' || *end_b != '\0') {
      // Lists of numbers (edge_sums): each within round-off.
      std::istringstream sa(a), sb(b);
      double u = 0, v = 0;
      int n = 0;
      while (sa >> u && sb >> v) {
        if (std::abs(u - v) > 1e-12 * std::max(1.0, std::abs(u))) return false;
        ++n;
      }
      return n > 1 && sa.eof() && sb.eof();
    }
    return (std::isnan(x) && std::isnan(y)) || std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(x));
  };
  ASSERT_EQ(want.meta.entries().size(), got.meta.entries().size()) << what;
  for (std::size_t k = 0; k < want.meta.entries().size(); ++k) {
    const auto& [key, value] = want.meta.entries()[k];
    EXPECT_EQ(key, got.meta.entries()[k].first) << what;
    // (Part records hold a run each part: the same frames, test::expect_same_frames says.)
    if (key == "part") {
      test::expect_same_frames(read_part(got), read_part(want));
      continue;
    }
    EXPECT_TRUE(near(value, got.meta.entries()[k].second))
        << what << ": " << key << " = " << value << " whole, " << got.meta.entries()[k].second << " merged";
  }
  ASSERT_EQ(want.names(), got.names()) << what;
  ASSERT_EQ(want.rows(), got.rows()) << what;
  for (std::size_t c = 0; c < want.columns().size(); ++c) {
    const Column& a = want.columns()[c];
    const Column& b = got.columns()[c];
    ASSERT_EQ(a.type(), b.type()) << what << ": " << a.name;
    if (a.type() != ColumnType::Real) {
      EXPECT_EQ(a.data, b.data) << what << ": " << a.name;
      continue;
    }
    const auto& x = std::get<std::vector<double>>(a.data);
    const auto& y = std::get<std::vector<double>>(b.data);
    for (std::size_t r = 0; r < x.size(); ++r) {
      EXPECT_TRUE(near(format_number(x[r]), format_number(y[r]))) << what << ": " << a.name << " row " << r;
    }
  }
}

// A table through its text and back, as kin-merge reads it.
Table through_text(const Table& t) { return formats::read_table_from_memory(formats::table_text(t), "table"); }

class StatisticsOfARun : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ =
        (std::filesystem::temp_directory_path() / ("kin_statistics_" + std::to_string(::getpid()) + ".xyz")).string();
    std::mt19937_64 rng(7);
    auto writer = formats::open_writer(path_, formats::Format::ExtXyz);
    for (int k = 0; k < kFrames; ++k) writer->write(flow_frame(k, rng));
    writer->close();
  }
  void TearDown() override { std::filesystem::remove(path_); }

  // Each of `parts` parts of the trajectory read by a frame source as --shard K/N reads it
  // (by stride, or by blocks of consecutive frames), into statistics of its own.
  std::vector<std::vector<std::unique_ptr<Statistic>>> parts_of_the_run(int parts, bool blocks = false) const {
    std::vector<std::vector<std::unique_ptr<Statistic>>> out;
    for (int k = 1; k <= parts; ++k) {
      formats::FrameSource source({.paths = {path_},
                                   .frames = {},
                                   .shard = {.k = k, .n = parts, .blocks = blocks},
                                   .columns = {},
                                   .dim = 0,
                                   .boxes = {},
                                   .context = {},
                                   .pass_repeats = false,
                                   .tell = {}});
      out.push_back(every_statistic());
      Frame frame;
      while (source.next(frame)) {
        for (auto& s : out.back()) s->add(frame);
      }
      for (auto& s : out.back()) s->set_part(source.part());
    }
    return out;
  }

  static constexpr int kFrames = 7;
  std::string path_;
};

TEST_F(StatisticsOfARun, PartsMergedThroughTheRegistryGiveTheTablesOfTheWholeRun) {
  auto whole = std::move(parts_of_the_run(1)[0]);
  auto parts = parts_of_the_run(3);
  for (std::size_t s = 0; s < whole.size(); ++s) {
    // Each part to its table and back, by its "# statistic=" line alone, then merged in order.
    std::unique_ptr<Statistic> merged = read_statistic(through_text(parts[0][s]->table()));
    for (std::size_t p = 1; p < parts.size(); ++p) merged->merge(*read_statistic(through_text(parts[p][s]->table())));
    const Table want = whole[s]->table();
    expect_same_table(want, merged->table(), std::string(whole[s]->name()));
    test::expect_same_frames(merged->part(), whole[s]->part());
  }
}

TEST_F(StatisticsOfARun, LiveInstancesOfBlocksMergeAsTheirTablesDo) {
  auto whole = std::move(parts_of_the_run(1)[0]);
  auto parts = parts_of_the_run(2, true);
  for (std::size_t s = 0; s < whole.size(); ++s) {
    parts[1][s]->merge(*parts[0][s]);  // the other order, without a table in between
    expect_same_table(whole[s]->table(), parts[1][s]->table(), std::string(whole[s]->name()));
  }
}

TEST_F(StatisticsOfARun, APartMergedTwiceIsRefused) {
  auto parts = parts_of_the_run(2);
  for (auto& s : parts[0]) {
    const auto copy = read_statistic(through_text(s->table()));
    EXPECT_THROW(s->merge(*copy), Error) << s->name();
  }
}

TEST_F(StatisticsOfARun, ResetLeavesTheSettingsAndForgetsTheFrames) {
  auto once = std::move(parts_of_the_run(1)[0]);
  auto twice = std::move(parts_of_the_run(1)[0]);
  auto reader = formats::open_reader(path_);
  Frame frame;
  for (auto& s : twice) s->reset();
  for (std::int64_t index = 0; reader->next(frame); ++index) {
    for (auto& s : twice) s->add(frame);
  }
  for (std::size_t s = 0; s < once.size(); ++s) {
    once[s]->set_part(std::nullopt);
    expect_same_table(once[s]->table(), twice[s]->table(), std::string(once[s]->name()));
  }
}

TEST(StatisticRegistry, KnowsLibkinsStatisticsAndOnesRegisteredOutsideIt) {
  std::vector<std::string> names;
  for (const auto& k : statistic_kinds()) names.push_back(k.name);
  for (const char* n : {"pdf", "rev", "correlation", "zones", "test-frame-count"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  EXPECT_THROW(register_statistic({"pdf", "", FrameCount::from_table}), Error);
}

TEST(StatisticRegistry, ReadsATableOfAKinBeforeStatisticLinesByItsTool) {
  Frame frame;
  frame.dim = 2;
  frame.resize(4);
  auto v = frame.add_real("v");
  for (std::size_t i = 0; i < 4; ++i) v[i] = static_cast<double>(i);
  PdfStatistic pdf({.columns = {"v"}, .bins = 4, .range = std::pair{0.0, 4.0}, .fits = false, .units = {}});
  pdf.add(frame);
  Table old = pdf.table();
  old.meta.erase("statistic");
  old.meta.set("tool", "kin-pdf");
  const auto back = read_statistic(old);
  EXPECT_EQ(back->name(), "pdf");
  Table none = old;
  none.meta.set("tool", "kin-fit");
  EXPECT_THROW(read_statistic(none), Error);
}

TEST(StatisticMerge, AnotherStatisticOrOtherSettingsAreRefusedNamingWhatDiffers) {
  PdfStatistic a({.columns = {"v"}, .bins = 4, .range = std::pair{0.0, 4.0}, .fits = false, .units = {}});
  PdfStatistic b({.columns = {"v"}, .bins = 5, .range = std::pair{0.0, 4.0}, .fits = false, .units = {}});
  FrameCount c;
  try {
    a.merge(b);
    FAIL() << "merged 4 bins with 5";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "bins differs: 5 here, 4 in the first table");
  }
  EXPECT_THROW(a.merge(c), Error);
}

TEST(PdfStatistic, UncorrelatedNormalValuesHaveKurtosisThreeInEveryPartAndMerged) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 2.0);
  PdfSettings settings{.columns = {"v"}, .bins = 40, .range = std::pair{-10.0, 10.0}, .fits = false, .units = {}};
  PdfStatistic whole(settings), first(settings), second(settings);
  for (int k = 0; k < 20; ++k) {
    Frame f;
    f.dim = 2;
    f.resize(10000);
    auto v = f.add_real("v");
    for (double& x : v) x = normal(rng);
    whole.add(f);
    (k % 2 ? second : first).add(f);
  }
  first.merge(second);
  EXPECT_NEAR(whole.moments(0).kurtosis(), 3.0, 0.05);
  EXPECT_NEAR(whole.moments(0).stddev(), 2.0, 0.01);
  EXPECT_EQ(first.moments(0).count(), 200000);
  EXPECT_NEAR(first.moments(0).kurtosis(), whole.moments(0).kurtosis(), 1e-12);
  for (int bin = 0; bin < 40; ++bin) EXPECT_EQ(first.histogram(0).count(bin), whole.histogram(0).count(bin));
}

}  // namespace
}  // namespace kin

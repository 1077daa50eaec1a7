#include "kin/part.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>
#include <tuple>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin {

namespace {

constexpr std::size_t kWitnessGrains = 4;
constexpr std::size_t kSampled = 4;
constexpr std::size_t kTableColumns = 6;
// Runs longer than 2^40 frames, and strides beyond 2^62, are none a record holds (so that no
// sum of steps or frames overflows).
constexpr std::int64_t kLongestRun = std::int64_t{1} << 40;
constexpr std::int64_t kLongestStride = std::int64_t{1} << 62;

// Products of two strides need more than 64 bits.
__extension__ using Wide = __int128;

// splitmix64's finaliser: the ids' hash is the sum of their mixes, so the rows' order is no matter.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

bool close(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b));
}

// Which steps a run witnesses besides its first: the lowest of a hash of the step, a sample two
// runs over overlapping steps share with a chance that grows with their overlap (min-hash).
std::uint64_t sample_key(std::int64_t step) { return mix(static_cast<std::uint64_t>(step) ^ 0x5bd1e995ull); }

// The smallest common term of two arithmetic progressions (first, last, stride > 0), if any.
std::optional<std::int64_t> first_common(std::int64_t a0, std::int64_t a1, std::int64_t da, std::int64_t b0,
                                         std::int64_t b1, std::int64_t db) {
  const std::int64_t lo = std::max(a0, b0), hi = std::min(a1, b1);
  if (lo > hi) return std::nullopt;
  // a0 + i da = b0 + j db: solvable when gcd(da, db) divides b0 - a0 (extended Euclid for i).
  const std::int64_t g = std::gcd(da, db);
  const Wide diff = static_cast<Wide>(b0) - a0;
  if (diff % g != 0) return std::nullopt;
  Wide old_r = da, r = db, old_s = 1, s = 0;
  while (r != 0) {
    const Wide q = old_r / r;
    std::tie(old_r, r) = std::pair{r, old_r - q * r};
    std::tie(old_s, s) = std::pair{s, old_s - q * s};
  }
  const Wide period = static_cast<Wide>(da / g) * db;  // lcm
  const Wide m = db / g;
  Wide i = (old_s * (diff / g)) % m;
  if (i < 0) i += m;
  Wide x = a0 + i * da;  // a common term; the first at or above lo:
  if (x < lo) x += ((lo - x + period - 1) / period) * period;
  if (x > lo) x -= ((x - lo) / period) * period;
  if (x < lo) x += period;
  if (x > hi) return std::nullopt;
  return static_cast<std::int64_t>(x);
}

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

// A value for the record: 9 significant digits hold what a comparison to 1e-6 needs.
std::string short_number(double v) {
  if (std::isnan(v)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

std::string witness_text(const FrameWitness& w) {
  std::string out = "[";
  out.append(std::to_string(w.step)).append(" t=").append(short_number(w.time));
  out.append(" n=").append(std::to_string(w.count)).append(" ids=").append(hex(w.ids)).append(" r=");
  for (std::size_t k = 0; k < w.values.size(); ++k) out.append(k ? "/" : "").append(short_number(w.values[k]));
  return out.append("]");
}

std::string describe_steps(std::int64_t first, std::int64_t last) {
  return first == last ? "step " + std::to_string(first)
                       : "steps " + std::to_string(first) + " to " + std::to_string(last);
}

}  // namespace

FrameWitness FrameWitness::of(const Frame& frame) {
  FrameWitness w;
  w.step = frame.step;
  w.time = frame.time;
  w.count = static_cast<std::int64_t>(frame.size());
  const std::size_t n = frame.size(), keep = std::min(kWitnessGrains, n);
  const bool grains = frame.has("id") && frame.column("id").type() == ColumnType::Integer;
  std::vector<std::size_t> rows;
  std::vector<std::string> columns;
  if (grains) {
    const auto id = frame.integer("id");
    for (const auto v : id) w.ids += mix(static_cast<std::uint64_t>(v));
    w.ids |= 1;  // (never 0, which says "no ids")
    // The grains whose ids hash lowest, whatever the rows' order (not the smallest ids: a rough
    // wall of fixed grains is often numbered first, and sits alike in every replica).
    rows.resize(n);
    std::iota(rows.begin(), rows.end(), std::size_t{0});
    const auto key = [&](std::size_t r) {
      return std::pair{mix(static_cast<std::uint64_t>(id[r]) ^ 0xa5a5ull), id[r]};
    };
    std::partial_sort(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(keep), rows.end(),
                      [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    rows.resize(keep);
    if (frame.has("x") && frame.has("y")) {
      columns = {"x", "y"};
      if (frame.dim == 3 && frame.has("z")) columns.push_back("z");
    }
  } else {
    // Rows that are not grains (a table read as frames): spread over it, and of several real
    // columns, since tables of one grid share their cells' x and y.
    for (std::size_t k = 0; k < keep; ++k) rows.push_back(n <= kWitnessGrains ? k : k * (n - 1) / (keep - 1));
  }
  if (columns.empty()) {
    const std::size_t most = grains ? 3 : kTableColumns;
    for (const Column& c : frame.columns()) {
      if (c.type() == ColumnType::Real && columns.size() < most) columns.push_back(c.name);
    }
  }
  std::vector<std::span<const double>> values;
  for (const auto& c : columns) {
    if (frame.column(c).type() == ColumnType::Real) values.push_back(frame.real(c));
  }
  for (const std::size_t row : rows) {
    for (const auto& v : values) w.values.push_back(v[row]);
  }
  return w;
}

bool FrameWitness::same_frame(const FrameWitness& o) const {
  if (step != o.step || count != o.count || ids != o.ids || values.size() != o.values.size()) return false;
  // (A copy without times, a LAMMPS dump without dump_modify time, is the frame all the same.)
  if (!std::isnan(time) && !std::isnan(o.time) && !close(time, o.time)) return false;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!close(values[k], o.values[k])) return false;
  }
  return true;
}

void PartRecord::add(const Frame& frame) { add(FrameWitness::of(frame)); }

void PartRecord::add(const FrameWitness& w) {
  if (!runs_.empty()) {
    Run& r = runs_.back();
    const bool one = r.first == r.last && r.stride != 0;
    if (w.step == r.first && (one || r.stride == 0)) {
      // Frames that do not advance in step: one step repeated.
      r.stride = 0;
      ++r.repeats;
      if (r.witnesses.size() < 1 + kSampled) r.witnesses.push_back(w);
      return;
    }
    const Wide advance = static_cast<Wide>(w.step) - r.last;
    if (r.stride != 0 && advance > 0 && (one || advance == r.stride) && advance <= kLongestStride) {
      if (one) r.stride = w.step - r.first;
      r.last = w.step;
      // The sampled steps after the first frame's, lowest key first.
      auto& kept = r.witnesses;
      kept.push_back(w);
      std::stable_sort(kept.begin() + 1, kept.end(),
                       [](const auto& x, const auto& y) { return sample_key(x.step) < sample_key(y.step); });
      if (kept.size() > 1 + kSampled) kept.pop_back();
      return;
    }
  }
  runs_.push_back(Run{w.step, w.step, 1, 1, {w}});
}

std::int64_t PartRecord::frames() const {
  std::int64_t n = 0;
  for (const Run& r : runs_) n += r.frames();
  return n;
}

std::string PartRecord::overlap(const Run& a, const Run& b) {
  // (A step repeated is a progression of one term, for the intersection.)
  const auto common = first_common(a.first, a.last, std::max<std::int64_t>(a.stride, 1), b.first, b.last,
                                   std::max<std::int64_t>(b.stride, 1));
  if (!common) return "";
  // A step repeated names no one frame: there, frames of one time (when both have one) are
  // compared instead.
  const bool stepped = a.stride != 0 && b.stride != 0;
  const auto same_moment = [&](const FrameWitness& x, const FrameWitness& y) {
    if (stepped) return x.step == y.step;
    return !std::isnan(x.time) && !std::isnan(y.time) && close(x.time, y.time);
  };
  // Of the same grains? Their witnesses' counts and ids say (a run's frames may differ in count).
  // A frame of a moment of both that differs says other runs, even where another agrees
  // (replicas from one packing share their first frame).
  bool same_grains = false, differ = false;
  const FrameWitness* matched = nullptr;
  for (const auto& x : a.witnesses) {
    for (const auto& y : b.witnesses) {
      if (x.count != y.count || x.ids != y.ids) continue;
      same_grains = true;
      if (x.step != y.step) continue;
      if (!x.same_frame(y)) {
        differ = differ || same_moment(x, y);
      } else if (matched == nullptr) {
        matched = &x;
      }
    }
  }
  // (Where the step names no frame, one that matches is the same frame whatever else differs.)
  if (!same_grains || (differ && (stepped || matched == nullptr))) return "";
  if (matched != nullptr) {
    return "it holds the frame of step " + std::to_string(matched->step) + " (" + std::to_string(matched->count) +
           " grains, the same ids and positions) that another part holds already (of " +
           describe_steps(a.first, a.last) + " here, " + describe_steps(b.first, b.last) + " there)";
  }
  return "it holds frames of " + describe_steps(a.first, a.last) + " and another part of " +
         describe_steps(b.first, b.last) + " (both from step " + std::to_string(*common) + ", " +
         std::to_string(a.witnesses.front().count) + " grains, the same ids), and no " + (stepped ? "step" : "time") +
         " of both is witnessed to tell two runs apart: refused rather than counted twice (parts of two runs merge "
         "when they hold a frame of the same " +
         (stepped ? "step)" : "step and time)");
}

void PartRecord::merge(const PartRecord& other) {
  // A table's rows (kin-pairs's pairs read by kin-pdf) and the frames they were made of (kin-stats
  // --pairs-pdf) are frames witnessed in two ways that never match: refused, not counted twice.
  const auto kinds = [](const std::vector<Run>& runs) {
    bool grains = false, tables = false;
    for (const Run& r : runs) {
      for (const auto& w : r.witnesses) (w.ids != 0 ? grains : tables) = true;
    }
    return std::pair{grains, tables};
  };
  const auto [my_grains, my_tables] = kinds(runs_);
  const auto [their_grains, their_tables] = kinds(other.runs_);
  if ((my_grains && their_tables) || (my_tables && their_grains)) {
    throw Error(std::string("it holds ") + (their_tables ? "rows of a table" : "frames of grains") +
                " and another part " + (their_tables ? "frames of grains" : "rows of a table") +
                " (kin-pairs's pairs read by kin-pdf beside kin-stats --pairs-pdf of the frames, say): what they "
                "hold cannot be compared, and might count twice; make the parts the same way");
  }
  for (const Run& theirs : other.runs_) {
    for (const Run& mine : runs_) {
      const std::string why = overlap(theirs, mine);
      if (!why.empty()) throw Error(why);
    }
  }
  runs_.insert(runs_.end(), other.runs_.begin(), other.runs_.end());
}

std::string PartRecord::to_text() const {
  std::string out;
  for (const Run& r : runs_) {
    if (!out.empty()) out += " | ";
    out.append(std::to_string(r.first)).append(":").append(std::to_string(r.last));
    out.append(":").append(std::to_string(r.stride));
    if (r.stride == 0) out.append("*").append(std::to_string(r.repeats));
    for (const auto& w : r.witnesses) out.append(" ").append(witness_text(w));
  }
  return out;
}

namespace {

// Reads a record's text, failing with one message for any malformation.
class RecordText {
 public:
  explicit RecordText(const std::string& text) : text_(text) {}
  bool done() {
    skip_spaces();
    return at_ == text_.size();
  }
  bool take(char c) {
    skip_spaces();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail();
  }
  void expect(std::string_view word) {
    skip_spaces();
    if (text_.compare(at_, word.size(), word) != 0) fail();
    at_ += word.size();
  }
  std::string token(std::string_view stops) {
    skip_spaces();
    const std::size_t start = at_;
    while (at_ < text_.size() && stops.find(text_[at_]) == std::string_view::npos && text_[at_] != ' ') ++at_;
    if (at_ == start) fail();
    return text_.substr(start, at_ - start);
  }
  std::int64_t integer(std::string_view stops) {
    const auto v = parse_int(token(stops));
    if (!v) fail();
    return *v;
  }
  double real(std::string_view stops) {
    const std::string t = token(stops);
    if (t == "nan") return std::numeric_limits<double>::quiet_NaN();
    const auto v = parse_double(t);
    if (!v) fail();
    return *v;
  }
  [[noreturn]] void fail() const {
    throw Error("part record: cannot read it at '" + printable(text_.substr(at_, 40)) +
                "' (expected FIRST:LAST:STRIDE[*FRAMES] [STEP t=TIME n=COUNT ids=HEX r=V/V/...] ... | ...)");
  }

 private:
  void skip_spaces() {
    while (at_ < text_.size() && text_[at_] == ' ') ++at_;
  }
  const std::string& text_;
  std::size_t at_ = 0;
};

// A witness's text after its '['.
FrameWitness read_witness(RecordText& in) {
  FrameWitness w;
  w.step = in.integer("]");
  in.expect("t=");
  w.time = in.real("]");
  in.expect("n=");
  w.count = in.integer("]");
  in.expect("ids=");
  const std::string ids = in.token("]");
  const auto is_hex = [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); };
  if (w.count < 0 || ids.size() != 16 || !std::all_of(ids.begin(), ids.end(), is_hex)) in.fail();
  w.ids = std::strtoull(ids.c_str(), nullptr, 16);
  in.expect("r=");
  if (!in.take(']')) {
    do {
      w.values.push_back(in.real("/]"));
    } while (in.take('/'));
    in.expect(']');
  }
  return w;
}

}  // namespace

PartRecord PartRecord::from_text(const std::string& text) {
  PartRecord record;
  RecordText in(text);
  while (!in.done()) {
    if (!record.runs_.empty()) in.expect('|');
    Run r;
    r.first = in.integer(":");
    in.expect(':');
    r.last = in.integer(":");
    in.expect(':');
    r.stride = in.integer("[|*");
    if (r.stride == 0) {
      in.expect('*');
      r.repeats = in.integer("[|");
      if (r.last != r.first || r.repeats < 1 || r.repeats > kLongestRun) in.fail();
    } else {
      const Wide span = static_cast<Wide>(r.last) - r.first;
      if (span < 0 || r.stride < 1 || r.stride > kLongestStride || span % r.stride != 0 ||
          span / r.stride >= kLongestRun) {
        in.fail();
      }
    }
    while (in.take('[')) {
      FrameWitness w = read_witness(in);
      if (w.step < r.first || w.step > r.last || (r.stride > 0 && (w.step - r.first) % r.stride != 0)) in.fail();
      r.witnesses.push_back(std::move(w));
    }
    if (r.witnesses.empty() || r.witnesses.front().step != r.first) in.fail();
    record.runs_.push_back(std::move(r));
  }
  return record;
}

bool operator==(const PartRecord& a, const PartRecord& b) { return a.to_text() == b.to_text(); }

}  // namespace kin

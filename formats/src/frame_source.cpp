#include "kin/formats/frame_source.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <tuple>

#include "kin/error.hpp"
#include "kin/formats/output_check.hpp"
#include "kin/formats/series.hpp"
#include "kin/frame_check.hpp"
#include "kin/number_format.hpp"
#include "kin/partition.hpp"

namespace kin::formats {

FrameSource::FrameSource(FrameSourceOptions options) : options_(std::move(options)) {
  check_inputs_distinct(options_.paths);
  std::string said;
  paths_ = in_series_order(data_files_of(options_.paths, said));
  if (!said.empty() && options_.tell) options_.tell(false, said);
}

FrameSource::FrameSource(FrameSource&&) noexcept = default;
FrameSource& FrameSource::operator=(FrameSource&&) noexcept = default;
FrameSource::~FrameSource() = default;

bool FrameSource::in_shard(std::int64_t s) {
  const Shard& shard = options_.shard;
  if (shard.whole()) return true;
  if (!shard.blocks) return s % shard.n == shard.k - 1;
  if (block_end_ < 0) {
    // A first pass: how many frames the selection holds, then this part's run of them.
    const std::int64_t total = count_selected();
    std::tie(block_first_, block_end_) = block_range(total, shard.k - 1, shard.n);
  }
  return s >= block_first_ && s < block_end_;
}

// A frame of the selection another frame of the shard is measured against (or follows from).
bool FrameSource::in_context(std::int64_t s) {
  const Shard& shard = options_.shard;
  const ShardContext& c = options_.context;
  if (shard.whole() || (c.before == 0 && !c.from)) return false;
  in_shard(s);  // (a shard by blocks knows its frames after a first pass)
  if (c.from) return s >= *c.from && (!shard.blocks || s < block_end_);
  if (shard.blocks) return s >= block_first_ - c.before && s < block_first_;
  // The shard's next own frame after s, by stride.
  const std::int64_t next = s + 1 + (((shard.k - 1 - (s + 1)) % shard.n) + shard.n) % shard.n;
  return next - s <= c.before;
}

std::int64_t FrameSource::count_selected(const std::string& what_for) const {
  std::int64_t total = 0, index_all = 0;
  for (const auto& path : paths_) {
    if (path == "-") throw Error("stdin: " + what_for + " are counted first: give files, not stdin");
    auto r = open_reader(path);
    while (!options_.frames.past_end(index_all) && r->skip()) total += options_.frames.wanted(index_all++);
  }
  return total;
}

const std::string& FrameSource::identity() const {
  static const std::string none;
  return reader_ ? reader_->identity() : none;
}

// What the user should know of how the input was read, once each.
void FrameSource::tell_notes() {
  for (const auto* list : {&reader_->notes(), &reader_->warnings()}) {
    for (const auto& text : *list) {
      if (std::find(said_.begin(), said_.end(), text) != said_.end()) continue;
      // A box made up around the points is not the frame's when the user gave one.
      if (options_.boxes.gives_box() && text.find(kBoxAroundPointsNote) != std::string::npos) continue;
      if (options_.boxes.gives_periodicity() && text.find(kBoxExtentsOnlyNote) != std::string::npos) continue;
      said_.push_back(text);
      if (options_.tell) options_.tell(list == &reader_->warnings(), reader_->name() + ": " + text);
    }
  }
}

bool FrameSource::next(Frame& frame) {
  const FrameSelection& frames = options_.frames;
  while (!frames.past_end(index_)) {
    if (!reader_) {
      if (path_ == paths_.size()) break;
      reader_ = open_reader(paths_[path_]);
      reader_->select_columns(options_.columns);
      reader_->set_dimension(options_.dim);
      file_index_ = 0;
    }
    bool got = false;
    const bool selected = frames.wanted(index_);
    const bool own = selected && in_shard(selected_);
    if (!selected || (!own && !in_context(selected_))) {
      got = reader_->skip();
      selected_ += got && selected;
    } else {
      got = read_prepared(frame);
      if (got) {
        try {
          refuse_met_twice(frame);
        } catch (const Error& e) {
          throw Error(reader_->name() + ": frame " + std::to_string(file_index_) + ": " + e.what());
        }
        in_part_ = own;
        if (own) part_.add(frame);
        if (!boxed_.empty() && !said_box_ && options_.tell) options_.tell(false, "box: " + boxed_);
        said_box_ = said_box_ || !boxed_.empty();
        ++index_, ++file_index_, ++selected_;
        used_ += own;
        tell_notes();
        return true;
      }
    }
    if (got) {
      ++index_, ++file_index_;
      continue;
    }
    if (file_index_ == 0) throw Error(reader_->name() + ": no frames");
    reader_.reset();
    ++path_;
  }
  if (used_ == 0) {
    const std::string what =
        paths_.size() == 1 ? paths_[0] == "-" ? std::string("stdin") : paths_[0] : std::string("the inputs");
    const Shard& shard = options_.shard;
    if (!shard.whole()) {
      throw Error(what + ": shard " + std::to_string(shard.k) + "/" + std::to_string(shard.n) +
                  " holds no frames (the selection has " + std::to_string(selected_) + ")");
    }
    throw Error(what + ": no frames" + (frames.narrows() ? " selected" : ""));
  }
  return false;
}

// The reader's next frame as every frame is given: in the box the user gave, of the run's one
// dimension, its positions in the box.
bool FrameSource::read_prepared(Frame& frame) {
  bool got = false;
  try {
    got = reader_->next(frame);
  } catch (const std::bad_alloc&) {
    throw Error(reader_->name() + ": frame " + std::to_string(file_index_) + ": out of memory reading it");
  }
  if (!got) return false;
  if (reader_->stepless()) frame.step = index_;  // (numbered over all the inputs, as one stream)
  try {
    boxed_ = options_.boxes.apply(frame);
    dimension_.check(frame);
    // (A box the user gave must hold the file's positions: they are not wrapped into it.)
    if (reader_->format() != Format::Table) place_in_box(frame, options_.boxes.gives_own_box());
  } catch (const Error& e) {
    throw Error(reader_->name() + ": frame " + std::to_string(file_index_) + ": " + e.what());
  }
  return true;
}

// A frame the inputs hold twice (a glob naming dump*.txt beside dump*.vtp of the same steps, a
// file beside its copy in another format) would count twice.
void FrameSource::refuse_met_twice(const Frame& frame) {
  FrameWitness witness = FrameWitness::of(frame);
  const std::string here = reader_->name() + ": frame " + std::to_string(file_index_);
  // A frame without a step of its own is numbered by its place in the inputs: the same frame in
  // two of them has two numbers, and is looked for by its time (to single precision) and grains.
  const bool stepless = reader_->stepless();
  std::int64_t key = witness.step;
  if (stepless) {
    witness.step = 0;
    const auto time = std::bit_cast<std::uint32_t>(static_cast<float>(witness.time));
    key = static_cast<std::int64_t>(witness.ids ^ (std::uint64_t{time} << 24) ^
                                    static_cast<std::uint64_t>(witness.count));
  }
  auto& met = stepless ? met_without_steps_ : met_;
  const auto [first, last] = met.equal_range(key);
  for (auto it = first; it != last; ++it) {
    if (!it->second.witness.same_frame(witness)) continue;
    const std::string what = stepless ? "its frame of time " + format_number(frame.time) + " (no step)"
                                      : "its frame of step " + std::to_string(witness.step);
    const std::string why =
        what + " is " + it->second.where + "'s (the same grains and positions): the inputs hold it twice";
    if (!options_.pass_repeats) throw Error(why + ", and it would count twice");
    if (!said_repeat_ && options_.tell) options_.tell(true, here + ": " + why + "; passed on (a statistic refuses it)");
    said_repeat_ = true;
    return;
  }
  met.emplace(key, Met{std::move(witness), here});
}

std::string FrameSource::where() const {
  return (reader_ ? reader_->name() : std::string("the input")) + ": frame " + std::to_string(file_index_ - 1);
}

}  // namespace kin::formats

#pragma once
// FrameSource: "the frames of these paths", as every tool and a library user reads them. The
// paths are files, globs already expanded, or '-' (stdin); gzip and zstd by their magic; one
// numbered series (dump.200.txt, dump.1000.txt) in the order of its numbers; LIGGGHTS's
// *_boundingBox.* files beside their data read as those files' boxes, not frames; .pvd/.pvtp
// collections and MercuryDPM restarts beside their .data as their readers take them. A
// selection of frames (first:last:step over all the inputs as one stream) and a shard of it
// (the K-th of N parts) are read; the others are skipped unparsed. The frames returned are
// recorded by input identity and index (a statistic's part record).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "kin/formats/box_override.hpp"
#include "kin/formats/format.hpp"
#include "kin/frame_check.hpp"
#include "kin/part.hpp"

namespace kin::formats {

// --frames FIRST:LAST:STEP: frames FIRST, FIRST+STEP, ... before LAST, counted from 0 over the
// inputs as one stream.
struct FrameSelection {
  std::int64_t first = 0;
  std::optional<std::int64_t> last;
  std::int64_t step = 1;

  bool wanted(std::int64_t index) const {
    return index >= first && (!last || index < *last) && (index - first) % step == 0;
  }
  bool past_end(std::int64_t index) const { return last && index >= *last; }
  bool narrows() const { return first != 0 || last || step != 1; }
};

// --shard K/N: the K-th of N parts of the frames the selection holds (from 1): by stride
// (frames K-1, K-1+N, K-1+2N, ... of the selection; the default) or, blocks, the K-th of N
// runs of consecutive frames as equal as they can be (a first pass counts the frames; not for
// stdin). Every frame is in exactly one of the N parts.
struct Shard {
  std::int64_t k = 1, n = 1;
  bool blocks = false;
  bool whole() const { return n == 1; }
};

// Frames a part of a run needs besides its own (kin-strain's references): the `before` frames of
// the selection before each of the shard's own, or, from a fixed frame (`from`, of the selection),
// every one from it up to the shard's last. They are read and returned flagged (in_part() false),
// not recorded in the part: the part's record holds its own frames alone.
struct ShardContext {
  std::int64_t before = 0;
  std::optional<std::int64_t> from;
};

struct FrameSourceOptions {
  std::vector<std::string> paths{"-"};
  FrameSelection frames;
  Shard shard;
  // The columns to read, when few are needed (others are passed over unparsed; empty: all).
  // Positions are always there.
  std::vector<std::string> columns;
  int dim = 0;  // 2 or 3 when the user knows it, 0 from the input
  BoxOverride boxes;
  ShardContext context;
  // A frame the inputs hold twice is an error (a statistic would count it twice); for a filter
  // (kin-convert, kin-gradient), whose frames a statistic reads next and refuses then, it is
  // said once and passed on.
  bool pass_repeats = false;
  // Told, once each, what a user should know of how the input was read (a box made up, ids in
  // file order: warning false; positions in single precision: true). Unset: not told.
  std::function<void(bool warning, const std::string& text)> tell;
};

class FrameSource {
 public:
  // Throws kin::Error when two inputs are one file (by device and inode).
  explicit FrameSource(FrameSourceOptions options);
  FrameSource(FrameSource&&) noexcept;
  FrameSource& operator=(FrameSource&&) noexcept;
  ~FrameSource();

  // Reads the next selected frame of the shard into frame; false after the last one. Throws
  // kin::Error for an input without a single frame, and when nothing at all was selected.
  bool next(Frame& frame);
  // The last frame's index in the stream of all inputs (what the selection counts), and in the
  // selection (what the shard parts).
  std::int64_t index() const { return index_ - 1; }
  std::int64_t selected_index() const { return selected_ - 1; }
  // Whether the last frame is the part's own, or only context (FrameSourceOptions::context).
  bool in_part() const { return in_part_; }
  // "INPUT: frame K" of the last frame, to put before a message about it.
  std::string where() const;
  // The frames returned so far, by what they hold: a statistic's part. A frame the inputs hold
  // twice (the same step, grains and positions: a glob over two formats of one run) is an error.
  const PartRecord& part() const { return part_; }
  // The last frame's input identity and index in that input (for part records of one's own:
  // blocks of the frames).
  const std::string& identity() const;
  std::int64_t file_index() const { return file_index_ - 1; }
  // How many frames the selection holds over all the inputs: a first pass of skips (frames
  // passed over unparsed). Not for stdin: the error says what the count is for (`what_for`,
  // "blocks of frames" by default). The same for every shard.
  std::int64_t count_selected(const std::string& what_for = "blocks of frames") const;
  // The inputs in the order they are read (a numbered series in the order of its numbers,
  // box files left out).
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  bool in_shard(std::int64_t selected);
  bool in_context(std::int64_t selected);
  void tell_notes();
  bool read_prepared(Frame& frame);
  FrameSourceOptions options_;
  std::vector<std::string> paths_;
  std::vector<std::string> said_;  // the readers' notes told so far
  std::size_t path_ = 0;
  std::unique_ptr<Reader> reader_;
  std::int64_t index_ = 0;       // of the next frame, over all inputs
  std::int64_t file_index_ = 0;  // of the next frame in its file
  std::int64_t used_ = 0;
  std::int64_t selected_ = 0;                      // frames the selection held so far
  std::int64_t block_first_ = 0, block_end_ = -1;  // shard by blocks: this part's selected frames
  void refuse_met_twice(const Frame& frame);
  PartRecord part_;
  DimensionCheck dimension_;  // over all the inputs: a run holds one dimension
  struct Met {
    FrameWitness witness;
    std::string where;
  };
  std::unordered_multimap<std::int64_t, Met> met_;                // the frames read so far, by step
  std::unordered_multimap<std::int64_t, Met> met_without_steps_;  // by time and grains
  std::string boxed_;  // how the last frame's box was made, when the user gave one
  bool said_box_ = false, said_repeat_ = false;
  bool in_part_ = true;
};

}  // namespace kin::formats

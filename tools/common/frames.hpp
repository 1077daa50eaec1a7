#pragma once
// The frame loop shared by the tools: inputs (default "-"), --frames selection, an optional
// frame stream out (-o, default stdout as extended XYZ), and the physical options several
// tools take (--diameter, --gdot).
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/outputs.hpp"
#include "kin/formats/box_override.hpp"
#include "kin/formats/format.hpp"
#include "kin/part.hpp"

namespace kin::tools {

// --shard K/N: the K-th of N parts of the frames --frames selects (from 1): by stride (frames
// K-1, K-1+N, K-1+2N, ... of the selection; the default) or, --shard-by block, the K-th of N
// runs of consecutive frames as equal as they can be (a first pass over the inputs counts the
// frames; not for stdin). Every frame is in exactly one of the N parts.
struct Shard {
  std::int64_t k = 1, n = 1;
  bool blocks = false;
  bool whole() const { return n == 1; }
};

struct FrameInput {
  std::vector<std::string> paths{"-"};
  FrameSelection frames;
  Shard shard;
  // The columns a tool reads, when it reads few (others are passed over unparsed; empty: all).
  // Positions are always there; add "radius" when the diameter may come from it.
  std::vector<std::string> columns;
  int dim = 0;  // --dim: 2 or 3 when the user says, 0 from the input
  // --box, --box-from, --periodic: the box of frames whose files hold none or hold it wrong.
  std::string box, box_from, periodic;
};
void add_frame_input(CLI::App& app, FrameInput& input);
// --dim 2|3 (add_frame_input declares it; for tools with inputs of their own).
void add_dimension_option(CLI::App& app, int& dim);
// --box, --box-from, --periodic (add_frame_input declares them; for tools with inputs of their own).
void add_box_options(CLI::App& app, FrameInput& input);

// The selected frames of every input, in order, one at a time; inputs that are one numbered
// series (dump.200.txt, dump.1000.txt) in the order of their numbers. Prints usage instead of
// waiting on a terminal; an input without a single frame is an error; the readers' notes (a
// box made up, ids in file order) are said once each on stderr.
class FrameSource {
 public:
  FrameSource(const CLI::App& app, const FrameInput& input);
  // Reads the next selected frame into frame; false after the last one.
  bool next(Frame& frame);
  // The last frame's index in the stream of all inputs (what --frames counts).
  std::int64_t index() const { return index_ - 1; }
  // "INPUT: frame K" of the last frame, to put before a message about it.
  std::string where() const;
  // The frames returned so far, by input identity and index in their input: a statistic's part.
  const PartRecord& part() const { return part_; }

 private:
  const CLI::App& app_;
  const FrameInput& input_;
  std::vector<std::string> paths_;  // the inputs, a numbered series in the order of its numbers
  std::vector<std::string> said_;   // the readers' notes said so far
  std::size_t path_ = 0;
  std::unique_ptr<formats::Reader> reader_;
  bool in_shard(std::int64_t selected);  // whether the selection's frame `selected` is --shard's
  std::int64_t index_ = 0;               // of the next frame, over all inputs
  std::int64_t file_index_ = 0;          // of the next frame in its file
  std::int64_t used_ = 0;
  std::int64_t selected_ = 0;                      // frames --frames selected so far
  std::int64_t block_first_ = 0, block_end_ = -1;  // --shard-by block: this part's selected frames
  PartRecord part_;
  formats::BoxOverride boxes_;
  bool said_box_ = false;
};

// Calls fn for each frame of a FrameSource, with its index in its file. An error fn throws
// (kin::Error, or memory that cannot be had) is raised again after "INPUT: frame K: ".
// Returns the part of the inputs it read (for the statistics' tables: formats::write_part).
PartRecord for_each_frame(const CLI::App& app, const FrameInput& input,
                          const std::function<void(Frame&, std::int64_t)>& fn);
bool index_selection(const FrameSelection& s);  // whether --frames narrows anything

// A filter tool: read frames, let fn add columns, write them on (extended XYZ to stdout by
// default, or -o FILE in the format its extension says), in input order.
// When the first frame has fewer than a few hundred thousand grains, frames go several at a
// time, fn and the layout of the text of each on one thread: inside one small frame, threads
// spend much of their time waiting on each other. So fn runs on several frames at once: what
// it keeps from frame to frame must be per thread (filter_thread() indexes it), atomic or
// behind a lock, and what it says once must be said once under that. When the first frame is
// bigger, frames go one at a time, with every thread inside fn and the writer. The output is
// the same either way.
struct FrameOutput {
  std::string path = "-";
};
void add_frame_output(CLI::App& app, FrameOutput& output);
PartRecord filter_frames(const CLI::App& app, const FrameInput& input, const FrameOutput& output,
                         const std::function<void(Frame&)>& fn);
int filter_threads();  // the most threads that run fn at once
int filter_thread();   // which of them runs this call, from 0

// --gdot VALUE|auto: the shear rate, else the frame's Lees-Edwards shear rate. Sets the box's
// shear rate to the one used and says once on stderr where it came from. Throws when none is
// known and the box is tilted or required is set.
struct ShearRateOption {
  std::string value;  // "", a number, or "auto"
  std::atomic<bool> said = false;
};
void add_shear_rate_option(CLI::App& app, ShearRateOption& option);
double resolve_shear_rate(Frame& frame, ShearRateOption& option, bool required);

// --diameter D: the mean grain diameter when the frame has no radius column nor
// mean_diameter metadata. Returns the one to use; throws naming the options when unknown.
double resolve_diameter(const Frame& frame, std::optional<double> option);

// --diameter D, for the tools that measure lengths in d (resolve_diameter gives the one to use).
void add_diameter_option(CLI::App& app, std::optional<double>& diameter);

// --cutoff and --diameter of the tools that look at neighbours: the cutoff, else 2 d.
struct NeighbourOptions {
  std::optional<double> cutoff;
  std::optional<double> diameter;
};
void add_neighbour_options(CLI::App& app, NeighbourOptions& options);
double resolve_cutoff(const Frame& frame, const NeighbourOptions& options);
// What resolve_cutoff and resolve_diameter chose and from where, for -v: "cutoff 2 (2 d), d = 1
// (the mean of the radius column)".
std::string describe_cutoff(const Frame& frame, const NeighbourOptions& options);

// Throws "no column 'NAME'" unless the frame has the column (the frame loops say where).
void require_column(const Frame& frame, const std::string& name, const FrameInput& input);

// A column's values as reals, whether it is a real or an integer column (flags, counts).
std::vector<double> column_values(const Frame& frame, const std::string& name);

}  // namespace kin::tools

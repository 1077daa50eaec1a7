#pragma once
// The options by which a tool is told its frames: the inputs (default "-"), --frames, --shard,
// --dim, --box, --box-from, --periodic, --h5md-time-limit; and where frames go (-o).
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "kin/formats/frame_source.hpp"

namespace kin::tools {

using formats::Shard;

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
  // The frames a shard's own frames are measured against (kin-strain's references), read too.
  formats::ShardContext context;
  bool pass_repeats = false;  // a filter's: FrameSourceOptions::pass_repeats
};
void add_frame_input(CLI::App& app, FrameInput& input);
// --dim 2|3 (add_frame_input declares it; for tools with inputs of their own).
void add_dimension_option(CLI::App& app, int& dim);
// --box, --box-from, --periodic (add_frame_input declares them; for tools with inputs of their own).
void add_box_options(CLI::App& app, FrameInput& input);
// --h5md-time-limit SECONDS: how long kin's H5MD reader process may take to open a file or read a
// frame (add_frame_input declares it; for tools with inputs of their own).
void add_time_limit_option(CLI::App& app);

// -o FILE: where a filter's frames go (default stdout, extended XYZ; else the format the
// extension names).
struct FrameOutput {
  std::string path = "-";
  std::string to;  // --to FORMAT: "" means extended XYZ on stdout, else the file's extension
};
void add_frame_output(CLI::App& app, FrameOutput& output);

}  // namespace kin::tools

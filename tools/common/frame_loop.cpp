#include "common/frame_loop.hpp"

#include <iostream>

#include "common/outputs.hpp"
#include "kin/error.hpp"
#include "kin/formats/series.hpp"

namespace kin::tools {

FrameSource open_frames(const CLI::App& app, const FrameInput& input) {
  check_outputs(input.paths);
  for (const auto& path : input.paths) {
    if (stdin_is_terminal_input(path)) {
      std::cerr << app.help();
      throw UsageShown();
    }
  }
  formats::FrameSourceOptions options{.paths = input.paths,
                                      .frames = input.frames,
                                      .shard = input.shard,
                                      .columns = input.columns,
                                      .dim = input.dim,
                                      .boxes = {},
                                      .context = input.context,
                                      .pass_repeats = input.pass_repeats,
                                      .tell = [](bool warning, const std::string& text) {
                                        if (warning) {
                                          warn(text);
                                        } else {
                                          info(text);
                                        }
                                      }};
  // (Tools with inputs of their own, kin-convert among them, may not declare these options.)
  const auto given = [&app](const char* name) {
    const CLI::Option* o = app.get_option_no_throw(name);
    return o != nullptr && o->count() > 0;
  };
  if (given("--box") && given("--box-from")) throw CLI::ValidationError("--box", "give --box or --box-from, not both");
  if (given("--box")) options.boxes.set_box(formats::parse_box(input.box));
  if (given("--periodic")) options.boxes.set_periodic(formats::parse_periodic_axes(input.periodic));
  if (given("--box-from")) options.boxes.read_boxes_from(formats::expand_glob(input.box_from));
  return FrameSource(std::move(options));
}

PartRecord for_each_frame(const CLI::App& app, const FrameInput& input,
                          const std::function<void(Frame&, std::int64_t)>& fn) {
  FrameSource source = open_frames(app, input);
  Frame frame;
  while (source.next(frame)) in_context_of(source.where(), [&] { fn(frame, source.index()); });
  return source.part();
}

}  // namespace kin::tools

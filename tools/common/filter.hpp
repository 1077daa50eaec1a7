#pragma once
#include <functional>

#include "common/frame_loop.hpp"
#include "common/input_options.hpp"

namespace kin::tools {

// A filter tool: read frames, let fn add columns, write them on (extended XYZ to stdout by
// default, or -o FILE in the format its extension says), in input order.
// When the first frame has fewer than a few hundred thousand grains, frames go several at a
// time, fn and the layout of the text of each on one thread: inside one small frame, threads
// spend much of their time waiting on each other. So fn runs on several frames at once: what
// it keeps from frame to frame must be per thread (filter_thread() indexes it), atomic or
// behind a lock, and what it says once must be said once under that. When the first frame is
// bigger, frames go one at a time, with every thread inside fn and the writer. The output is
// the same either way.
PartRecord filter_frames(const CLI::App& app, const FrameInput& input, const FrameOutput& output,
                         const std::function<void(Frame&)>& fn);
// A filter whose frames depend on the ones before (kin-strain): fn sees the frames one at a
// time, in input order, with every thread inside it, and the source they come from (whether a
// frame is the part's own or context, its index in the selection), and says whether the frame
// is written (false: it is left out). An input that leaves no frame written is an error:
// why_none (given the source, read to its end) says why; "" says it is not (a shard whose frames
// all come before their reference: nothing is written, no file made).
PartRecord filter_frames_in_order(const CLI::App& app, const FrameInput& input, const FrameOutput& output,
                                  const std::function<bool(Frame&, const FrameSource&)>& fn,
                                  const std::function<std::string(const FrameSource&)>& why_none);
int filter_threads();  // the most threads that run fn at once
int filter_thread();   // which of them runs this call, from 0

}  // namespace kin::tools

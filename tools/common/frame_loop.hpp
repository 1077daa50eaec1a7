#pragma once
// The frame loop of the statistics tools: the frames a FrameInput names, one at a time, with
// errors said after the frame they are about.
#include <cstdint>
#include <functional>
#include <new>
#include <string>

#include "common/input_options.hpp"
#include "kin/error.hpp"
#include "kin/formats/frame_source.hpp"
#include "kin/part.hpp"

namespace kin::tools {

using formats::FrameSource;

// The frames of a tool's inputs (formats::FrameSource), the readers' notes said on stderr once
// each. Prints usage instead of waiting on a terminal for stdin; refuses an output that is an
// input.
FrameSource open_frames(const CLI::App& app, const FrameInput& input);

// Calls fn for each frame, with its index in its file. An error fn throws (kin::Error, or
// memory that cannot be had) is raised again after "INPUT: frame K: ". Returns the part of the
// inputs it read (for the statistics' tables).
PartRecord for_each_frame(const CLI::App& app, const FrameInput& input,
                          const std::function<void(Frame&, std::int64_t)>& fn);

// Runs fn; its errors come out after `where` (the frame they are about).
template <class Fn>
void in_context_of(const std::string& where, Fn&& fn) {
  try {
    fn();
  } catch (const UsageError& e) {
    throw UsageError(where + ": " + e.what());
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  } catch (const std::bad_alloc&) {
    throw Error(where + ": out of memory");
  }
}

}  // namespace kin::tools

#include "common/filter.hpp"

#include <omp.h>

#include <exception>

#include "kin/error.hpp"

namespace kin::tools {

namespace {

// When the first frame has fewer grains, frames go several at a time, one per thread (filter_frames).
constexpr std::size_t kSmallFrame = 200000;

// One small frame on its way through a filter: fn and the layout of its text run as a task,
// the writing in input order on the thread that reads.
struct FrameSlot {
  Frame frame;
  std::string where;  // the frame's input and index, for messages
  std::string text;
  bool encoded = false;
  std::exception_ptr error;
};

// The thread that reads hands each frame to a task (fn, then the writer's layout) and reads
// on; with `slots` frames out, it waits for the oldest (running tasks itself meanwhile) and
// writes it. So frames are written in order, and an error in a frame is raised after the
// frames before it are written, as one frame at a time would.
void pipeline_frames(FrameSource& source, Frame& first, formats::Writer& writer, const std::function<void(Frame&)>& fn,
                     std::size_t slots) {
  std::vector<FrameSlot> slot(slots);
  std::vector<char> done(slots);  // what a slot's task and the wait for it depend on
  std::exception_ptr failure;
  std::int64_t taken = 0, written = 0;
  // Waits for the oldest frame out, and writes it unless it or an earlier one failed.
  auto write_oldest = [&] {
    const auto k = static_cast<std::size_t>(written % static_cast<std::int64_t>(slots));
    [[maybe_unused]] char* token = &done[k];  // GCC 12 does not count a use in a depend clause
#pragma omp taskwait depend(inout : token[0])
    FrameSlot& s = slot[k];
    ++written;
    if (failure) return;
    if (s.error) {
      failure = s.error;
      return;
    }
    try {
      if (s.encoded) {
        writer.put(s.text);
      } else {
        writer.write(s.frame);  // a format that lays out nothing apart (H5MD)
      }
    } catch (...) {
      failure = std::current_exception();
    }
  };
#pragma omp parallel
#pragma omp single
  {
    Frame* incoming = &first;
    Frame recycled;
    try {
      for (;;) {
        if (taken - written == static_cast<std::int64_t>(slots)) write_oldest();
        if (failure) break;
        const auto k = static_cast<std::size_t>(taken % static_cast<std::int64_t>(slots));
        FrameSlot* s = &slot[k];
        std::swap(s->frame, *incoming);  // the reader refills the slot's old frame next
        s->where = source.where();
        s->error = nullptr;
        [[maybe_unused]] char* token = &done[k];
        const std::int64_t index = taken++;
#pragma omp task firstprivate(s, index, token) shared(writer, fn) depend(out : token[0])
        {
          try {
            in_context_of(s->where, [&] { fn(s->frame); });
            // Laid out in a string of this task's own: the slots sit side by side, and
            // appending to two in one cache line from two threads would serialise the appends.
            std::string text = std::move(s->text);
            s->encoded = writer.encode(s->frame, index, text);
            s->text = std::move(text);
          } catch (...) {
            s->error = std::current_exception();
          }
        }
        incoming = &recycled;
        if (!source.next(recycled)) break;
      }
    } catch (...) {
      // The reader's error: the frames before it go first (or their own error, which comes first).
      const auto read_error = std::current_exception();
      while (written < taken) write_oldest();
      if (!failure) failure = read_error;
    }
    while (written < taken) write_oldest();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

int filter_threads() { return omp_get_max_threads(); }

int filter_thread() { return omp_get_thread_num(); }

namespace {

formats::Format output_format(const FrameOutput& output) {
  if (!output.to.empty()) return *formats::parse_format(output.to);
  if (output.path == "-") return formats::Format::ExtXyz;
  const auto format = formats::format_from_extension(output.path);
  if (!format)
    throw CLI::ValidationError("--output", "cannot tell the format of '" + output.path + "' from its extension");
  return *format;
}

}  // namespace

PartRecord filter_frames_in_order(const CLI::App& app, const FrameInput& input, const FrameOutput& output,
                                  const std::function<bool(Frame&, const FrameSource&)>& fn,
                                  const std::function<std::string(const FrameSource&)>& why_none) {
  const formats::Format format = output_format(output);
  FrameSource source = open_frames(app, input);
  Frame frame;
  std::unique_ptr<formats::Writer> writer;
  while (source.next(frame)) {
    bool keep = false;
    in_context_of(source.where(), [&] { keep = fn(frame, source); });
    if (!keep) continue;
    if (!writer) writer = formats::open_writer(output.path, format);  // nothing written, no file
    writer->write(frame);
  }
  if (!writer) {
    const std::string why = why_none(source);
    if (!why.empty()) throw Error(why);
    return source.part();
  }
  writer->close();
  return source.part();
}

PartRecord filter_frames(const CLI::App& app, const FrameInput& input, const FrameOutput& output,
                         const std::function<void(Frame&)>& fn) {
  const std::optional<formats::Format> format = output_format(output);
  FrameInput filtered = input;
  filtered.pass_repeats = true;
  FrameSource source = open_frames(app, filtered);
  Frame frame;
  if (!source.next(frame)) return source.part();
  auto writer = formats::open_writer(output.path, *format);
  const int threads = filter_threads();
  if (threads > 1 && frame.size() < kSmallFrame) {
    // Two frames a thread in flight: each holds its frame and its text (4 MB at 10^4 grains),
    // first touched as it is filled; four a thread ran no faster and faulted in a third more
    // pages (kin-gradient, 10^4 grains x 20 frames: 0.171 -> 0.157 s with two).
    pipeline_frames(source, frame, *writer, fn, 2 * static_cast<std::size_t>(threads));
  } else {
    do {
      in_context_of(source.where(), [&] { fn(frame); });
      writer->write(frame);
    } while (source.next(frame));
  }
  writer->close();
  return source.part();
}

}  // namespace kin::tools

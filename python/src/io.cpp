// kin.read and kin.write: the frames of any input kin reads, through the tools' own frame source
// (globs, numbered series, .pvd collections, box files beside VTK files, --box, --box-from,
// --periodic, --frames, --shard), and any format kin writes.
#include <future>
#include <memory>
#include <mutex>

#include "bindings.hpp"
#include "kin/error.hpp"
#include "kin/formats/format.hpp"
#include "kin/formats/frame_source.hpp"
#include "kin/formats/series.hpp"
#include "kin/number_format.hpp"

namespace kin::python {

namespace {

// The frames of a read, one at a time. The next frame is read on a thread of its own while
// Python works on this one (reading is a third of kin.read + kin.gradient + kin.Pdf on 10^4
// grains: bench/README.md, "Python"); so two frames are held at a time, never copied. What the
// readers tell (a box made up, ids in file order) is kept in notes, and warnings are raised as
// Python warnings (kin.KinWarning): nothing is printed.
class FrameReader {
 public:
  FrameReader(formats::FrameSourceOptions options, std::string inputs, bool prefetch)
      : inputs_(std::move(inputs)), prefetch_(prefetch) {
    options.tell = [this](bool warning, const std::string& text) {
      const std::lock_guard lock(told_mutex_);
      (warning ? pending_warnings_ : pending_notes_).push_back(text);
    };
    source_ = std::make_unique<formats::FrameSource>(std::move(options));
  }
  FrameReader(const FrameReader&) = delete;
  FrameReader& operator=(const FrameReader&) = delete;
  ~FrameReader() {
    if (ahead_.valid()) ahead_.wait();  // (the thread touches no Python object: no GIL needed)
  }

  PyFrame next() {
    if (done_) throw py::stop_iteration();
    Read read = without_gil([&] {
      Read r = ahead_.valid() ? ahead_.get() : read_one();
      if (r.got && prefetch_) ahead_ = std::async(std::launch::async, [this] { return read_one(); });
      return r;
    });
    tell();
    if (!read.got) {
      done_ = true;
      throw py::stop_iteration();
    }
    read.frame.inputs = inputs_;
    return std::move(read.frame);
  }

  const std::vector<std::string>& notes() {
    tell();
    return notes_;
  }
  // (After the frame being read ahead: until it is read, the source is the reading thread's.)
  std::int64_t count() {
    return without_gil([&] {
      wait_for_ahead();
      return source_->count_selected();
    });
  }
  const std::vector<std::string>& paths() {
    without_gil([&] { wait_for_ahead(); });
    return source_->paths();
  }

 private:
  struct Read {
    bool got = false;
    PyFrame frame;
  };
  void wait_for_ahead() {
    if (ahead_.valid()) ahead_.wait();
  }
  // On the reading thread: the next frame and where it came from (the source moves on after).
  Read read_one() {
    Read r;
    r.got = source_->next(r.frame.frame);
    if (r.got) {
      r.frame.identity = source_->identity();
      r.frame.index = source_->file_index();
      r.frame.where = source_->where();
    }
    return r;
  }
  void tell() {
    std::vector<std::string> warnings;
    {
      const std::lock_guard lock(told_mutex_);
      for (auto& note : pending_notes_) notes_.push_back(std::move(note));
      pending_notes_.clear();
      warnings.swap(pending_warnings_);
    }
    if (warnings.empty()) return;
    const auto category = py::module_::import("kin").attr("KinWarning");
    for (const auto& text : warnings) {
      notes_.push_back(text);
      if (PyErr_WarnEx(category.ptr(), text.c_str(), 2) != 0) throw py::error_already_set();
    }
  }
  std::unique_ptr<formats::FrameSource> source_;
  std::string inputs_;
  bool prefetch_ = true, done_ = false;
  std::future<Read> ahead_;
  std::mutex told_mutex_;
  std::vector<std::string> notes_, pending_notes_, pending_warnings_;
};

formats::FrameSourceOptions source_options(const std::vector<std::string>& patterns, std::int64_t first,
                                           std::optional<std::int64_t> last, std::int64_t step, std::int64_t shard_k,
                                           std::int64_t shard_n, bool shard_blocks, int dim,
                                           const std::vector<std::string>& columns, std::optional<Box> box,
                                           const std::string& box_text, const std::string& box_from,
                                           const std::string& periodic) {
  formats::FrameSourceOptions o;
  o.paths.clear();
  for (const auto& pattern : patterns) {
    for (auto& path : formats::expand_glob(pattern)) o.paths.push_back(std::move(path));
  }
  if (step < 1) throw UsageError("frames: the step must be positive");
  if (first < 0 || (last && *last < 0)) throw UsageError("frames: count from 0 (negative indices are not taken)");
  o.frames = {.first = first, .last = last, .step = step};
  if (shard_n < 1 || shard_k < 1 || shard_k > shard_n) throw UsageError("shard: expected (K, N) with 1 <= K <= N");
  o.shard = {.k = shard_k, .n = shard_n, .blocks = shard_blocks};
  o.dim = dim;
  if (dim != 0 && dim != 2 && dim != 3) throw UsageError("dim must be 2 or 3");
  o.columns = columns;
  if (box && !box_text.empty()) throw UsageError("give box as a kin.Box or as text, not both");
  if ((box || !box_text.empty()) && !box_from.empty()) throw UsageError("give box or box_from, not both");
  if (box) o.boxes.set_box(*box);
  if (!box_text.empty()) o.boxes.set_box(formats::parse_box(box_text));
  if (!periodic.empty()) o.boxes.set_periodic(formats::parse_periodic_axes(periodic));
  if (!box_from.empty()) o.boxes.read_boxes_from(formats::expand_glob(box_from));
  return o;
}

formats::Format format_for(const std::string& path, const std::string& format) {
  if (!format.empty()) {
    const auto f = formats::parse_format(format);
    if (!f) throw UsageError("no format '" + format + "': kin writes " + join(formats::writable_format_names(), ','));
    return *f;
  }
  if (const auto f = formats::format_from_extension(path)) return *f;
  throw UsageError(
      path + ": cannot tell the format from its extension: give format=" + join(formats::writable_format_names(), '|'));
}

}  // namespace

void bind_io(py::module_& m) {
  py::class_<FrameReader, std::unique_ptr<FrameReader>>(m, "FrameReader",
                                                        "The frames of kin.read, one at a time (an iterator).")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &FrameReader::next)
      .def_property_readonly("notes", &FrameReader::notes,
                             "What the readers told of how the input was read (a tool says it on stderr)")
      .def_property_readonly("paths", &FrameReader::paths, "The inputs in the order they are read")
      .def("count", &FrameReader::count, "How many frames the selection holds (a first pass of skips)");

  m.def(
      "_read", [](const std::vector<std::string>& patterns, std::int64_t first, std::optional<std::int64_t> last,
                  std::int64_t step, std::int64_t shard_k, std::int64_t shard_n, bool shard_blocks, int dim,
                  const std::vector<std::string>& columns, std::optional<Box> box, const std::string& box_text,
                  const std::string& box_from, const std::string& periodic, const std::string& inputs, bool prefetch) {
        return std::make_unique<FrameReader>(source_options(patterns, first, last, step, shard_k, shard_n, shard_blocks,
                                                            dim, columns, box, box_text, box_from, periodic),
                                             inputs, prefetch);
      });

  m.def(
      "_write",
      [](const std::string& path, py::iterable frames, const std::string& format) {
        auto writer = formats::open_writer(path, format_for(path, format));
        std::int64_t written = 0;
        for (const auto item : frames) {
          const auto& f = item.cast<const PyFrame&>();
          without_gil([&] { writer->write(f.frame); });
          ++written;
        }
        if (written == 0) throw UsageError(path + ": no frames to write");
        without_gil([&] { writer->close(); });
        return written;
      },
      py::arg("path"), py::arg("frames"), py::arg("format") = "");
  m.def("writable_formats", [] { return formats::writable_format_names(); });
}

}  // namespace kin::python

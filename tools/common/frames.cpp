#include "common/frames.hpp"

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <iostream>
#include <variant>

#include "kin/affine.hpp"
#include "kin/error.hpp"
#include "kin/formats/output_check.hpp"
#include "kin/formats/series.hpp"
#include "kin/grains.hpp"
#include "kin/number_format.hpp"

namespace kin::tools {

void add_frame_input(CLI::App& app, FrameInput& input) {
  app.add_option("inputs", input.paths, "Input trajectories or tables ('-', the default, for stdin)");
  add_frames_option(app, input.frames);
  app.add_option_function<std::string>(
         "--shard",
         [&input](const std::string& text) {
           const auto slash = text.find('/');
           const auto k = parse_int(text.substr(0, slash));
           const auto n = slash == std::string::npos ? std::nullopt : parse_int(text.substr(slash + 1));
           if (!k || !n || *n < 1 || *k < 1 || *k > *n) {
             throw CLI::ValidationError("--shard", "expected K/N with 1 <= K <= N, got '" + text + "'");
           }
           input.shard.k = *k;
           input.shard.n = *n;
         },
         "K/N: read the K-th of N parts of the frames (after --frames), for runs split over jobs whose "
         "tables kin-merge adds up: by stride (frames K-1, K-1+N, ... of the selection) or --shard-by block")
      ->type_name("K/N");
  app.add_option_function<std::string>(
         "--shard-by", [&input](const std::string& how) { input.shard.blocks = how == "block"; },
         "How --shard parts the frames: stride (every N-th) or block (runs of consecutive frames; a first "
         "pass counts them)")
      ->check(CLI::IsMember({"stride", "block"}))
      ->type_name("stride|block");
  add_dimension_option(app, input.dim);
  add_box_options(app, input);
}

void add_box_options(CLI::App& app, FrameInput& input) {
  app.add_option("--box", input.box,
                 "One box for every frame, for files that hold none (YADE's VTK) or the wrong one: "
                 "XLO:XHI,YLO:YHI[,ZLO:ZHI][,xy=T,xz=T,yz=T] or LX,LY[,LZ] (lo at 0); periodic unless --periodic "
                 "says otherwise")
      ->type_name("BOX");
  app.add_option("--box-from", input.box_from,
                 "The boxes of another file or series of the same run (a LAMMPS/LIGGGHTS text dump, quoted if a "
                 "glob: 'post/dump*.txt'), matched by step, periodicity included")
      ->type_name("FILE");
  app.add_option("--periodic", input.periodic,
                 "The periodic axes of whatever box the frames have, e.g. x,y (VTK box files hold extents only), "
                 "or none")
      ->type_name("AXES");
}

void add_dimension_option(CLI::App& app, int& dim) {
  app.add_option("--dim", dim,
                 "The frames' dimension, 2 or 3, when the input does not say it: a LAMMPS dump is 2D when its first "
                 "frame has no z or every z and vz is 0; --dim 3 keeps a 3D run whose first frame lies in a plane")
      ->check(CLI::IsMember({2, 3}));
}

FrameSource::FrameSource(const CLI::App& app, const FrameInput& input) : app_(app), input_(input) {
  check_outputs(input.paths);
  formats::check_inputs_distinct(input.paths);
  // (Tools with inputs of their own, kin-convert among them, may not declare these options.)
  const auto given = [&app](const char* name) {
    const CLI::Option* o = app.get_option_no_throw(name);
    return o != nullptr && o->count() > 0;
  };
  if (given("--box") && given("--box-from")) throw CLI::ValidationError("--box", "give --box or --box-from, not both");
  if (given("--box")) boxes_.set_box(formats::parse_box(input.box));
  if (given("--periodic")) boxes_.set_periodic(formats::parse_periodic_axes(input.periodic));
  if (given("--box-from")) boxes_.read_boxes_from(formats::expand_glob(input.box_from));
  std::size_t dropped = 0;
  paths_ = formats::in_series_order(formats::without_box_files(input.paths, dropped));
  if (dropped > 0) {
    info(std::to_string(dropped) +
         " of the inputs (*_boundingBox.*) are the boxes of the VTK files beside them, not "
         "frames: read as their boxes");
  }
}

bool FrameSource::in_shard(std::int64_t s) {
  const Shard& shard = input_.shard;
  if (shard.whole()) return true;
  if (!shard.blocks) return s % shard.n == shard.k - 1;
  if (block_end_ < 0) {
    // A first pass: how many frames the selection holds, then this part's run of them.
    std::int64_t total = 0, index_all = 0;
    for (const auto& path : paths_) {
      if (path == "-") throw Error("--shard-by block counts the frames first: give files, not stdin");
      auto r = formats::open_reader(path);
      while (!input_.frames.past_end(index_all) && r->skip()) total += input_.frames.wanted(index_all++);
    }
    block_first_ = total * (shard.k - 1) / shard.n;
    block_end_ = total * shard.k / shard.n;
  }
  return s >= block_first_ && s < block_end_;
}

bool FrameSource::next(Frame& frame) {
  // --frames counts the frames of all the inputs as one stream.
  while (!input_.frames.past_end(index_)) {
    if (!reader_) {
      if (path_ == paths_.size()) break;
      const std::string& path = paths_[path_];
      if (stdin_is_terminal_input(path)) {
        std::cerr << app_.help();
        throw UsageShown();
      }
      reader_ = formats::open_reader(path);
      reader_->select_columns(input_.columns);
      reader_->set_dimension(input_.dim);
      file_index_ = 0;
    }
    bool got = false;
    const bool selected = input_.frames.wanted(index_);
    if (!selected || !in_shard(selected_)) {
      got = reader_->skip();
      selected_ += got && selected;
    } else {
      try {
        got = reader_->next(frame);
      } catch (const std::bad_alloc&) {
        throw Error(reader_->name() + ": frame " + std::to_string(file_index_) + ": out of memory reading it");
      }
      if (got) {
        part_.add(reader_->identity(), file_index_);
        std::string boxed;
        try {
          boxed = boxes_.apply(frame);
        } catch (const Error& e) {
          throw Error(reader_->name() + ": frame " + std::to_string(file_index_) + ": " + e.what());
        }
        if (!boxed.empty() && !said_box_) {
          info("box: " + boxed);
          said_box_ = true;
        }
        ++index_, ++file_index_, ++used_, ++selected_;
        // What the user should know of how the input was read, once each.
        for (const auto* list : {&reader_->notes(), &reader_->warnings()}) {
          for (const auto& text : *list) {
            if (std::find(said_.begin(), said_.end(), text) != said_.end()) continue;
            // A box made up around the points is not the frame's when --box or --box-from gave one.
            if (boxes_.gives_box() && text.find(formats::kBoxAroundPointsNote) != std::string::npos) continue;
            said_.push_back(text);
            if (list == &reader_->warnings()) {
              warn(reader_->name() + ": " + text);
            } else {
              info(reader_->name() + ": " + text);
            }
          }
        }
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
    if (!input_.shard.whole()) {
      throw Error(what + ": shard " + std::to_string(input_.shard.k) + "/" + std::to_string(input_.shard.n) +
                  " holds no frames (the selection has " + std::to_string(selected_) + ")");
    }
    throw Error(what + ": no frames" + (index_selection(input_.frames) ? " selected" : ""));
  }
  return false;
}

std::string FrameSource::where() const {
  return (reader_ ? reader_->name() : std::string("the input")) + ": frame " + std::to_string(file_index_ - 1);
}

namespace {

// Runs fn on a frame; its errors come out after where the frame came from.
template <class Fn>
void in_context(const std::string& where, Fn&& fn) {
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

}  // namespace

PartRecord for_each_frame(const CLI::App& app, const FrameInput& input,
                          const std::function<void(Frame&, std::int64_t)>& fn) {
  FrameSource source(app, input);
  Frame frame;
  while (source.next(frame)) in_context(source.where(), [&] { fn(frame, source.index()); });
  return source.part();
}

bool index_selection(const FrameSelection& s) { return s.first != 0 || s.last || s.step != 1; }

void add_frame_output(CLI::App& app, FrameOutput& output) {
  app.add_option("-o,--output", output.path,
                 "Where the frames go: '-' (stdout, extended XYZ, the default) or a file whose extension "
                 "names the format");
  declare_output(app, "-o", output.path);
}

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
            in_context(s->where, [&] { fn(s->frame); });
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

PartRecord filter_frames(const CLI::App& app, const FrameInput& input, const FrameOutput& output,
                         const std::function<void(Frame&)>& fn) {
  std::optional<formats::Format> format = formats::Format::ExtXyz;
  if (output.path != "-") {
    format = formats::format_from_extension(output.path);
    if (!format)
      throw CLI::ValidationError("--output", "cannot tell the format of '" + output.path + "' from its extension");
  }
  FrameSource source(app, input);
  Frame frame;
  if (!source.next(frame)) return source.part();
  auto writer = formats::open_writer(output.path, *format);
  const int threads = filter_threads();
  if (threads > 1 && frame.size() < kSmallFrame) {
    pipeline_frames(source, frame, *writer, fn, 4 * static_cast<std::size_t>(threads));
  } else {
    do {
      in_context(source.where(), [&] { fn(frame); });
      writer->write(frame);
    } while (source.next(frame));
  }
  writer->close();
  return source.part();
}

void add_shear_rate_option(CLI::App& app, ShearRateOption& option) {
  app.add_option("--gdot", option.value,
                 "Shear rate: a number, or 'auto' for a least-squares fit of vx against y in each frame; "
                 "default: the frame's Lees-Edwards shear rate (shear_rate in extended XYZ and H5MD)")
      ->type_name("RATE|auto");
}

double resolve_shear_rate(Frame& frame, ShearRateOption& option, bool required) {
  double rate = 0.0;
  std::string source;
  if (option.value == "auto") {
    rate = fit_shear_rate(frame);
    source = "fitted to vx(y) in each frame (--gdot auto)";
  } else if (!option.value.empty()) {
    const auto v = parse_double(option.value);
    if (!v || !std::isfinite(*v)) {
      throw CLI::ValidationError("--gdot", "'" + option.value + "' is neither a finite number nor 'auto'");
    }
    rate = *v;
    source = "--gdot " + option.value;
  } else if (frame.box.sheared) {
    rate = frame.box.shear_rate;
    source = "the frame's shear_rate (" + format_number(rate) + ")";
  } else if (required || frame.box.xy != 0.0) {
    throw Error(std::string(frame.box.xy != 0.0 ? "the box is tilted (sheared?) but " : "") +
                "the frames carry no shear rate: give --gdot RATE or --gdot auto (--gdot 0 for a static cell)");
  } else {
    source = "none (no Lees-Edwards shear in the frames)";
  }
  if (!option.value.empty() || frame.box.sheared) frame.box.set_shear(rate);
  frame.box.require_xy_shear();
  // A box not periodic along y (a VTK file without its box) has no Lees-Edwards images.
  if (rate != 0.0 && !frame.box.periodic[1]) {
    source += "; the box is not periodic along y: no Lees-Edwards images, only the affine flow uses it";
  }
  if (!option.said.exchange(true)) info("shear rate: " + source);
  return rate;
}

void add_diameter_option(CLI::App& app, std::optional<double>& diameter) {
  app.add_option("--diameter", diameter, "Mean grain diameter d (default: from the radius column or metadata)")
      ->check(positive());
}

void add_neighbour_options(CLI::App& app, NeighbourOptions& o) {
  app.add_option("--cutoff", o.cutoff, "Neighbour distance (default: 2 d, d the mean diameter)")->check(positive());
  add_diameter_option(app, o.diameter);
}

double resolve_cutoff(const Frame& frame, const NeighbourOptions& o) {
  return o.cutoff ? *o.cutoff : 2.0 * resolve_diameter(frame, o.diameter);
}

std::string describe_cutoff(const Frame& frame, const NeighbourOptions& o) {
  if (o.cutoff && !o.diameter && !mean_diameter(frame)) return "cutoff " + format_number(*o.cutoff) + " (--cutoff)";
  const double d = resolve_diameter(frame, o.diameter);
  const std::string from = o.diameter                                ? "--diameter"
                           : frame.has("radius") && frame.size() > 0 ? "the mean of the radius column"
                                                                     : "the frames' mean_diameter";
  const std::string cutoff =
      o.cutoff ? format_number(*o.cutoff) + " (--cutoff)" : format_number(2.0 * d) + " (2 d, the default)";
  return "cutoff " + cutoff + ", d = " + format_number(d) + " (" + from + ")";
}

double resolve_diameter(const Frame& frame, std::optional<double> option) {
  if (option) return *option;
  if (const auto d = mean_diameter(frame)) {
    if (!(*d > 0.0) || !std::isfinite(*d)) {
      throw Error("the mean diameter from the frame is " + format_number(*d) + ": give --diameter D");
    }
    return *d;
  }
  if (frame.size() == 0 && frame.has("radius")) {
    throw Error("the frame has no grains to take the mean diameter from: give --diameter D");
  }
  throw Error("the frames have no radius column nor mean_diameter metadata: give --diameter D");
}

void require_column(const Frame& frame, const std::string& name, const FrameInput&) {
  if (frame.has(name)) return;
  throw Error("no column '" + name + "'");
}

std::vector<double> column_values(const Frame& frame, const std::string& name) {
  const auto& column = frame.column(name);
  if (const auto* integers = std::get_if<std::vector<std::int64_t>>(&column.data)) {
    return std::vector<double>(integers->begin(), integers->end());
  }
  const auto reals = frame.real(name);
  return std::vector<double>(reals.begin(), reals.end());
}

}  // namespace kin::tools

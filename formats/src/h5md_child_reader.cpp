// H5MD read in a process of its own (h5md_channel.hpp, DESIGN.md): the reader of
// h5md_reader.cpp runs in kin-h5md-reader, which sends the frames back exactly as the kin frame
// stream holds them. A crash of libhdf5 there, a loop past the time limit, or the OOM killer
// becomes one error naming the file and the frame.
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>

#include "backends.hpp"
#include "h5md_channel.hpp"
#include "helper_process.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin_stream.hpp"

namespace kin::formats {

namespace {

namespace ch = h5md_channel;
using Clock = std::chrono::steady_clock;

// Frames the child reads ahead of kin when kin reads them one after the other: on a loaded
// machine, each reply waited for is a wake-up of both processes that waits for a core.
constexpr int kAhead = 3;

std::atomic<double> g_time_limit{0.0};

// The time the child has to open the file or to read a frame: what the user set, else 10 s
// plus 1 s per 100 MB of the file (a frame's read is bounded by the file's).
double time_limit_for(std::uint64_t size) {
  if (const double set = g_time_limit.load(); set > 0.0) return set;
  if (const char* env = std::getenv("KIN_H5MD_TIME_LIMIT"); env && *env) {
    const auto v = parse_double(env);
    if (!v || !(*v > 0.0) || !std::isfinite(*v)) {
      throw UsageError(std::string("KIN_H5MD_TIME_LIMIT=") + env + ": expected a positive number of seconds");
    }
    return *v;
  }
  return 10.0 + static_cast<double>(size) / 1e8;
}

Deadline deadline_after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

template <typename T>
void put_value(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

// The child lost while its reply was read (it died, or the time limit passed).
struct Lost {
  HelperProcess::Read why;
};

// The child's replies as they come, through a buffer; a column's values go from the pipe
// straight into the frame's memory (no copy of a frame's record is kept).
class ReplyStream {
 public:
  void start(HelperProcess* child, Deadline deadline) {
    child_ = child, deadline_ = deadline;
    if (!child) pos_ = end_ = 0;
  }
  // The next n bytes, valid until the next call.
  const char* take(std::size_t n) {
    if (end_ - pos_ < n) fill(n);
    const char* p = buf_.data() + pos_;
    pos_ += n;
    return p;
  }
  // The next n bytes into `to`, or passed over (null).
  void copy(char* to, std::size_t n) {
    const std::size_t have = std::min(n, end_ - pos_);
    if (to) std::memcpy(to, buf_.data() + pos_, have);
    pos_ += have;
    n -= have;
    if (n > 0 && to) {
      check(child_->read(to + have, n, deadline_));
    } else {
      for (; n > 0; n -= std::min(n, kBuffer)) take(std::min(n, kBuffer));
    }
  }

 private:
  static constexpr std::size_t kBuffer = 1 << 16;
  static void check(HelperProcess::Read why) {
    if (why != HelperProcess::Read::Done) throw Lost{why};
  }
  // At least n bytes buffered: as many as have come, read past what this record needs (the
  // next replies' bytes stay for them).
  void fill(std::size_t n) {
    std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
    end_ -= pos_, pos_ = 0;
    if (buf_.size() < std::max(n, kBuffer)) buf_.resize(std::max(n, kBuffer));
    std::size_t got = 0;
    check(child_->read(buf_.data() + end_, buf_.size() - end_, deadline_, n - end_, &got));
    end_ += got;
  }
  HelperProcess* child_ = nullptr;
  Deadline deadline_;
  std::string buf_;
  std::size_t pos_ = 0, end_ = 0;
};

// A frame record's payload read from the reply stream as the decoder asks for it.
class StreamedPayload : public kin_stream::PayloadSource {
 public:
  StreamedPayload(ReplyStream& in, std::size_t size, const std::string& where) : in_(in), size_(size), where_(where) {}
  std::size_t size() const override { return size_; }
  const char* take(std::size_t n) override {
    advance(n);
    return in_.take(n);
  }
  void copy(char* to, std::size_t n) override {
    advance(n);
    in_.copy(to, n);
  }
  bool done() const override { return pos_ == size_; }

 private:
  void advance(std::size_t n) {
    if (n > size_ - pos_) throw Error(where_ + ": kin's H5MD reader process sent a record cut inside a field (a bug)");
    pos_ += n;
  }
  ReplyStream& in_;
  std::size_t size_, pos_ = 0;
  const std::string& where_;
};

class H5mdChildReader : public Reader {
 public:
  // `path` is the file (its name in messages), or empty with `image_fd` a memory image's.
  H5mdChildReader(const std::string& name, std::string path, int image_fd, std::uint64_t size)
      : Reader(name), path_(std::move(path)), image_fd_(image_fd), limit_(time_limit_for(size)) {
    try {
      start();
    } catch (...) {
      child_.reset();
      if (image_fd_ >= 0) ::close(image_fd_);
      throw;
    }
  }
  ~H5mdChildReader() override {
    child_.reset();
    if (image_fd_ >= 0) ::close(image_fd_);
  }

  Format format() const override { return Format::H5md; }
  const std::vector<std::string>& notes() const override { return notes_; }
  const std::vector<std::string>& warnings() const override { return warnings_; }

  bool read_next(Frame& frame) override {
    if (index_ >= frames_) return false;  // (the reader's own first test)
    // Frames read ahead with other settings than the ones asked now are not this read's.
    if (ahead_ > 0 && (selected_columns() != sent_columns_ || dimension() != sent_dim_)) drop_child();
    if (ahead_ == 0) ask_next();
    const std::string where = name() + ": frame " + std::to_string(index_);
    std::string_view tag;
    try {
      tag = reply_head(deadline_after(limit_));
      --ahead_;
      tell();
      if (tag == ch::kFrame) {
        StreamedPayload p(replies_, record_length_, where);
        kin_stream::decode_frame(p, frame, *this, where);
        replies_.take(4);  // (its CRC, 0)
      } else {
        payload_.assign(replies_.take(record_length_), record_length_);
        replies_.take(4);
      }
    } catch (const Lost& lost) {
      this->lost(lost.why, where, "reading it");
    } catch (...) {
      drop_child();  // (a reply not read whole leaves the next out of place)
      throw;
    }
    if (tag == ch::kFrame) {
      ++index_;
      // Frames read one after the other: the child reads the next ones while this one is used.
      if (++reads_in_a_row_ >= 2) {
        while (ahead_ < kAhead && index_ + ahead_ < frames_) {
          send(ch::kNext, {});
          ++ahead_, ++child_at_;
        }
      }
      return true;
    }
    // The child's reader did not move: reads sent after this one would be of other frames than
    // they were sent for.
    reads_in_a_row_ = 0;
    --child_at_;
    if (ahead_ > 0) drop_child();
    if (tag == ch::kDone) return false;
    if (tag == ch::kFail) fail(payload_);
    throw Error(where + ": kin's H5MD reader process replied '" + printable(tag) + "' (a bug)");
  }

  // Frames passed over are the reader's counter moved on (h5md_reader.cpp's skip reads nothing
  // and cannot fail): sent on with the next read.
  bool skip_next() override {
    reads_in_a_row_ = 0;
    if (index_ >= frames_) return false;
    if (ahead_ > 0) {
      // The frame read ahead is this one: dropped. A child that failed on it, or told something
      // on reading it, did what the reader here never did, and one still reading it after a
      // second may be one libhdf5 loops in, on a frame kin does not read: a fresh one goes on
      // from here.
      --ahead_;
      if (!quiet_reply() || !told_.empty()) drop_child();
      told_.clear();
    }
    ++index_;
    return true;
  }

 private:
  // A child with the file open, its reader at frame 0.
  void start() {
    std::string program;
    try {
      program = find_helper(ch::kProgram, "KIN_H5MD_READER");
    } catch (const Error& e) {
      throw Error(name() + ": " + e.what());
    }
    std::vector<std::string> args = {"--protocol", std::to_string(ch::kProtocol), "--kin", KIN_VERSION};
    if (path_.empty()) {
      args.insert(args.end(), {"--image", name()});
    } else {
      args.insert(args.end(), {"--file", path_});
    }
    replies_.start(nullptr, {});
    child_ = std::make_unique<HelperProcess>(program, args, image_fd_);
    program_ = program;
    child_at_ = 0;
    settings_sent_ = false;
    std::string_view tag;
    try {
      tag = reply_head(deadline_after(limit_));
      payload_.assign(replies_.take(record_length_), record_length_);
      replies_.take(4);
    } catch (const Lost& lost) {
      this->lost(lost.why, name(), "opening it");
    }
    tell();
    if (tag == ch::kFail) fail(payload_);
    const std::string_view p = payload_;
    if (tag != ch::kOpen || p.size() != 8) {
      throw Error(name() + ": " + program_ + " is not kin's H5MD reader (it replied '" + printable(tag) + "')");
    }
    std::uint64_t frames;
    std::memcpy(&frames, p.data(), 8);
    frames_ = frames;
  }

  void drop_child() {
    child_.reset();
    replies_.start(nullptr, {});
    ahead_ = 0;
  }

  void send(ch::Op op, std::string_view body) {
    std::string request(1, static_cast<char>(op));
    put_value<std::uint32_t>(request, static_cast<std::uint32_t>(body.size()));
    request.append(body);
    child_->send(request);
  }

  // The settings of this read and the frames passed over since the last, then the read.
  void ask_next() {
    if (!child_) start();
    if (!settings_sent_ || selected_columns() != sent_columns_) {
      std::string names;
      for (const auto& c : selected_columns()) names.append(c).push_back('\0');
      send(ch::kColumns, names);
      sent_columns_ = selected_columns();
    }
    if (!settings_sent_ || dimension() != sent_dim_) {
      send(ch::kDimension, std::string(1, static_cast<char>(dimension())));
      sent_dim_ = dimension();
    }
    settings_sent_ = true;
    if (child_at_ < index_) {
      std::string count;
      put_value<std::uint64_t>(count, index_ - child_at_);
      send(ch::kPass, count);
      child_at_ = index_;
    }
    send(ch::kNext, {});
    ahead_ = 1, ++child_at_;
  }

  // The head of the child's next reply, past its NOTE and WARN records (kept in told_): its tag
  // (in tag_), its payload's length (record_length_), the payload left to read. It must come
  // within the time limit of kin's waiting for it (a reply sent for ahead may have been
  // waited for longer: the child was not told it could not wait).
  std::string_view reply_head(Deadline deadline) {
    replies_.start(child_.get(), deadline);
    for (;;) {
      const char* head = replies_.take(kin_stream::kRecordHead);
      std::memcpy(tag_, head, 4);
      std::uint64_t length;
      std::memcpy(&length, head + 4, 8);
      if (length > (std::uint64_t{1} << 48)) throw Error(name() + ": kin's H5MD reader process sent a damaged reply");
      record_length_ = static_cast<std::size_t>(length);
      const std::string_view tag(tag_, 4);
      if (tag != ch::kNote && tag != ch::kWarn) return tag;
      told_.emplace_back(tag == ch::kWarn, std::string(replies_.take(record_length_), record_length_));
      replies_.take(4);
    }
  }

  // The child, lost while `doing` something ("reading it") on `where` ("NAME: frame K"): the
  // error that says how.
  [[noreturn]] void lost(HelperProcess::Read why, const std::string& where, const char* doing) {
    if (why == HelperProcess::Read::TimedOut) {
      child_->kill();
      child_->finish();
      drop_child();
      char limit[32];
      std::snprintf(limit, sizeof limit, "%.4g", limit_);
      throw Error(where + ": refused: " + doing + " took longer than its time limit, " + limit +
                  " s (libhdf5 loops forever on some damaged files; --h5md-time-limit SECONDS or "
                  "KIN_H5MD_TIME_LIMIT raises the limit)");
    }
    const auto end = child_->finish();
    drop_child();
    if (end.killed) {
      throw Error(where + ": kin's H5MD reader process was killed " + doing + " (" + end.how +
                  "; by the kernel for want of memory, as a rule)");
    }
    if (end.signalled) throw Error(where + ": libhdf5 crashed " + doing + " (" + end.how + ")");
    throw Error(where + ": kin's H5MD reader process " + program_ + " stopped " + doing + " (" + end.how + ")");
  }

  // A reply read ahead and not wanted, passed over: whether it was a frame, read whole within a
  // second.
  bool quiet_reply() {
    try {
      if (reply_head(deadline_after(std::min(limit_, 1.0))) != ch::kFrame) return false;
      replies_.copy(nullptr, record_length_ + 4);
      return true;
    } catch (const Lost&) {
      return false;
    }
  }

  // What the reader told while reading, as its notes() and warnings() would hold it.
  void tell() {
    for (auto& [warning, text] : told_) {
      auto& list = warning ? warnings_ : notes_;
      if (std::find(list.begin(), list.end(), text) == list.end()) list.push_back(std::move(text));
    }
    told_.clear();
  }

  // The child's error, thrown as the reader there threw it.
  [[noreturn]] void fail(std::string_view p) {
    const auto kind = p.empty() ? ch::kOther : static_cast<ch::Failure>(p[0]);
    const std::string message(p.substr(p.empty() ? 0 : 1));
    switch (kind) {
      case ch::kUsage: throw UsageError(message);
      case ch::kFile: throw FileError(message);
      case ch::kMemory: throw std::bad_alloc();
      case ch::kOther: throw std::runtime_error(message);
      case ch::kVersion:
        drop_child();
        throw Error(name() + ": " + program_ + " is " + message + ", this program kin " + KIN_VERSION +
                    "'s: install kin whole, or set KIN_H5MD_READER to the kin-h5md-reader of this kin");
      case ch::kError:
      default: throw Error(message);
    }
  }

  std::string path_;
  int image_fd_ = -1;
  double limit_;
  std::string program_;
  std::unique_ptr<HelperProcess> child_;
  std::uint64_t frames_ = 0;    // the file's
  std::uint64_t index_ = 0;     // frames passed here (read or skipped): the reader's position
  std::uint64_t child_at_ = 0;  // the child's reader's position, once it has done what it was sent
  int ahead_ = 0;               // reads sent and not replied to: of frames index_, index_ + 1, ...
  int reads_in_a_row_ = 0;
  bool settings_sent_ = false;
  std::vector<std::string> sent_columns_;
  int sent_dim_ = 0;
  ReplyStream replies_;
  char tag_[4] = {};
  std::size_t record_length_ = 0;  // the payload's, of the reply being read
  std::string payload_;            // the last reply's, but a frame's
  std::vector<std::pair<bool, std::string>> told_;
  std::vector<std::string> notes_, warnings_;
};

bool in_process() {
  const char* how = std::getenv("KIN_H5MD_READER");
  return how && std::string_view(how) == "in-process";
}

}  // namespace

void set_h5md_time_limit(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) throw UsageError("the H5MD time limit must be a positive number");
  g_time_limit = seconds;
}

std::unique_ptr<Reader> make_h5md_child_reader(const std::string& path) {
  if (in_process()) return make_h5md_reader(path);
  struct stat st {};
  const std::uint64_t size = ::stat(path.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
  return std::make_unique<H5mdChildReader>(path, path, -1, size);
}

std::unique_ptr<Reader> make_h5md_child_reader_from_memory(std::string bytes, const std::string& name) {
  if (in_process()) return make_h5md_reader_from_memory(std::move(bytes), name);
  // The image reaches the child as a file in memory, its fd 3.
  const int fd = ::memfd_create("kin-h5md-image", MFD_CLOEXEC);
  if (fd < 0) throw FileError(name + ": cannot hold the H5MD image for its reader: " + std::strerror(errno));
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t k = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      const int e = errno;
      ::close(fd);
      throw FileError(name + ": cannot hold the H5MD image for its reader: " + std::strerror(e));
    }
    done += static_cast<std::size_t>(k);
  }
  return std::make_unique<H5mdChildReader>(name, std::string(), fd, bytes.size());
}

}  // namespace kin::formats

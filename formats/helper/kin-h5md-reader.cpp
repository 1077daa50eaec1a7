// kin-h5md-reader: kin's H5MD reader in a process of its own, started by kin (the tools, the
// Python module, any program of the library) for each H5MD file it reads, never by hand. It
// reads the file with the reader of h5md_reader.cpp as it is asked (formats/src/h5md_channel.hpp)
// and sends the frames back as kin frame stream records. libhdf5 crashes and loops on some
// damaged files: here, that ends this process, and kin says so in one line.
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "backends.hpp"
#include "h5md_channel.hpp"
#include "kin/error.hpp"
#include "kin_stream.hpp"

namespace {

namespace ch = kin::formats::h5md_channel;
namespace ks = kin::formats::kin_stream;

constexpr int kRequests = 0, kReplies = 1, kImage = 3;

// A crash writes no core file (kin writes nothing on bad input), and the kernel's OOM killer
// takes this process before the one that started it (a notebook's Python, say).
void harden() {
  if (std::FILE* f = std::fopen("/proc/self/oom_score_adj", "w")) {
    std::fputs("1000", f);
    std::fclose(f);
  }
  const rlimit none{0, 0};
  setrlimit(RLIMIT_CORE, &none);
  prctl(PR_SET_DUMPABLE, 0);  // (also no core through a core_pattern pipe)
}

// out, with each piece's bytes before out[piece.at], in one writev (the frame's columns are not
// copied on their way to the pipe).
void write_pieces(const std::string& out, const std::vector<ks::Piece>& pieces) {
  std::vector<iovec> iov;
  std::size_t at = 0;
  const auto add = [&](const char* p, std::size_t n) {
    if (n > 0) iov.push_back({const_cast<char*>(p), n});
  };
  for (const auto& piece : pieces) {
    add(out.data() + at, piece.at - at);
    add(piece.bytes.data(), piece.bytes.size());
    at = piece.at;
  }
  add(out.data() + at, out.size() - at);
  for (std::size_t i = 0; i < iov.size();) {
    const ssize_t k = ::writev(kReplies, &iov[i], static_cast<int>(std::min<std::size_t>(iov.size() - i, IOV_MAX)));
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) std::_Exit(1);  // kin is gone
    for (auto left = static_cast<std::size_t>(k); left > 0;) {
      const std::size_t used = std::min(left, iov[i].iov_len);
      iov[i].iov_base = static_cast<char*>(iov[i].iov_base) + used;
      iov[i].iov_len -= used;
      left -= used;
      if (iov[i].iov_len == 0) ++i;
    }
  }
}

// Exactly n bytes of requests; false at their end (kin closed its end: done).
bool read_exact(int fd, char* buf, std::size_t n) {
  for (std::size_t got = 0; got < n;) {
    const ssize_t k = ::read(fd, buf + got, n - got);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    got += static_cast<std::size_t>(k);
  }
  return true;
}

std::string read_image() {
  std::string bytes;
  char buf[1 << 16];
  for (off_t at = 0;;) {
    const ssize_t k = ::pread(kImage, buf, sizeof buf, at);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) throw kin::FileError(std::string("the H5MD image: cannot read it: ") + std::strerror(errno));
    if (k == 0) return bytes;
    bytes.append(buf, static_cast<std::size_t>(k));
    at += k;
  }
}

class Replies {
 public:
  void text(std::string_view tag, std::string_view text) {
    ks::append_record(
        out_, tag, [&](std::string& o) { o.append(text); }, false);
  }
  void failure(ch::Failure kind, std::string_view message) {
    ks::append_record(
        out_, ch::kFail,
        [&](std::string& o) {
          o.push_back(static_cast<char>(kind));
          o.append(message);
        },
        false);
  }
  void count(std::string_view tag, std::uint64_t n) {
    ks::append_record(
        out_, tag,
        [&](std::string& o) {
          char bytes[8];
          std::memcpy(bytes, &n, 8);
          o.append(bytes, 8);
        },
        false);
  }
  void frame(const kin::Frame& f) { ks::append_frame_pieces(out_, f, pieces_); }
  // The notes and warnings the reader added since the last reply.
  void told(const kin::formats::Reader& reader) {
    for (; notes_ < reader.notes().size(); ++notes_) text(ch::kNote, reader.notes()[notes_]);
    for (; warnings_ < reader.warnings().size(); ++warnings_) text(ch::kWarn, reader.warnings()[warnings_]);
  }
  void send() {
    write_pieces(out_, pieces_);
    out_.clear();
    pieces_.clear();
    sent_notes_ = notes_, sent_warnings_ = warnings_;
  }
  // What was laid out since the last send, dropped (a frame half laid out when memory ran out):
  // the notes in it are told again.
  void drop() {
    out_.clear();
    pieces_.clear();
    notes_ = sent_notes_, warnings_ = sent_warnings_;
  }

 private:
  std::string out_;
  std::vector<ks::Piece> pieces_;
  std::size_t notes_ = 0, warnings_ = 0, sent_notes_ = 0, sent_warnings_ = 0;
};

// Runs `fn`; what it throws becomes a FAIL reply, as it was thrown, after the notes and warnings
// the reader added before it threw. Returns whether it threw.
template <class Fn>
bool failed(Replies& replies, const kin::formats::Reader* reader, Fn fn) {
  ch::Failure kind = ch::kError;
  std::string message;
  try {
    fn();
    return false;
  } catch (const kin::UsageError& e) {
    kind = ch::kUsage, message = e.what();
  } catch (const kin::FileError& e) {
    kind = ch::kFile, message = e.what();
  } catch (const kin::Error& e) {
    kind = ch::kError, message = e.what();
  } catch (const std::bad_alloc&) {
    kind = ch::kMemory, message = "out of memory";
  } catch (const std::exception& e) {
    kind = ch::kOther, message = e.what();
  }
  replies.drop();
  if (reader) replies.told(*reader);
  replies.failure(kind, message);
  return true;
}

int serve(kin::formats::Reader& reader, Replies& replies) {
  kin::Frame frame;
  std::string body;
  for (;;) {
    char head[5];
    if (!read_exact(kRequests, head, sizeof head)) return 0;
    std::uint32_t length;
    std::memcpy(&length, head + 1, 4);
    body.resize(length);
    if (!read_exact(kRequests, body.data(), length)) return 0;
    switch (head[0]) {
      case ch::kColumns: {
        std::vector<std::string> names;
        for (std::size_t at = 0; at < body.size();) {
          const auto end = body.find('\0', at);
          names.push_back(body.substr(at, end - at));
          at = end == std::string::npos ? body.size() : end + 1;
        }
        reader.select_columns(std::move(names));
        break;
      }
      case ch::kDimension: reader.set_dimension(body.empty() ? 0 : body[0]); break;
      case ch::kPass: {
        std::uint64_t n = 0;
        if (body.size() == 8) std::memcpy(&n, body.data(), 8);
        for (; n > 0 && reader.skip(); --n) {
        }
        break;
      }
      case ch::kNext:
        // (Laying the frame out can run out of memory too: a frame's record is as big again.)
        failed(replies, &reader, [&] {
          const bool got = reader.next(frame);
          replies.told(reader);
          if (got) {
            replies.frame(frame);
          } else {
            replies.count(ch::kDone, 0);
          }
        });
        replies.send();
        break;
      default:
        replies.failure(ch::kError, "kin-h5md-reader: a request it does not know (a bug)");
        replies.send();
        return 1;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() != 6 || args[0] != "--protocol" || args[2] != "--kin" ||
      (args[4] != "--file" && args[4] != "--image")) {
    std::fputs(
        "kin-h5md-reader: kin's H5MD reader process, started by kin's tools and library for each H5MD file they "
        "read (DESIGN.md); not a program to run by hand\n",
        stderr);
    return 2;
  }
  harden();
  Replies replies;
  if (args[1] != std::to_string(ch::kProtocol) || args[3] != KIN_VERSION) {
    replies.failure(ch::kVersion,
                    "kin " + std::string(KIN_VERSION) + "'s (protocol " + std::to_string(ch::kProtocol) + ")");
    replies.send();
    return 1;
  }
  std::unique_ptr<kin::formats::Reader> reader;
  if (failed(replies, nullptr, [&] {
        reader = args[4] == "--file" ? kin::formats::make_h5md_reader(args[5])
                                     : kin::formats::make_h5md_reader_from_memory(read_image(), args[5]);
      })) {
    replies.send();
    return 0;
  }
  replies.told(*reader);
  replies.count(ch::kOpen, kin::formats::h5md_frame_count(*reader));
  replies.send();
  return serve(*reader, replies);
}

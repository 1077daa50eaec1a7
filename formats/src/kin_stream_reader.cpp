// Reads kin's binary frame stream from any byte source (a file, a pipe, stdin): each record's
// length and CRC-32 checked before a byte of it is used, frames passed over without decoding.
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "kin/error.hpp"
#include "kin/frame_check.hpp"
#include "kin_stream.hpp"

static_assert(std::endian::native == std::endian::little, "the kin frame stream is little-endian: byte-swap here");

namespace kin::formats {

namespace {

// The bytes of one record's payload, read in order; a read past its end is a damaged frame
// (the checksum matched, so the writer wrote it so: a bug, named all the same).
class Payload : public kin_stream::PayloadSource {
 public:
  Payload(std::string_view bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}
  std::size_t size() const override { return bytes_.size(); }
  const char* take(std::size_t n) override {
    if (n > bytes_.size() - pos_) throw Error(where_ + ": its record ends inside a field (a writer's bug)");
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  bool done() const override { return pos_ == bytes_.size(); }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::string where_;
};

template <typename T>
T value(kin_stream::PayloadSource& p) {
  T v;
  std::memcpy(&v, p.take(sizeof(T)), sizeof(T));
  return v;
}

std::string_view text(kin_stream::PayloadSource& p) {
  const auto n = value<std::uint32_t>(p);
  return {p.take(n), n};
}

// A flag byte: 0 or 1.
bool flag(kin_stream::PayloadSource& p, const std::string& where, const char* what) {
  const auto v = value<std::uint8_t>(p);
  if (v > 1) throw Error(where + ": " + what + " is " + std::to_string(v) + ", not 0 or 1");
  return v == 1;
}

class KinStreamReader : public Reader {
 public:
  KinStreamReader(std::unique_ptr<ByteSource> in, const std::string& name) : Reader(name), in_(std::move(in)) {
    char head[kin_stream::kHeaderBytes];
    if (fill(head, sizeof head) != sizeof head || std::string_view(head, 8) != kin_stream::kMagic) {
      throw Error(name + ": not a kin frame stream (its header is cut or wrong)");
    }
    std::uint32_t version;
    std::memcpy(&version, head + 8, 4);
    if (version != kin_stream::kVersion) {
      throw Error(name + ": a kin frame stream of version " + std::to_string(version) + "; this kin reads version " +
                  std::to_string(kin_stream::kVersion));
    }
  }

  Format format() const override { return Format::KinStream; }

  bool read_next(Frame& frame) override {
    if (!read_record()) return false;
    decode(frame);
    ++frames_;
    return true;
  }

  bool skip_next() override {
    if (!read_record()) return false;
    ++frames_;
    return true;
  }

 private:
  std::string where() const { return name() + ": frame " + std::to_string(frames_); }

  std::size_t fill(char* buf, std::size_t n) {
    std::size_t got = 0;
    while (got < n) {
      const std::size_t k = in_->read(buf + got, n - got);
      if (k == 0) break;
      got += k;
    }
    return got;
  }

  // The next frame's record into record_ (true), or the end record (false); anything else is
  // an error naming the frame.
  bool read_record() {
    if (ended_) return false;
    char head[kin_stream::kRecordHead];
    const std::size_t got = fill(head, sizeof head);
    if (got == 0) {
      throw Error(name() + ": the stream stops after " + std::to_string(frames_) +
                  " frames without its end record: the program writing it stopped early (did a tool upstream "
                  "fail?)");
    }
    if (got < sizeof head) throw Error(where() + " is cut short: the stream ends inside its record");
    const std::string_view tag(head, 4);
    std::uint64_t length;
    std::memcpy(&length, head + 4, 8);
    if (tag != kin_stream::kFrameTag && tag != kin_stream::kEndTag) {
      throw Error(where() + " is damaged: its record starts with neither FRAM nor DONE");
    }
    // Read in pieces as the bytes come, so that a damaged length costs no more memory than the
    // stream holds: it ends first, as a cut.
    const std::uint64_t need = kin_stream::kRecordHead + length + 4;
    if (length > (std::uint64_t{1} << 48)) {
      throw Error(where() + " is damaged: its record claims " + std::to_string(length) + " bytes");
    }
    record_.resize(sizeof head);
    std::memcpy(record_.data(), head, sizeof head);
    for (std::uint64_t have = sizeof head; have < need;) {
      const auto chunk = static_cast<std::size_t>(std::min<std::uint64_t>(need - have, std::uint64_t{1} << 26));
      record_.resize(static_cast<std::size_t>(have) + chunk);
      const std::size_t arrived = fill(record_.data() + have, chunk);
      if (arrived < chunk) throw Error(where() + " is cut short: the stream ends inside its record");
      have += arrived;
    }
    std::uint32_t stored;
    std::memcpy(&stored, record_.data() + kin_stream::kRecordHead + length, 4);
    const auto crc = static_cast<std::uint32_t>(
        crc32_z(0L, reinterpret_cast<const Bytef*>(record_.data()), kin_stream::kRecordHead + length));
    if (crc != stored) throw Error(where() + " is damaged: its checksum does not match its bytes");
    if (tag == kin_stream::kEndTag) {
      // DESIGN.md: the end record's payload is one u64. Its checksum matched: the writer wrote
      // it so (another program's bug, or not kin's stream), but it counts nothing.
      if (length != 8) {
        throw Error(name() + ": the end record is damaged: its payload is " + std::to_string(length) +
                    " bytes, not 8 (one u64, the count of frames)");
      }
      std::uint64_t count = 0;
      std::memcpy(&count, record_.data() + kin_stream::kRecordHead, 8);
      if (count != static_cast<std::uint64_t>(frames_)) {
        throw Error(name() + ": the end record counts " + std::to_string(count) + " frames, the stream held " +
                    std::to_string(frames_));
      }
      ended_ = true;
      char extra;
      if (fill(&extra, 1) != 0) throw Error(name() + ": bytes after the stream's end record");
      return false;
    }
    return true;
  }

  void decode(Frame& frame) {
    kin_stream::decode_frame(
        std::string_view(record_).substr(kin_stream::kRecordHead, record_.size() - kin_stream::kRecordHead - 4), frame,
        *this, where());
  }

  std::unique_ptr<ByteSource> in_;
  std::string record_;
  std::int64_t frames_ = 0;
  bool ended_ = false;
};

}  // namespace

void kin_stream::decode_frame(PayloadSource& p, Frame& frame, const Reader& reader, const std::string& where) {
  frame.clear();
  frame.step = value<std::int64_t>(p);
  frame.time = value<double>(p);
  frame.dim = static_cast<int>(value<std::uint32_t>(p));
  if (frame.dim != 2 && frame.dim != 3) throw Error(where + ": dimension " + std::to_string(frame.dim));
  if (reader.dimension() != 0 && reader.dimension() != frame.dim) {
    throw Error(where + " is " + std::to_string(frame.dim) + "D, --dim says " + std::to_string(reader.dimension()) +
                "D");
  }
  // Bytes the version reserves are 0: anything else is damage, or a later version's meaning.
  if (const auto flags = value<std::uint32_t>(p); flags != 0) {
    throw Error(where + ": its flags are " + std::to_string(flags) + " (version 1 writes 0)");
  }
  const auto n = value<std::uint64_t>(p);
  // Each grain takes at least 8 bytes of its frame's positions.
  if (n > (p.size() + kin_stream::kRecordHead + 4) / 8)
    throw Error(where + ": claims " + std::to_string(n) + " grains in a record too short");
  Box& b = frame.box;
  for (double& v : b.lo) v = value<double>(p);
  for (double& v : b.lengths) v = value<double>(p);
  b.xy = value<double>(p), b.xz = value<double>(p), b.yz = value<double>(p);
  b.shear_rate = value<double>(p);
  for (bool& v : b.periodic) v = flag(p, where, "a periodic flag");
  b.sheared = flag(p, where, "the sheared flag");
  if (const char* pad = p.take(4); std::any_of(pad, pad + 4, [](char c) { return c != 0; })) {
    throw Error(where + ": the 4 bytes after its box flags are not 0");
  }
  for (auto k = value<std::uint32_t>(p); k > 0; --k) {
    const std::string key(text(p));
    if (frame.meta.has(key)) throw Error(where + ": metadata '" + printable(key) + "' twice");
    frame.meta.set(key, std::string(text(p)));
  }
  frame.resize(static_cast<std::size_t>(n));
  for (auto k = value<std::uint32_t>(p); k > 0; --k) {
    const std::string column(text(p));
    try {
      check_column_name(column);  // (the columns passed over too: the file is bad either way)
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    const auto code = value<std::uint8_t>(p);
    const bool keep = reader.keeps(column);
    // (Of the columns passed over, one named twice does no harm.)
    if (keep && frame.has(column)) throw Error(where + ": column '" + printable(column) + "' twice");
    if (code == kin_stream::kInteger || code == kin_stream::kReal) {
      const auto bytes = static_cast<std::size_t>(n) * 8;
      if (!keep) {
        p.copy(nullptr, bytes);
      } else if (code == kin_stream::kInteger) {
        p.copy(reinterpret_cast<char*>(frame.add_integer(column).data()), bytes);
      } else {
        p.copy(reinterpret_cast<char*>(frame.add_real(column).data()), bytes);
      }
    } else if (code == kin_stream::kText) {
      std::span<std::string> cells;
      if (keep) {
        frame.add(column, ColumnType::Text);
        cells = frame.text(column);
      }
      for (std::uint64_t i = 0; i < n; ++i) {
        const auto s = text(p);
        if (keep) cells[i].assign(s);
      }
    } else {
      throw Error(where + ": column '" + column + "' has type code " + std::to_string(code));
    }
  }
  if (!p.done()) throw Error(where + ": bytes after its last column (a writer's bug)");
}

void kin_stream::decode_frame(std::string_view payload, Frame& frame, const Reader& reader, const std::string& where) {
  Payload p(payload, where);
  decode_frame(p, frame, reader, where);
}

std::unique_ptr<Reader> make_kin_stream_reader(std::unique_ptr<ByteSource> in, const std::string& name) {
  return std::make_unique<KinStreamReader>(std::move(in), name);
}

}  // namespace kin::formats

// Writes kin's binary frame stream: the stream header on the first frame, a record a frame
// (laid out apart, so that filters lay out several at once), the end record on close.
#include <zlib.h>

#include <bit>
#include <cstring>

#include "byte_sink.hpp"
#include "kin/error.hpp"
#include "kin_stream.hpp"

static_assert(std::endian::native == std::endian::little, "the kin frame stream is little-endian: byte-swap here");

namespace kin::formats {

namespace {

template <typename T>
void put_value(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

void put_text(std::string& out, std::string_view s) {
  put_value<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

// A record: tag, payload length, payload, and the CRC-32 of all three (or 0, unchecked). The
// payload holds `elsewhere` bytes more than out does (a frame's pieces, below).
void seal(std::string& out, std::string_view tag, std::size_t start, bool checksum = true,
          std::uint64_t elsewhere = 0) {
  const std::uint64_t length = out.size() - start - kin_stream::kRecordHead + elsewhere;
  std::memcpy(&out[start], tag.data(), 4);
  std::memcpy(&out[start + 4], &length, 8);
  put_value<std::uint32_t>(out, checksum ? kin_stream::crc_of(std::string_view(out).substr(start)) : 0);
}

// The record's size, so that it is laid out in one allocation (no copies through a doubling
// buffer, each page faulted in once); without the numeric columns' values when they are pieces.
std::size_t record_bytes(const Frame& f, bool numbers = true) {
  std::size_t bytes = kin_stream::kRecordHead + 256 + 4;  // head, the fixed fields, the checksum
  for (const auto& [key, value] : f.meta.entries()) bytes += 8 + key.size() + value.size();
  for (const Column& c : f.columns()) {
    bytes += 5 + c.name.size();
    if (const auto* text = std::get_if<std::vector<std::string>>(&c.data)) {
      for (const auto& s : *text) bytes += 4 + s.size();
    } else if (numbers) {
      bytes += 8 * f.size();
    }
  }
  return bytes;
}

// The frame's record appended to out; with `pieces`, the numeric columns' values are not
// copied but listed where they go (their bytes stay the frame's), the checksum 0.
void encode_frame(const Frame& f, std::string& out, bool checksum = true,
                  std::vector<kin_stream::Piece>* pieces = nullptr) {
  out.reserve(out.size() + record_bytes(f, pieces == nullptr));
  const std::size_t start = out.size();
  std::uint64_t elsewhere = 0;
  const auto put_block = [&](const void* data, std::size_t bytes) {
    if (pieces) {
      pieces->push_back({out.size(), std::string_view(static_cast<const char*>(data), bytes)});
      elsewhere += bytes;
    } else {
      out.append(static_cast<const char*>(data), bytes);
    }
  };
  out.append(kin_stream::kRecordHead, '\0');
  put_value<std::int64_t>(out, f.step);
  put_value<double>(out, f.time);
  put_value<std::uint32_t>(out, static_cast<std::uint32_t>(f.dim));
  put_value<std::uint32_t>(out, 0);  // flags, none yet
  put_value<std::uint64_t>(out, f.size());
  const Box& b = f.box;
  for (double v : b.lo) put_value(out, v);
  for (double v : b.lengths) put_value(out, v);
  for (double v : {b.xy, b.xz, b.yz, b.shear_rate}) put_value(out, v);
  for (bool p : b.periodic) put_value<std::uint8_t>(out, p ? 1 : 0);
  put_value<std::uint8_t>(out, b.sheared ? 1 : 0);
  out.append(4, '\0');
  put_value<std::uint32_t>(out, static_cast<std::uint32_t>(f.meta.entries().size()));
  for (const auto& [key, value] : f.meta.entries()) {
    put_text(out, key);
    put_text(out, value);
  }
  put_value<std::uint32_t>(out, static_cast<std::uint32_t>(f.columns().size()));
  for (const Column& c : f.columns()) {
    put_text(out, c.name);
    if (const auto* ints = std::get_if<std::vector<std::int64_t>>(&c.data)) {
      put_value<std::uint8_t>(out, kin_stream::kInteger);
      put_block(ints->data(), ints->size() * sizeof(std::int64_t));
    } else if (const auto* reals = std::get_if<std::vector<double>>(&c.data)) {
      put_value<std::uint8_t>(out, kin_stream::kReal);
      put_block(reals->data(), reals->size() * sizeof(double));
    } else {
      put_value<std::uint8_t>(out, kin_stream::kText);
      for (const auto& s : std::get<std::vector<std::string>>(c.data)) put_text(out, s);
    }
  }
  seal(out, kin_stream::kFrameTag, start, checksum && !pieces, elsewhere);
}

class KinStreamWriter : public Writer {
 public:
  explicit KinStreamWriter(const std::string& path) : out_(path) {
    // Asked of the descriptor opened, not of the name: /dev/stdout, /dev/fd/1, /proc/self/fd/1
    // and /dev/tty reach a terminal as "-" does.
    if (out_.terminal()) {
      throw Error((path == "-" ? std::string("stdout") : path) +
                  " is a terminal: kin frames are binary; pipe them into a kin tool (kin-pdf, kin-convert ...) or "
                  "give -o FILE.kinf (--to extxyz for text)");
    }
  }

  void write_next(const Frame& f) override {
    scratch_.clear();
    encode_frame(f, scratch_);
    put(scratch_);
  }
  bool encode_next(const Frame& f, std::int64_t, std::string& out) const override {
    out.clear();
    encode_frame(f, out);
    return true;
  }
  void put(std::string_view encoded) override {
    start();
    out_.write(encoded);
    ++frames_;
  }
  void close() override {
    start();
    std::string end(kin_stream::kRecordHead, '\0');
    put_value<std::uint64_t>(end, frames_);
    seal(end, kin_stream::kEndTag, 0);
    out_.write(end);
    out_.close();
  }

 private:
  void start() {
    if (started_) return;
    std::string head(kin_stream::kMagic);
    put_value<std::uint32_t>(head, kin_stream::kVersion);
    put_value<std::uint32_t>(head, 0);
    out_.write(head);
    started_ = true;
  }

  TextOutput out_;
  bool started_ = false;
  std::uint64_t frames_ = 0;
  std::string scratch_;
};

}  // namespace

std::uint32_t kin_stream::crc_of(std::string_view record) {
  return static_cast<std::uint32_t>(crc32_z(0L, reinterpret_cast<const Bytef*>(record.data()), record.size()));
}

void kin_stream::append_record(std::string& out, std::string_view tag, const std::function<void(std::string&)>& fill,
                               bool checksum) {
  const std::size_t start = out.size();
  out.append(kin_stream::kRecordHead, '\0');
  fill(out);
  seal(out, tag, start, checksum);
}

void kin_stream::append_frame(std::string& out, const Frame& frame, bool checksum) {
  encode_frame(frame, out, checksum);
}

void kin_stream::append_frame_pieces(std::string& out, const Frame& frame, std::vector<Piece>& pieces) {
  encode_frame(frame, out, false, &pieces);
}

std::unique_ptr<Writer> make_kin_stream_writer(const std::string& path) {
  return std::make_unique<KinStreamWriter>(path);
}

}  // namespace kin::formats

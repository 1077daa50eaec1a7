#pragma once
// kin's binary frame stream (DESIGN.md, "The kin frame stream"): frames between kin tools
// exactly and without text, little-endian, each a record with its length and a CRC-32, the
// stream closed by an end record so that a cut between frames is seen too.
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "byte_source.hpp"
#include "kin/formats/format.hpp"

namespace kin::formats {

namespace kin_stream {
// PNG's trick: a byte with the high bit set, then the name, then CR LF, ^Z, LF: a stream that
// went through a text-mode copy or a 7-bit channel no longer starts with it.
inline constexpr std::string_view kMagic("\x89KINF\r\n\x1a", 8);
inline constexpr std::uint32_t kVersion = 1;
inline constexpr std::string_view kFrameTag("FRAM", 4);
inline constexpr std::string_view kEndTag("DONE", 4);
inline constexpr std::size_t kHeaderBytes = 16;  // magic, version, reserved
inline constexpr std::size_t kRecordHead = 12;   // tag, payload length
enum ColumnCode : std::uint8_t { kInteger = 0, kReal = 1, kText = 2 };

// Appends a record: `tag`, the payload's length, the payload (what `fill` appends to out), the
// CRC-32 of the three; without `checksum`, 0 in its place (records that go through no file nor
// any channel that can damage them: a pipe between kin and its own process, h5md_channel.hpp).
void append_record(std::string& out, std::string_view tag, const std::function<void(std::string&)>& fill,
                   bool checksum = true);
// Appends a frame's record (tag FRAM), laid out in one allocation.
void append_frame(std::string& out, const Frame& frame, bool checksum = true);
// The same record (its checksum 0) but for the numeric columns' values, which stay the frame's:
// each is a piece that goes before out[at] (for writev, without a copy).
struct Piece {
  std::size_t at;
  std::string_view bytes;
};
void append_frame_pieces(std::string& out, const Frame& frame, std::vector<Piece>& pieces);
// The CRC-32 that closes a record whose tag, length and payload are `record`.
std::uint32_t crc_of(std::string_view record);
// A frame record's payload, read in order: from memory, or from a pipe as it comes.
class PayloadSource {
 public:
  virtual ~PayloadSource() = default;
  virtual std::size_t size() const = 0;  // the payload's length
  // The next n bytes, valid until the next call; past the payload's end, an error.
  virtual const char* take(std::size_t n) = 0;
  // The next n bytes into `to` (a column's values: a source may read them straight there), or
  // passed over when `to` is null.
  virtual void copy(char* to, std::size_t n) {
    const char* p = take(n);
    if (to) std::memcpy(to, p, n);
  }
  virtual bool done() const = 0;
};
// Decodes a frame record's payload into frame, keeping the columns `reader` keeps; `where`
// ("NAME: frame K") begins its messages; a dimension other than the reader's (when it has one)
// is refused.
void decode_frame(PayloadSource& payload, Frame& frame, const Reader& reader, const std::string& where);
void decode_frame(std::string_view payload, Frame& frame, const Reader& reader, const std::string& where);
}  // namespace kin_stream

std::unique_ptr<Reader> make_kin_stream_reader(std::unique_ptr<ByteSource> in, const std::string& name);
std::unique_ptr<Writer> make_kin_stream_writer(const std::string& path);

}  // namespace kin::formats

// Opening a trajectory: the format is sniffed from the first bytes, in order (the binary
// formats' magic: HDF5's signature, kin's frame stream; then gzip's or zstd's, and the same
// again inside; then the text formats' own first line); the file name is never consulted for
// reading.
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>

#include "backends.hpp"
#include "byte_sink.hpp"
#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "kin/part.hpp"
#include "zstd_source.hpp"

namespace kin::formats {

namespace {

constexpr std::size_t kSniff = 4096;
constexpr std::string_view kByteOrderMark("\xef\xbb\xbf", 3);

bool is_gzip(std::string_view head) {
  return head.size() >= 2 && static_cast<unsigned char>(head[0]) == 0x1f && static_cast<unsigned char>(head[1]) == 0x8b;
}

// The first non-blank line of a text head (possibly cut at the end of the sniffed bytes).
std::string_view first_line(std::string_view head) {
  std::size_t pos = 0;
  while (pos < head.size()) {
    auto end = head.find('\n', pos);
    if (end == std::string_view::npos) end = head.size();
    const auto line = trim(head.substr(pos, end - pos));
    if (!line.empty() && line != "\r") return line;
    pos = end + 1;
  }
  return {};
}

// The binary format whose magic the bytes start with, if any.
const Backend* binary_format(std::string_view head) {
  for (const auto& b : backends()) {
    if (!b.magic.empty() && head.substr(0, b.magic.size()) == b.magic) return &b;
  }
  return nullptr;
}

// "where a LAMMPS dump has 'ITEM: ...', ... (and H5MD is HDF5)": what each format starts with.
std::string what_formats_look_like() {
  std::string text, binary;
  for (const auto& b : backends()) {
    if (b.magic.empty()) {
      text += (text.empty() ? "" : ", ") + std::string(b.looks);
    } else {
      binary += (binary.empty() ? " (and " : "; ") + std::string(b.looks);
    }
  }
  return "where " + text + binary + (binary.empty() ? "" : ")");
}

std::unique_ptr<Reader> open_text(std::unique_ptr<ByteSource> source, const std::string& name,
                                  const std::string& compression) {
  std::string head = read_prefix(*source, kSniff);
  if (head.empty()) throw Error(name + ": empty input");
  if (const Backend* b = binary_format(head)) {
    if (b->read_stream) {
      auto reader = b->read_stream(std::make_unique<PrefixedSource>(std::move(head), std::move(source)), name);
      reader->set_compression(compression);
      return reader;
    }
    throw Error(name + ": " + std::string(b->container) + " inside " + compression +
                " cannot be read; decompress it first");
  }
  // A UTF-8 byte-order mark (Windows editors write one) is not part of the text.
  if (head.compare(0, kByteOrderMark.size(), kByteOrderMark) == 0) head.erase(0, kByteOrderMark.size());
  const auto line = first_line(head);
  const auto open_as = [&](const Backend& b) -> std::unique_ptr<Reader> {
    std::unique_ptr<Reader> reader;
    if (b.read_whole) {
      // Read whole (VTK's appended data is binary, its elements nest).
      std::string bytes = std::move(head);
      char buf[1 << 16];
      for (std::size_t got; (got = source->read(buf, sizeof buf)) > 0;) bytes.append(buf, got);
      reader = b.read_whole(std::move(bytes), name);
    } else {
      auto in =
          std::make_unique<LineReader>(std::make_unique<PrefixedSource>(std::move(head), std::move(source)), name);
      reader = b.read_lines(std::move(in));
    }
    reader->set_compression(compression);
    return reader;
  };
  for (const auto& b : backends()) {
    if (b.first_line && b.first_line(line)) return open_as(b);
  }
  for (const auto& b : backends()) {
    if (b.fallback_line && b.fallback_line(line)) return open_as(b);
  }
  throw Error(name + ": unknown format: the first line is '" + printable(line.substr(0, 60)) + "', " +
              what_formats_look_like());
}

// A binary format is opened by its backend (from the path or the bytes); text is sniffed after
// gzip or zstd is undone.
std::unique_ptr<Reader> open_sniffed(std::string head, std::unique_ptr<ByteSource> source, const std::string& name,
                                     const std::function<std::unique_ptr<Reader>(const Backend&)>& binary) {
  if (const Backend* b = binary_format(head)) {
    if (b->read_stream)
      return b->read_stream(std::make_unique<PrefixedSource>(std::move(head), std::move(source)), name);
    return binary(*b);
  }
  const bool gz = is_gzip(head), zst = is_zstd(head);
  auto replay = std::make_unique<PrefixedSource>(std::move(head), std::move(source));
  if (gz) {
    return open_text(std::make_unique<GzipSource>(std::move(replay), name), name, "gzip");
  }
  if (zst) {
    return open_text(std::make_unique<ZstdSource>(std::move(replay), name), name, "zstd");
  }
  return open_text(std::move(replay), name, "");
}

// An input's identity (Reader::identity): its size and a 64-bit FNV-1a hash of its first bytes
// ("SIZE-HASH"; "stream-HASH" when the size is unknown, as for stdin).
std::string content_identity(std::optional<std::uint64_t> size, const void* first_bytes, std::size_t count) {
  std::uint64_t h = 14695981039346656037ull;
  const auto* p = static_cast<const unsigned char*>(first_bytes);
  for (std::size_t k = 0; k < count; ++k) h = (h ^ p[k]) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return (size ? std::to_string(*size) : std::string("stream")) + "-" + hex;
}

std::unique_ptr<Reader> open_source(std::unique_ptr<ByteSource> source, const std::string& name,
                                    std::optional<std::uint64_t> size,
                                    const std::function<std::unique_ptr<Reader>(const Backend&)>& binary) {
  std::string head = read_prefix(*source, kSniff);
  if (head.empty()) throw Error(name + ": empty input");
  const std::string identity = content_identity(size, head.data(), head.size());
  auto reader = open_sniffed(std::move(head), std::move(source), name, binary);
  reader->set_identity(identity);
  return reader;
}

// Lines of a text input, gzip or zstd undone by their magic (tables are read so).
std::unique_ptr<LineReader> text_lines(std::unique_ptr<ByteSource> source, const std::string& name) {
  std::string head = read_prefix(*source, kSniff);
  if (const Backend* b = binary_format(head))
    throw Error(name + ": an " + std::string(b->container) + " file, not a table");
  const bool gz = is_gzip(head), zst = is_zstd(head);
  std::unique_ptr<ByteSource> replay = std::make_unique<PrefixedSource>(std::move(head), std::move(source));
  if (gz) replay = std::make_unique<GzipSource>(std::move(replay), name);
  if (zst) replay = std::make_unique<ZstdSource>(std::move(replay), name);
  return std::make_unique<LineReader>(std::move(replay), name);
}

}  // namespace

std::unique_ptr<LineReader> open_text_lines(const std::string& path) {
  return text_lines(std::make_unique<FdSource>(path), path == "-" ? "stdin" : path);
}

std::unique_ptr<LineReader> open_text_lines_from_memory(std::string bytes, const std::string& name) {
  return text_lines(std::make_unique<MemorySource>(std::move(bytes)), name);
}

std::unique_ptr<Reader> open_reader(const std::string& path) {
  const std::string name = path == "-" ? "stdin" : path;
  struct stat st {};
  std::optional<std::uint64_t> size;
  if (path != "-" && ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
    size = static_cast<std::uint64_t>(st.st_size);
  return open_source(std::make_unique<FdSource>(path), name, size, [&](const Backend& b) -> std::unique_ptr<Reader> {
    if (path == "-") {
      throw Error("stdin: " + std::string(b.title) + " (" + std::string(b.container) +
                  ") needs a seekable file; give its path instead of '-'");
    }
    return b.read_file(path);
  });
}

std::unique_ptr<Reader> open_reader_from_memory(std::string bytes, std::string name) {
  auto keep = std::make_shared<std::string>(bytes);
  const std::uint64_t size = bytes.size();
  return open_source(std::make_unique<MemorySource>(std::move(bytes)), name, size,
                     [&](const Backend& b) { return b.read_memory(*keep, name); });
}

const std::vector<std::string>& Reader::notes() const {
  static const std::vector<std::string> none;
  return none;
}

const std::vector<std::string>& Reader::warnings() const {
  static const std::vector<std::string> none;
  return none;
}

bool Reader::keeps(std::string_view column) const {
  // (Positions and ids always: the box and dimension may come from the positions, and a frame's
  // identity for a statistic's part record is its ids and positions.)
  if (selection_.empty() || column == "x" || column == "y" || column == "z" || column == "id") return true;
  return std::find(selection_.begin(), selection_.end(), column) != selection_.end();
}

bool Reader::next(Frame& frame) {
  const std::int64_t index = frames_;
  stepless_ = false;
  if (!read_next(frame)) return false;
  ++frames_;
  if (stepless_) frame.step = index;
  try {
    check_frame_header(frame);
    if (format() != Format::Table) check_positions(frame);  // (a table's rows are not grains)
    dimension_check_.check(frame);
  } catch (const Error& e) {
    throw Error(name() + ": frame " + std::to_string(index) + ": " + e.what());
  }
  return true;
}

bool Reader::skip() {
  if (!skip_next()) return false;
  ++frames_;
  return true;
}

void Writer::check(const Frame& frame) const {
  check_frame(frame);
  int first = 0;
  if (!dim_.compare_exchange_strong(first, frame.dim) && first != frame.dim) {
    throw Error("a " + std::to_string(frame.dim) + "D frame after " + std::to_string(first) +
                "D ones: a file holds frames of one dimension");
  }
}

void Writer::write(const Frame& frame) {
  check(frame);
  write_next(frame);
}

bool Writer::encode(const Frame& frame, std::int64_t index, std::string& out) const {
  check(frame);
  return encode_next(frame, index, out);
}

bool Writer::encode_next(const Frame&, std::int64_t, std::string&) const { return false; }

void Writer::put(std::string_view) { throw Error("this format lays out no frames apart from writing them"); }

std::unique_ptr<Writer> open_writer(const std::string& path, Format format) {
  const Backend& b = backend(format);
  if (!b.write) throw Error(std::string(b.why_not_written));
  return b.write(path);
}

}  // namespace kin::formats

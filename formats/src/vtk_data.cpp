#include "vtk_data.hpp"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <type_traits>
#include <vector>

#include "kin/error.hpp"
#include "kin/number_format.hpp"

namespace kin::formats::vtk {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

struct Type {
  int size;
  bool integer, is_signed, is_float32;
};

Type type_of(const std::string& name, const std::string& where) {
  static const std::pair<const char*, Type> kTypes[] = {
      {"Int8", {1, true, true, false}},     {"UInt8", {1, true, false, false}},  {"Int16", {2, true, true, false}},
      {"UInt16", {2, true, false, false}},  {"Int32", {4, true, true, false}},   {"UInt32", {4, true, false, false}},
      {"Int64", {8, true, true, false}},    {"UInt64", {8, true, false, false}}, {"Float32", {4, false, true, true}},
      {"Float64", {8, false, true, false}}, {"Char", {1, true, true, false}},    {"UChar", {1, true, false, false}},
  };
  for (const auto& [n, t] : kTypes) {
    if (name == n) return t;
  }
  throw Error(where + ": DataArray type '" + printable(name) + "' is not one kin reads");
}

// An unsigned little- or big-endian word of `size` bytes at p.
std::uint64_t word(const unsigned char* p, int size, bool little) {
  std::uint64_t v = 0;
  for (int k = 0; k < size; ++k) v |= static_cast<std::uint64_t>(p[little ? k : size - 1 - k]) << (8 * k);
  return v;
}

// Values of type t from count elements at p. Elements of the host's byte order are copied as
// they are (memcpy per element: the compiler makes it one load); others assembled byte by byte.
template <class T>
void copy_elements(const unsigned char* p, std::size_t count, bool swap, T* out) {
  if (!swap) {
    for (std::size_t i = 0; i < count; ++i) std::memcpy(&out[i], p + i * sizeof(T), sizeof(T));
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    unsigned char b[sizeof(T)];
    for (std::size_t k = 0; k < sizeof(T); ++k) b[k] = p[i * sizeof(T) + sizeof(T) - 1 - k];
    std::memcpy(&out[i], b, sizeof(T));
  }
}

template <class T, class Out>
void widen(const unsigned char* p, std::size_t count, bool swap, std::vector<Out>& out) {
  out.resize(count);
  if constexpr (std::is_same_v<T, Out>) {
    copy_elements(p, count, swap, out.data());
  } else {
    std::vector<T> narrow(count);
    copy_elements(p, count, swap, narrow.data());
    std::copy(narrow.begin(), narrow.end(), out.begin());
  }
}

void convert(const unsigned char* p, std::size_t count, const Type& t, bool little, Values& out) {
  out.integer = t.integer;
  out.float32 = t.is_float32;
  const bool swap = little != (std::endian::native == std::endian::little);
  if (!t.integer) {
    if (t.size == 8) widen<double>(p, count, swap, out.reals);
    if (t.size == 4) widen<float>(p, count, swap, out.reals);
    return;
  }
  if (t.size == 8) {
    // UInt64 past INT64_MAX wraps, as a cast does: ids and counts never reach it.
    widen<std::int64_t>(p, count, swap, out.integers);
  } else if (t.size == 4) {
    t.is_signed ? widen<std::int32_t>(p, count, swap, out.integers)
                : widen<std::uint32_t>(p, count, swap, out.integers);
  } else if (t.size == 2) {
    t.is_signed ? widen<std::int16_t>(p, count, swap, out.integers)
                : widen<std::uint16_t>(p, count, swap, out.integers);
  } else {
    t.is_signed ? widen<std::int8_t>(p, count, swap, out.integers) : widen<std::uint8_t>(p, count, swap, out.integers);
  }
}

// The data bytes of one binary block (header, then data), decompressed when the file says.
// `consumed` gets the bytes of `block` the data took (its headers included).
std::string block_data(std::string_view block, const Layout& layout, std::size_t want, const std::string& where,
                       std::size_t& consumed) {
  const auto* p = reinterpret_cast<const unsigned char*>(block.data());
  const std::size_t h = static_cast<std::size_t>(layout.header_bytes);
  if (!layout.zlib) {
    if (block.size() < h) throw Error(where + ": binary data cut short (no header)");
    const std::uint64_t n = word(p, layout.header_bytes, layout.little_endian);
    if (n != want) {
      throw Error(where + ": binary data holds " + std::to_string(n) + " bytes, the array needs " +
                  std::to_string(want));
    }
    if (block.size() - h < want) throw Error(where + ": binary data cut short");
    consumed = h + want;
    return std::string(block.substr(h, want));
  }
  if (block.size() < 3 * h) throw Error(where + ": compressed data cut short (no header)");
  const std::uint64_t blocks = word(p, layout.header_bytes, layout.little_endian);
  const std::uint64_t size = word(p + h, layout.header_bytes, layout.little_endian);
  const std::uint64_t last = word(p + 2 * h, layout.header_bytes, layout.little_endian);
  if (blocks > (block.size() - 3 * h) / h) throw Error(where + ": compressed data header is corrupt (block count)");
  const std::uint64_t total = blocks == 0 ? 0 : (blocks - 1) * size + (last == 0 ? size : last);
  if (total != want) {
    throw Error(where + ": compressed data holds " + std::to_string(total) + " bytes, the array needs " +
                std::to_string(want));
  }
  // Where each block's compressed bytes are and where it inflates to, checked first; then the
  // blocks (VTK compresses each 32 KiB on its own) inflated in parallel into one buffer sized
  // once (a 10^5-particle .vtu series read 1.4x faster on two threads than on one).
  struct Piece {
    std::size_t from, compressed, to, size;
  };
  std::vector<Piece> pieces(blocks);
  std::size_t at = 3 * h + blocks * h, filled = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = word(p + 3 * h + b * h, layout.header_bytes, layout.little_endian);
    if (csize > block.size() - std::min(at, block.size())) throw Error(where + ": compressed data cut short");
    const std::uint64_t usize = b + 1 == blocks && last != 0 ? last : size;
    if (usize > want - filled) throw Error(where + ": compressed data header is corrupt (block sizes)");
    pieces[b] = {at, csize, filled, usize};
    at += csize;
    filled += usize;
  }
  std::string out(want, '\0');
  std::int64_t bad = -1;  // the first corrupt block, if any
#pragma omp parallel for schedule(dynamic, 8) if (blocks >= 16)
  for (std::int64_t b = 0; b < static_cast<std::int64_t>(blocks); ++b) {
    const Piece& piece = pieces[static_cast<std::size_t>(b)];
    uLongf got = static_cast<uLongf>(piece.size);
    const int status = uncompress(reinterpret_cast<Bytef*>(out.data() + piece.to), &got, p + piece.from,
                                  static_cast<uLong>(piece.compressed));
    if (status != Z_OK || got != piece.size) {
#pragma omp critical(vtk_bad_block)
      bad = bad < 0 ? b : std::min(bad, b);
    }
  }
  if (bad >= 0) {
    throw Error(where + ": zlib data is corrupt (block " + std::to_string(bad + 1) + " of " + std::to_string(blocks) +
                ")");
  }
  consumed = at;
  return out;
}

}  // namespace

std::string base64_encode(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
    for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
  }
  if (i < bytes.size()) {
    const std::uint32_t v = (p[i] << 16) | (i + 1 < bytes.size() ? p[i + 1] << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string base64_decode(std::string_view text, const std::string& where) {
  std::string out;
  out.reserve(text.size() / 4 * 3);
  int quantum[4];
  int filled = 0;
  for (const char c : text) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    quantum[filled++] = c == '=' ? -2 : sextet(c);
    if (quantum[filled - 1] == -1) throw Error(where + ": bad base64 character '" + printable({&c, 1}) + "'");
    if (filled < 4) continue;
    filled = 0;
    if (quantum[0] < 0 || quantum[1] < 0 || (quantum[2] < 0 && quantum[3] >= 0)) {
      throw Error(where + ": bad base64 padding");
    }
    const std::uint32_t v =
        (quantum[0] << 18) | (quantum[1] << 12) | (std::max(quantum[2], 0) << 6) | std::max(quantum[3], 0);
    out += static_cast<char>((v >> 16) & 0xff);
    if (quantum[2] >= 0) out += static_cast<char>((v >> 8) & 0xff);
    if (quantum[2] >= 0 && quantum[3] >= 0) out += static_cast<char>(v & 0xff);
  }
  if (filled != 0) throw Error(where + ": base64 data cut short");
  return out;
}

std::string encode_block(const void* data, std::size_t bytes) {
  std::string block(8 + bytes, '\0');
  for (int k = 0; k < 8; ++k) block[k] = static_cast<char>((static_cast<std::uint64_t>(bytes) >> (8 * k)) & 0xff);
  std::memcpy(block.data() + 8, data, bytes);
  return base64_encode(block);
}

Values decode(const ArrayInfo& info, const Layout& layout, std::string_view text, std::string_view appended,
              bool appended_base64, std::size_t next_offset, std::size_t count, const std::string& where) {
  const std::string at = where + ": DataArray '" + printable(info.name) + "'";
  const Type t = type_of(info.type, at);
  Values out;
  out.integer = t.integer;
  out.float32 = t.is_float32;
  const std::size_t want = count * static_cast<std::size_t>(t.size);
  if (info.format == "ascii") {
    // Each value takes a character and a separator: a count the text cannot hold is refused
    // before the values are reserved (NumberOfPoints="1000000000" in a file of a few kB).
    if (count > text.size() / 2 + 1) {
      throw Error(at + " has at most " + std::to_string(text.size() / 2 + 1) + " values in its " +
                  std::to_string(text.size()) + " bytes of text, " + std::to_string(count) + " expected");
    }
    std::size_t got = 0;
    std::size_t i = 0;
    if (t.integer) out.integers.reserve(count);
    if (!t.integer) out.reals.reserve(count);
    while (i < text.size()) {
      while (i < text.size() && std::string_view(" \t\r\n").find(text[i]) != std::string_view::npos) ++i;
      if (i == text.size()) break;
      std::size_t j = i;
      while (j < text.size() && std::string_view(" \t\r\n").find(text[j]) == std::string_view::npos) ++j;
      const auto token = text.substr(i, j - i);
      if (got == count) throw Error(at + " has more than the " + std::to_string(count) + " values it should");
      if (t.integer) {
        const auto v = parse_int(token);
        if (!v) throw Error(at + ": '" + printable(token) + "' is not an integer");
        out.integers.push_back(*v);
      } else {
        const auto v = parse_double(token);
        if (!v) throw Error(at + ": '" + printable(token) + "' is not a number");
        out.reals.push_back(*v);
      }
      ++got;
      i = j;
    }
    if (got != count)
      throw Error(at + " has " + std::to_string(got) + " values, " + std::to_string(count) + " expected");
    return out;
  }
  std::string bytes;
  if (info.format == "binary") {
    std::size_t consumed = 0;
    bytes = block_data(base64_decode(text, at), layout, want, at, consumed);
  } else if (info.format == "appended") {
    if (info.offset > appended.size())
      throw Error(at + ": offset " + std::to_string(info.offset) + " is past the data");
    const std::size_t end = std::min(std::max(next_offset, info.offset), appended.size());
    const auto piece = appended.substr(info.offset, appended_base64 ? end - info.offset : std::string_view::npos);
    std::size_t consumed = 0;
    bytes =
        block_data(appended_base64 ? std::string_view(base64_decode(piece, at)) : piece, layout, want, at, consumed);
    if (!appended_base64) {
      // Raw blocks lie end to end: each must end where the next array starts (or, the last,
      // before the closing tag). A header_type that is not the writer's (UInt32 read over
      // UInt64 sizes) still finds a plausible size in the low bytes, and reads garbage.
      const bool last = next_offset <= info.offset || next_offset >= appended.size();
      const std::string_view rest = piece.substr(std::min(consumed, piece.size()));
      const bool fits = last ? rest.substr(0, rest.find('<')).find_first_not_of(" \t\r\n") == std::string_view::npos
                             : consumed == next_offset - info.offset;
      if (!fits) {
        throw Error(at + ": its block of " + std::to_string(consumed) + " bytes does not end where " +
                    (last ? std::string("the appended data does")
                          : "the next array starts (offset " + std::to_string(next_offset) + ")") +
                    ": offsets and block sizes do not add up (is header_type the writer's?)");
      }
    }
  } else {
    throw Error(at + ": format '" + printable(info.format) + "' is not ascii, binary or appended");
  }
  convert(reinterpret_cast<const unsigned char*>(bytes.data()), count, t, layout.little_endian, out);
  return out;
}

}  // namespace kin::formats::vtk

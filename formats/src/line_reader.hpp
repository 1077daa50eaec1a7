#pragma once
// Buffered line reader over a ByteSource: big blocks in, string_view lines out, line numbers
// for messages. Memory is one block plus the longest line.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "byte_source.hpp"

namespace kin::formats {

// The longest line read (an extended XYZ comment line, a table row): past it, an error.
inline constexpr std::size_t kMaxLine = std::size_t{16} << 20;

class LineReader {
 public:
  LineReader(std::unique_ptr<ByteSource> source, std::string name);

  // The next line without its '\n' (a trailing '\r' is dropped too). Returns false at the end
  // of input. The view stays valid until the next call.
  bool next(std::string_view& line);
  // The next line without reading it (false at the end of input); valid until the next call.
  bool peek(std::string_view& line);
  // Reads the next line, or throws "name:line: expected <what>, found end of input".
  std::string_view expect(std::string_view what);
  // Up to max complete lines, as many as the buffer holds (reading more only when it holds
  // none); the views stay valid until the next call. Empty at end of input. first_line is set
  // to the number of the first one.
  const std::vector<std::string_view>& next_batch(std::size_t max, std::int64_t& first_line);
  // Skips n lines quickly; throws like expect() when the input ends first.
  void skip_lines(std::int64_t n, std::string_view what);
  // At the start of the input, passes over a UTF-8 byte order mark (EF BB BF) if there is one.
  void skip_byte_order_mark();

  // A last line without its '\n' is an error naming it, not a complete line: for formats whose
  // writers end every line (LAMMPS's dump, extended XYZ), where such a line is a file cut in
  // the middle of a number (`head -c -10 run.dump`).
  void require_final_newline() { final_newline_ = true; }

  std::int64_t line_number() const { return line_; }
  const std::string& name() const { return name_; }
  // Throws kin::Error "name:line: message" for the current line, or for the given one.
  [[noreturn]] void fail(std::string_view message) const;
  [[noreturn]] void fail_at(std::int64_t line, std::string_view message) const;

 private:
  bool fill();  // moves the unread tail to the front and reads more; false at end of input
  std::unique_ptr<ByteSource> source_;
  std::string name_;
  // Not a vector: its zeroing of the block was most of the time a small table took to read
  // (a 1 MiB block is 256 pages each faulted in by the zeroing; read() faults in only those
  // the input fills).
  std::unique_ptr<char[]> buf_;
  std::size_t capacity_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  bool eof_ = false;
  bool final_newline_ = false;
  std::int64_t line_ = 0;
  std::vector<std::string_view> batch_;  // kept: a batch of lines is as long as a frame
};

// Whitespace-separated fields of a line.
class Fields {
 public:
  explicit Fields(std::string_view line) : p_(line.data()), end_(line.data() + line.size()) {}
  bool next(std::string_view& field) {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t')) ++p_;
    if (p_ == end_) return false;
    const char* start = p_;
    while (p_ < end_ && *p_ != ' ' && *p_ != '\t') ++p_;
    field = std::string_view(start, static_cast<std::size_t>(p_ - start));
    return true;
  }

 private:
  const char* p_;
  const char* end_;
};

std::vector<std::string_view> split_fields(std::string_view line);
std::string_view trim(std::string_view s);

}  // namespace kin::formats

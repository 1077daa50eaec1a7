#include "line_reader.hpp"

#include <cstring>

#include "kin/error.hpp"

namespace kin::formats {

namespace {
constexpr std::size_t kBlock = 1 << 20;
}

static_assert(kMaxLine % kBlock == 0 && ((kMaxLine / kBlock) & (kMaxLine / kBlock - 1)) == 0,
              "the buffer doubles from kBlock: kMaxLine is where it stops");

LineReader::LineReader(std::unique_ptr<ByteSource> source, std::string name)
    : source_(std::move(source)),
      name_(std::move(name)),
      buf_(std::make_unique_for_overwrite<char[]>(kBlock)),
      capacity_(kBlock) {}

bool LineReader::fill() {
  if (eof_) return false;
  if (pos_ > 0) {
    std::memmove(buf_.get(), buf_.get() + pos_, end_ - pos_);
    end_ -= pos_;
    pos_ = 0;
  }
  if (end_ == capacity_ && capacity_ >= kMaxLine) {
    // A 200 MB extended XYZ comment line took 800 MB (the buffer, the line, its key=values).
    fail_at(line_ + 1, "a line longer than " + std::to_string(kMaxLine >> 20) +
                           " MiB: no line of a trajectory or table is that long (a binary file?)");
  }
  if (end_ == capacity_) {  // a line longer than the block
    auto bigger = std::make_unique_for_overwrite<char[]>(2 * capacity_);
    std::memcpy(bigger.get(), buf_.get(), end_);
    buf_ = std::move(bigger);
    capacity_ *= 2;
  }
  const std::size_t got = source_->read(buf_.get() + end_, capacity_ - end_);
  if (got == 0) {
    eof_ = true;
    return false;
  }
  end_ += got;
  return true;
}

bool LineReader::next(std::string_view& line) {
  std::size_t scanned = pos_;
  for (;;) {
    const void* nl = std::memchr(buf_.get() + scanned, '\n', end_ - scanned);
    if (nl != nullptr) {
      const auto at = static_cast<std::size_t>(static_cast<const char*>(nl) - buf_.get());
      std::size_t len = at - pos_;
      if (len > 0 && buf_[at - 1] == '\r') --len;
      line = std::string_view(buf_.get() + pos_, len);
      pos_ = at + 1;
      ++line_;
      return true;
    }
    const std::size_t offset = end_ - pos_;  // bytes already scanned, relative to pos_
    if (!fill()) {
      if (pos_ == end_) return false;
      // Last line without a newline.
      if (final_newline_) {
        fail_at(line_ + 1, "the last line has no newline: the file was cut short (a whole file ends each line)");
      }
      std::size_t len = end_ - pos_;
      if (buf_[end_ - 1] == '\r') --len;
      line = std::string_view(buf_.get() + pos_, len);
      pos_ = end_;
      ++line_;
      return true;
    }
    scanned = pos_ + offset;
  }
}

bool LineReader::peek(std::string_view& line) {
  const std::int64_t number = line_;
  if (!next(line)) return false;
  // next() left the line in the buffer (fill() may have moved it to the front): step back to it.
  pos_ = static_cast<std::size_t>(line.data() - buf_.get());
  line_ = number;
  return true;
}

std::string_view LineReader::expect(std::string_view what) {
  std::string_view line;
  if (!next(line)) {
    throw Error(name_ + ":" + std::to_string(line_ + 1) + ": expected " + std::string(what) +
                ", found end of input (truncated file?)");
  }
  return line;
}

void LineReader::skip_byte_order_mark() {
  constexpr std::string_view kMark = "\xEF\xBB\xBF";
  std::string_view line;
  if (line_ == 0 && pos_ == 0 && peek(line) && line.starts_with(kMark)) pos_ += kMark.size();
}

void LineReader::skip_lines(std::int64_t n, std::string_view what) {
  std::string_view line;
  for (std::int64_t i = 0; i < n; ++i) {
    if (!next(line)) {
      throw Error(name_ + ":" + std::to_string(line_ + 1) + ": expected " + std::string(what) + " (" +
                  std::to_string(n - i) + " more lines), found end of input (truncated file?)");
    }
  }
}

void LineReader::fail(std::string_view message) const { fail_at(line_, message); }

void LineReader::fail_at(std::int64_t line, std::string_view message) const {
  throw Error(name_ + ":" + std::to_string(line) + ": " + std::string(message));
}

const std::vector<std::string_view>& LineReader::next_batch(std::size_t max, std::int64_t& first_line) {
  auto& lines = batch_;
  lines.clear();
  first_line = line_ + 1;
  std::string_view line;
  // The first line may need a refill; the rest are taken only from what the buffer holds, so
  // that no refill moves the bytes the earlier views point into.
  if (max == 0 || !next(line)) return lines;
  lines.push_back(line);
  while (lines.size() < max) {
    const void* nl = std::memchr(buf_.get() + pos_, '\n', end_ - pos_);
    if (nl == nullptr) break;
    const auto at = static_cast<std::size_t>(static_cast<const char*>(nl) - buf_.get());
    std::size_t len = at - pos_;
    if (len > 0 && buf_[at - 1] == '\r') --len;
    lines.emplace_back(buf_.get() + pos_, len);
    pos_ = at + 1;
    ++line_;
  }
  return lines;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  Fields f(line);
  std::string_view field;
  while (f.next(field)) out.push_back(field);
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace kin::formats

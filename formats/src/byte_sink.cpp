#include "byte_sink.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "kin/error.hpp"
#include "pipe_buffer.hpp"

namespace kin::formats {

namespace {
constexpr std::size_t kFlushAt = 1 << 20;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

FdSink::FdSink(const AtomicFile& file, std::string name) : name_(std::move(name)) {
  fd_ = file.open_for_writing();
  widen_pipe(fd_);
  owned_ = file.descriptor() < 0;
  buf_.reserve(kFlushAt + (1 << 16));
}

FdSink::~FdSink() {
  if (owned_ && fd_ >= 0) ::close(fd_);
}

void FdSink::flush() {
  write_all(buf_);
  buf_.clear();
}

void FdSink::write_all(std::string_view bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t w = ::write(fd_, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw FileError(name_ + ": write error: " + std::strerror(errno));
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
}

void FdSink::write(std::string_view bytes) {
  if (bytes.size() >= kFlushAt / 8) {  // a big piece goes out as it is, after what is buffered
    flush();
    write_all(bytes);
    return;
  }
  buf_.append(bytes);
  if (buf_.size() >= kFlushAt) flush();
}

void FdSink::finish() {
  flush();
  if (owned_) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw FileError(name_ + ": write error on close: " + std::strerror(errno));
  }
}

GzipSink::GzipSink(std::unique_ptr<ByteSink> inner, std::string name)
    : inner_(std::move(inner)), name_(std::move(name)), out_(1 << 18) {
  if (deflateInit2(&z_, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw Error(name_ + ": cannot initialise zlib");
  }
}

GzipSink::~GzipSink() { deflateEnd(&z_); }

void GzipSink::pump(int flush) {
  do {
    z_.next_out = reinterpret_cast<Bytef*>(out_.data());
    z_.avail_out = static_cast<uInt>(out_.size());
    const int rc = deflate(&z_, flush);
    if (rc == Z_STREAM_ERROR) throw Error(name_ + ": gzip compression failed");
    inner_->write(std::string_view(out_.data(), out_.size() - z_.avail_out));
  } while (z_.avail_out == 0);
}

void GzipSink::write(std::string_view bytes) {
  z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z_.avail_in = static_cast<uInt>(bytes.size());
  pump(Z_NO_FLUSH);
}

void GzipSink::finish() {
  z_.avail_in = 0;
  pump(Z_FINISH);
  inner_->finish();
}

TextOutput::TextOutput(const std::string& path) : file_(std::make_unique<AtomicFile>(path)) {
  const std::string name = path == "-" ? "stdout" : path;
  auto fd_sink = std::make_unique<FdSink>(*file_, name);
  descriptor_ = fd_sink->descriptor();
  sink_ = std::move(fd_sink);
  if (ends_with(path, ".gz")) sink_ = std::make_unique<GzipSink>(std::move(sink_), name);
}

bool TextOutput::terminal() const { return ::isatty(descriptor_) == 1; }

void TextOutput::close() {
  sink_->finish();
  file_->commit();
}

}  // namespace kin::formats

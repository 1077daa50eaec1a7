#include "byte_source.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "kin/error.hpp"
#include "pipe_buffer.hpp"

namespace kin::formats {

FdSource::FdSource(const std::string& path) : name_(path) {
  if (path == "-") {
    fd_ = 0;
    widen_pipe(fd_);
    return;
  }
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw FileError(path + ": cannot open: " + std::strerror(errno));
  owned_ = true;
}

FdSource::~FdSource() {
  if (owned_) ::close(fd_);
}

std::size_t FdSource::read(char* buf, std::size_t n) {
  for (;;) {
    const ssize_t r = ::read(fd_, buf, n);
    if (r >= 0) return static_cast<std::size_t>(r);
    if (errno == EINTR) continue;
    throw FileError(name_ + ": read error: " + std::strerror(errno));
  }
}

std::size_t MemorySource::read(char* buf, std::size_t n) {
  const std::size_t k = std::min(n, bytes_.size() - pos_);
  std::memcpy(buf, bytes_.data() + pos_, k);
  pos_ += k;
  return k;
}

std::size_t PrefixedSource::read(char* buf, std::size_t n) {
  if (pos_ < prefix_.size()) {
    const std::size_t k = std::min(n, prefix_.size() - pos_);
    std::memcpy(buf, prefix_.data() + pos_, k);
    pos_ += k;
    return k;
  }
  return inner_->read(buf, n);
}

GzipSource::GzipSource(std::unique_ptr<ByteSource> inner, std::string name)
    : inner_(std::move(inner)), name_(std::move(name)), in_(1 << 18) {
  // 15 + 16: gzip wrapper only, so a raw zlib stream is not mistaken for one.
  if (inflateInit2(&z_, 15 + 16) != Z_OK) throw Error(name_ + ": cannot initialise zlib");
}

GzipSource::~GzipSource() { inflateEnd(&z_); }

std::size_t GzipSource::read(char* buf, std::size_t n) {
  if (done_ || n == 0) return 0;
  z_.next_out = reinterpret_cast<Bytef*>(buf);
  z_.avail_out = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
  while (z_.avail_out > 0) {
    if (z_.avail_in == 0 && !eof_in_) {
      const std::size_t got = inner_->read(in_.data(), in_.size());
      if (got == 0) {
        eof_in_ = true;
      } else {
        z_.next_in = reinterpret_cast<Bytef*>(in_.data());
        z_.avail_in = static_cast<uInt>(got);
      }
    }
    if (z_.avail_in == 0 && eof_in_) {
      // Input ended: clean only if the last member was complete (tracked below).
      throw Error(name_ + ": gzip stream is truncated");
    }
    const int rc = inflate(&z_, Z_NO_FLUSH);
    if (rc == Z_STREAM_END) {
      // A gzip file may hold several members; look for another one.
      if (z_.avail_in == 0 && !eof_in_) {
        const std::size_t got = inner_->read(in_.data(), in_.size());
        if (got == 0) eof_in_ = true;
        z_.next_in = reinterpret_cast<Bytef*>(in_.data());
        z_.avail_in = static_cast<uInt>(got);
      }
      if (z_.avail_in == 0) {
        done_ = true;
        break;
      }
      inflateReset(&z_);
      continue;
    }
    if (rc != Z_OK && rc != Z_BUF_ERROR) {
      throw Error(name_ + ": corrupt gzip data" + (z_.msg ? std::string(": ") + z_.msg : ""));
    }
    if (z_.avail_out < n && z_.avail_in == 0 && !eof_in_) break;  // give what we have
  }
  return n - z_.avail_out;
}

std::string read_prefix(ByteSource& src, std::size_t n) {
  std::string s(n, '\0');
  std::size_t got = 0;
  while (got < n) {
    const std::size_t r = src.read(s.data() + got, n - got);
    if (r == 0) break;
    got += r;
  }
  s.resize(got);
  return s;
}

}  // namespace kin::formats

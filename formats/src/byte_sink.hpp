#pragma once
// Output: a buffered sink over the file an AtomicFile names, optionally gzip-compressed.
#include <zlib.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "atomic_file.hpp"

namespace kin::formats {

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(std::string_view bytes) = 0;
  // Flushes everything; throws kin::Error on failure. Called once.
  virtual void finish() = 0;
};

class FdSink : public ByteSink {
 public:
  // Writes to what `file` opens (its temporary, the path written through, or the descriptor
  // it names); `name` is used in messages.
  FdSink(const AtomicFile& file, std::string name);
  ~FdSink() override;
  FdSink(const FdSink&) = delete;
  FdSink& operator=(const FdSink&) = delete;
  void write(std::string_view bytes) override;
  void finish() override;
  int descriptor() const { return fd_; }

 private:
  void flush();
  void write_all(std::string_view bytes);
  int fd_ = -1;
  bool owned_ = false;
  std::string name_;
  std::string buf_;
};

class GzipSink : public ByteSink {
 public:
  GzipSink(std::unique_ptr<ByteSink> inner, std::string name);
  ~GzipSink() override;
  GzipSink(const GzipSink&) = delete;
  GzipSink& operator=(const GzipSink&) = delete;
  void write(std::string_view bytes) override;
  void finish() override;

 private:
  void pump(int flush);
  std::unique_ptr<ByteSink> inner_;
  std::string name_;
  z_stream z_{};
  std::vector<char> out_;
};

// A text output (an atomic file, "-" for stdout, gzip'ed for ".gz") for the text writers.
class TextOutput {
 public:
  explicit TextOutput(const std::string& path);
  void write(std::string_view bytes) { sink_->write(bytes); }
  void close();
  bool direct() const { return file_->direct(); }
  // Whether what is written reaches a terminal: asked of the descriptor written to, whatever
  // names it ("-", /dev/stdout, /dev/fd/1, /proc/self/fd/1, /dev/tty).
  bool terminal() const;

 private:
  std::unique_ptr<AtomicFile> file_;
  std::unique_ptr<ByteSink> sink_;
  int descriptor_ = -1;  // the one the FdSink writes
};

bool ends_with(std::string_view s, std::string_view suffix);

}  // namespace kin::formats

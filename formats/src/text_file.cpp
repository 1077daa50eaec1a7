// The public face of the text output the writers use (TextFile, write_file_atomically).
#include <signal.h>

#include <cerrno>
#include <filesystem>

#include "byte_sink.hpp"
#include "kin/formats/format.hpp"
#include "kin/number_format.hpp"

namespace kin::formats {

struct TextFile::Impl {
  explicit Impl(const std::string& path) : out(path) {}
  TextOutput out;
};

TextFile::TextFile(const std::string& path) : impl_(std::make_unique<Impl>(path)) {}

TextFile::~TextFile() = default;
TextFile::TextFile(TextFile&&) noexcept = default;
TextFile& TextFile::operator=(TextFile&&) noexcept = default;

bool TextFile::direct() const { return impl_->out.direct(); }

void TextFile::write(std::string_view bytes) { impl_->out.write(bytes); }

void TextFile::close() { impl_->out.close(); }

void write_file_atomically(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  FdSink sink(file, path);
  sink.write(bytes);
  sink.finish();
  file.commit();
}

void remove_stale_temporaries(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::exists(path, ec) ? fs::canonical(path, ec) : fs::path(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string prefix(".");  // built in steps: GCC 12 warns (-Wrestrict) on "." + name + ".tmp"
  prefix += target.filename().string();
  prefix += ".tmp";
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    // ".NAME.tmpPID", or ".NAME.tmpPID.K" for the K-th file of one output (VTK pieces).
    std::string_view rest = std::string_view(name).substr(prefix.size());
    rest = rest.substr(0, rest.find('.'));
    const auto pid = parse_int(rest);
    // A process that is still running (or that we may not signal) keeps its file.
    if (!pid || *pid <= 0 || ::kill(static_cast<pid_t>(*pid), 0) == 0 || errno != ESRCH) continue;
    fs::remove(entry.path(), ec);
  }
}

}  // namespace kin::formats

#include "atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "output_stage_hold.hpp"
#include "temporaries.hpp"

namespace kin::formats {

int own_descriptor(const std::string& path) {
  if (path == "-" || path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  if (path == "/dev/stdin") return 0;
  std::string own_proc = "/proc/";  // built in steps: GCC 12 warns (-Wrestrict) on "/proc/" + pid + "/fd/"
  own_proc += std::to_string(::getpid());
  own_proc += "/fd/";
  for (const std::string_view prefix :
       {std::string_view("/dev/fd/"), std::string_view("/proc/self/fd/"), std::string_view(own_proc)}) {
    if (path.compare(0, prefix.size(), prefix) != 0) continue;
    const auto n = parse_int(std::string_view(path).substr(prefix.size()));
    if (n && *n >= 0 && *n <= 1 << 30) return static_cast<int>(*n);
  }
  return -1;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  descriptor_ = own_descriptor(path_);
  if (descriptor_ >= 0) {
    // Reopening the name would truncate what `>> log` or `{ echo H; ...; } > g` wrote before.
    if (::fcntl(descriptor_, F_GETFL) < 0) {
      throw Error(path_ + ": descriptor " + std::to_string(descriptor_) + " is not open");
    }
    kind_ = path_ == "-" ? "stdout" : "the tool's own descriptor " + std::to_string(descriptor_);
    return;
  }
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw Error(path_ + ": is a directory");
    kind_ = S_ISFIFO(st.st_mode)   ? "a FIFO or pipe"
            : S_ISCHR(st.st_mode)  ? "a character device"
            : S_ISBLK(st.st_mode)  ? "a block device"
            : S_ISSOCK(st.st_mode) ? "a socket"
                                   : "not a regular file";
    return;  // written straight through
  }
  struct stat link {};
  if (::lstat(path_.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    // Replace the file the link points to; a dangling link is written through (creating it).
    char* target = ::realpath(path_.c_str(), nullptr);
    if (target == nullptr) {
      kind_ = "a dangling symlink";
      return;
    }
    path_ = target;
    std::free(target);
  }
  if (::stat(path_.c_str(), &st) == 0) {
    // Renaming over needs only the folder's permission: a file `>` could not write stays.
    if (::faccessat(AT_FDCWD, path_.c_str(), W_OK, AT_EACCESS) != 0) {
      throw FileError(path_ + ": cannot replace it: " + std::strerror(errno));
    }
    replaces_ = true;
    mode_ = st.st_mode & 07777;
    uid_ = st.st_uid;
    gid_ = st.st_gid;
  }
  const auto slash = path_.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path_.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path_ : path_.substr(slash + 1);
  temp_ = dir;
  temp_ += '.';
  temp_ += base;
  temp_ += ".tmp";
  temp_ += std::to_string(::getpid());
  // Several files of one output (VTK pieces) are pending at once: each its own temporary.
  static std::atomic<int> serial = 0;
  if (const int k = serial++; k > 0) {
    temp_ += '.';
    temp_ += std::to_string(k);
  }
  register_temporary(temp_);
}

AtomicFile::~AtomicFile() {
  if (temp_.empty() || held_) return;  // a held temporary is the stage's
  if (!committed_) ::unlink(temp_.c_str());
  unregister_temporary(temp_);
}

int AtomicFile::open_for_writing() const {
  if (descriptor_ >= 0) return descriptor_;
  const int fd = ::open(temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw FileError(path_ + ": cannot create: " + std::strerror(errno));
  if (replaces_) {
    // The umask shaped the new file's mode; the file it replaces decides. Only root can give a
    // file away, and a failure there leaves the file the writer's: not worth failing the run.
    if (::geteuid() == 0 && ::fchown(fd, uid_, gid_) != 0) {
    }
    if (::fchmod(fd, mode_) != 0) {
      const int e = errno;
      ::close(fd);
      throw FileError(path_ + ": cannot keep its mode: " + std::strerror(e));
    }
  }
  return fd;
}

void AtomicFile::carry_over_mode() const {
  if (!replaces_) return;
  if (::geteuid() == 0 && ::chown(temp_.c_str(), uid_, gid_) != 0) {
  }
  if (::chmod(temp_.c_str(), mode_) != 0) throw FileError(path_ + ": cannot keep its mode: " + std::strerror(errno));
}

void AtomicFile::commit() {
  if (temp_.empty()) return;
  if (hold_file(temp_, path_)) {  // an OutputStage puts it in place with the run's other outputs
    held_ = committed_ = true;
    return;
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    throw FileError(path_ + ": cannot rename into place: " + std::strerror(errno));
  }
  committed_ = true;
}

}  // namespace kin::formats

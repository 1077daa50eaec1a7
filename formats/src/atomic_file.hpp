#pragma once
// Where a written file goes (DESIGN.md, "Errors and data"): whole or not at all for a regular
// file, straight through for what is not one, and the tool's own descriptor for the names of
// its descriptors.
#include <sys/types.h>

#include <string>

namespace kin::formats {

// A regular file (or a new name) is written under a temporary name in the same folder,
// registered for removal on a signal (remove_temporaries_on_signals), and renamed into place by
// commit() (or, while an OutputStage lives, by the stage's commit, with the run's other
// outputs); destroyed uncommitted, the temporary is removed. The replacement keeps the mode
// (and, for root, the owner) of the file it replaces; a file the user may not write is refused,
// as the shell's `>` would refuse it. A symlink is followed: its target is replaced and the link
// kept. Anything else that exists (a device, a FIFO, the pipe of a shell's >(...)) is written
// straight through: renaming onto it would replace it. "-", /dev/stdout, /dev/stderr,
// /dev/fd/N and /proc/self/fd/N are the tool's own descriptor N, written as inherited (its
// offset and O_APPEND kept, never reopened, truncated or renamed over: `>> log` appends).
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  // What to open for writing: the temporary, or the path itself when written through.
  const std::string& temp_path() const { return temp_.empty() ? path_ : temp_; }
  const std::string& path() const { return path_; }
  // Whether the output is written straight through (not a regular file replaced whole).
  bool direct() const { return temp_.empty(); }
  // The inherited descriptor the path names, or -1.
  int descriptor() const { return descriptor_; }
  // What the path is when direct() ("a FIFO", "the tool's own descriptor 1", ...), for messages.
  const std::string& kind() const { return kind_; }
  // Opens what temp_path() names for writing (the mode and owner of the replaced file set).
  // The caller closes it. Throws kin::Error naming the path and errno.
  int open_for_writing() const;
  // For writers that create temp_path() themselves (HDF5): gives it the replaced file's mode.
  void carry_over_mode() const;
  void commit();

 private:
  std::string path_;  // the regular file that commit() replaces (a symlink's target)
  std::string temp_;
  std::string kind_;
  int descriptor_ = -1;
  bool replaces_ = false;  // an existing regular file: its mode and owner carry over
  mode_t mode_ = 0;
  uid_t uid_ = 0;
  gid_t gid_ = 0;
  bool committed_ = false;
  bool held_ = false;  // handed to the living OutputStage by commit()
};

// The descriptor a path names as one of the process's own ("-" and /dev/stdout: 1, /dev/stderr:
// 2, /dev/stdin: 0, /dev/fd/N, /proc/self/fd/N, /proc/<own pid>/fd/N), or -1.
int own_descriptor(const std::string& path);

}  // namespace kin::formats

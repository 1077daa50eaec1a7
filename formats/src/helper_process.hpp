#pragma once
// A helper program of kin's run as a child process: its stdin a socket for requests, its stdout
// a pipe for replies, its stderr kept for the message when it dies, and waits bounded by a
// deadline. (The H5MD reader process: h5md_child_reader.cpp.)
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace kin::formats {

using Deadline = std::chrono::steady_clock::time_point;

class HelperProcess {
 public:
  // Starts `program` with `args` (argv[1..]); `image_fd`, when not -1, becomes the child's fd 3.
  // Throws kin::FileError when it cannot be started.
  HelperProcess(const std::string& program, const std::vector<std::string>& args, int image_fd = -1);
  ~HelperProcess();  // kills the child if it runs, and reaps it
  HelperProcess(const HelperProcess&) = delete;
  HelperProcess& operator=(const HelperProcess&) = delete;

  // Sends a request; a child that is gone is seen by the read of its reply.
  void send(std::string_view bytes);
  enum class Read { Done, Ended, TimedOut };
  // Reads n bytes of its replies, or, with `at_least`, as many of them as have come once
  // at_least have (their count in *got): Ended when they end first (the child closed its stdout:
  // it exited or died), TimedOut when the deadline passes first.
  Read read(char* buf, std::size_t n, Deadline deadline, std::size_t at_least = SIZE_MAX, std::size_t* got = nullptr);
  // Kills the child (when it runs) and reaps it: how it ended, "signal 11: SIGSEGV" or "exit
  // status 3" (with what it wrote on stderr first, if anything: "...; it said '...'"), and
  // whether it was killed by SIGKILL that kin did not send (the kernel's OOM killer, as a rule).
  struct End {
    std::string how;
    bool signalled = false;
    bool killed = false;  // SIGKILL from outside
  };
  End finish();
  void kill();  // SIGKILL now (a child past its time); finish() reaps it

 private:
  void drain_stderr();
  pid_t pid_ = -1, parent_ = -1;
  int requests_ = -1, replies_ = -1, stderr_ = -1;
  std::string said_;  // the child's stderr, its first 4 kB
  bool killed_by_us_ = false;
};

// The path of kin's helper program `name`: $ENV when set, else beside the object that holds
// this code (the Python module's _kin.so, a tool) or beside the running program (readlink
// /proc/self/exe), else on PATH, else in the bin folder kin was configured to install into.
// Throws kin::Error naming where it looked.
std::string find_helper(std::string_view name, const char* env);

}  // namespace kin::formats

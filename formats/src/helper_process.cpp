#include "helper_process.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "kin/error.hpp"
#include "kin/number_format.hpp"
#include "line_reader.hpp"
#include "pipe_buffer.hpp"

extern char** environ;

namespace kin::formats {

namespace {

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Our descriptors stay above 2, so that none is the stdin, stdout or stderr the child's are
// made from (a parent started with stdin closed gets fd 0 from pipe()).
int above_stdio(int fd) {
  if (fd < 0 || fd > 2) return fd;
  const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, 3);
  ::close(fd);
  return moved;
}

std::string signal_text(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  return "signal " + std::to_string(sig) + (abbrev ? ": SIG" + std::string(abbrev) : std::string());
}

}  // namespace

HelperProcess::HelperProcess(const std::string& program, const std::vector<std::string>& args, int image_fd) {
  int sv[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
  // Every descriptor close-on-exec from its creation: a reader opened on another thread at the
  // same moment (Python's read-ahead) must not leak its ends into this child, or neither sees
  // the other's end.
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0 || ::pipe2(out, O_CLOEXEC) != 0 ||
      ::pipe2(err, O_CLOEXEC) != 0) {
    const int e = errno;
    for (int* fd : {&sv[0], &sv[1], &out[0], &out[1], &err[0], &err[1]}) close_fd(*fd);
    throw FileError(program + ": cannot start it: " + std::strerror(e));
  }
  for (int* fd : {&sv[0], &sv[1], &out[0], &out[1], &err[0], &err[1]}) *fd = above_stdio(*fd);
  widen_pipe(out[0]);

  // posix_spawn, not fork: kin runs inside multi-threaded processes (Python and its threads,
  // kin.read's read-ahead thread, OpenMP's pool), where a forked child holds copies of locks
  // that other threads held (malloc's, libhdf5's, the GIL) and may only call async-signal-safe
  // functions before exec; posix_spawn (glibc: clone(CLONE_VM | CLONE_VFORK) then exec) runs no
  // fork handlers, copies no memory and gives the child a fresh libhdf5. Executing a program of
  // kin's rather than re-executing the running one works for the tools and the Python module
  // alike (the interpreter is no kin program).
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sv[1], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  if (image_fd >= 0) posix_spawn_file_actions_adddup2(&actions, image_fd, 3);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
  // Descriptors the program opened without O_CLOEXEC stay out of the child too.
  posix_spawn_file_actions_addclosefrom_np(&actions, image_fd >= 0 ? 4 : 3);
#endif
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  // A child whose reader went away dies of SIGPIPE at its next write, even when kin (or Python)
  // ignores it.
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int rc = ::posix_spawn(&pid_, program.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close_fd(sv[1]);
  close_fd(out[1]);
  close_fd(err[1]);
  requests_ = sv[0], replies_ = out[0], stderr_ = err[0];
  parent_ = ::getpid();
  if (rc != 0) {
    pid_ = -1;
    close_fd(requests_), close_fd(replies_), close_fd(stderr_);
    throw FileError(program + ": cannot start it: " + std::strerror(rc));
  }
  ::fcntl(replies_, F_SETFL, ::fcntl(replies_, F_GETFL) | O_NONBLOCK);
  ::fcntl(stderr_, F_SETFL, ::fcntl(stderr_, F_GETFL) | O_NONBLOCK);
}

HelperProcess::~HelperProcess() {
  // (In a process forked from the one that started the child, Python's multiprocessing say, the
  // child is not this process's to end.)
  if (pid_ > 0 && ::getpid() == parent_) {
    ::kill(pid_, SIGKILL);
    int status;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  close_fd(requests_), close_fd(replies_), close_fd(stderr_);
}

void HelperProcess::send(std::string_view bytes) {
  while (!bytes.empty() && requests_ >= 0) {
    const ssize_t k = ::send(requests_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return;  // gone: its reply ends
    bytes.remove_prefix(static_cast<std::size_t>(k));
  }
}

void HelperProcess::drain_stderr() {
  char buf[4096];
  while (stderr_ >= 0) {
    const ssize_t k = ::read(stderr_, buf, sizeof buf);
    if (k > 0) {
      said_.append(
          buf, std::min<std::size_t>(static_cast<std::size_t>(k), 4096 - std::min<std::size_t>(said_.size(), 4096)));
      continue;
    }
    if (k < 0 && errno == EINTR) continue;
    if (k == 0) close_fd(stderr_);
    return;
  }
}

HelperProcess::Read HelperProcess::read(char* buf, std::size_t n, Deadline deadline, std::size_t at_least,
                                        std::size_t* got) {
  std::size_t have = 0;
  const std::size_t want = std::min(at_least, n);
  while (have < want) {
    const ssize_t k = ::read(replies_, buf + have, n - have);
    if (k > 0) {
      have += static_cast<std::size_t>(k);
      continue;
    }
    if (k == 0) return Read::Ended;
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return Read::Ended;
    // Wait for its reply (or the end of it), keeping what it says on stderr meanwhile.
    for (;;) {
      const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return Read::TimedOut;
      pollfd fds[2] = {{replies_, POLLIN, 0}, {stderr_, POLLIN, 0}};
      const int ready = ::poll(fds, stderr_ >= 0 ? 2 : 1, static_cast<int>(std::min<long long>(left.count(), INT_MAX)));
      if (ready < 0 && errno != EINTR) return Read::Ended;
      if (ready > 0 && stderr_ >= 0 && fds[1].revents != 0) drain_stderr();
      if (ready > 0 && fds[0].revents != 0) break;
    }
  }
  if (got) *got = have;
  return Read::Done;
}

HelperProcess::End HelperProcess::finish() {
  End end;
  if (pid_ <= 0) return end;
  int status = 0;
  pid_t got = ::waitpid(pid_, &status, WNOHANG);
  // Its replies ended: it is exiting, or has; a child that closed its stdout and lives on is
  // not waited for long.
  for (int k = 0; got == 0 && k < 200; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    got = ::waitpid(pid_, &status, WNOHANG);
  }
  if (got == 0) {
    ::kill(pid_, SIGKILL);
    killed_by_us_ = true;
    while ((got = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
    }
  }
  const pid_t pid = pid_;
  pid_ = -1;
  drain_stderr();
  if (got != pid) {
    end.how = "it ended, how is unknown (" + std::string(std::strerror(errno)) + ")";
  } else if (WIFSIGNALED(status)) {
    end.signalled = true;
    end.killed = WTERMSIG(status) == SIGKILL && !killed_by_us_;
    end.how = signal_text(WTERMSIG(status));
  } else {
    end.how = "exit status " + std::to_string(WEXITSTATUS(status));
  }
  // Its first line on stderr, if any (glibc's "free(): invalid pointer", a sanitizer's report).
  std::string_view said(said_);
  while (!said.empty()) {
    const auto eol = std::min(said.find('\n'), said.size());
    const auto line = trim(said.substr(0, eol));
    said.remove_prefix(std::min(eol + 1, said.size()));
    if (line.empty() || line.find_first_not_of('=') == std::string_view::npos) continue;
    end.how += "; it said '" + printable(line.substr(0, 200)) + "'";
    break;
  }
  return end;
}

void HelperProcess::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  killed_by_us_ = true;
}

std::string find_helper(std::string_view name, const char* env) {
  if (const char* given = std::getenv(env); given && *given) {
    if (::access(given, X_OK) == 0) return given;
    throw Error(std::string(env) + "=" + given + ": not a program this process may run (the path of kin's " +
                std::string(name) + ")");
  }
  std::vector<std::string> dirs;
  const auto beside = [&](const char* object) -> std::string {
    char real[PATH_MAX];
    if (!object || !std::strchr(object, '/') || !::realpath(object, real)) return {};
    std::string dir(real);
    dir.erase(dir.find_last_of('/') + 1);
    if (std::find(dirs.begin(), dirs.end(), dir) != dirs.end()) return {};
    dirs.push_back(dir);
    const std::string path = dir + std::string(name);
    return ::access(path.c_str(), X_OK) == 0 ? path : std::string();
  };
  // The object that holds this code: the Python module (_kin.so), a tool, a user's program.
  static const char anchor = 0;
  Dl_info info{};
  if (::dladdr(&anchor, &info) != 0) {
    if (auto path = beside(info.dli_fname); !path.empty()) return path;
  }
  if (auto path = beside("/proc/self/exe"); !path.empty()) return path;
  if (const char* path_env = std::getenv("PATH")) {
    for (std::string_view rest(path_env); !rest.empty();) {
      const auto colon = std::min(rest.find(':'), rest.size());
      const auto dir = rest.substr(0, colon);
      rest.remove_prefix(std::min(colon + 1, rest.size()));
      if (dir.empty()) continue;
      const std::string path = std::string(dir) + "/" + std::string(name);
      if (::access(path.c_str(), X_OK) == 0) return path;
    }
  }
  // Where `make install` put it, for a program of the user's not on PATH.
  if (auto path = std::string(KIN_INSTALL_BINDIR) + "/" + std::string(name); ::access(path.c_str(), X_OK) == 0) {
    return path;
  }
  std::string where;
  for (const auto& d : dirs) where += (where.empty() ? "" : ", ") + d;
  throw Error("kin reads H5MD in a process of its own, " + std::string(name) + ", which is not in " +
              (where.empty() ? std::string("this program's folder") : where) + " nor on PATH: set " + env +
              " to its path");
}

}  // namespace kin::formats

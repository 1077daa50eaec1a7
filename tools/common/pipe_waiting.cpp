#include "common/pipe_waiting.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

namespace kin::tools {

namespace {

bool is_pipe(int fd) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 && (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode));
}

}  // namespace

// By default libgomp's idle threads spin about 300000 times before they sleep. A stage of a
// pipeline idles often (its reading thread blocked on a full or an empty pipe) and, on a
// machine with as many cores as threads, that spinning takes the core the next stage needs:
// kin-nonaffine --to kin | kin-gradient on 10^4 grains x 20 frames ran in 0.244 s, 0.221 s
// with the producer's threads waiting passively, 0.220 s with both (best of 5, 2 cores; a
// tool alone, 0.163 s either way). Starting again costs one program start, 3.5 ms.
void wait_passively_in_pipelines(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (!is_pipe(STDIN_FILENO) && !is_pipe(STDOUT_FILENO)) return;
  if (::setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  ::unsetenv("OMP_WAIT_POLICY");  // exec failed: run as we are
}

}  // namespace kin::tools

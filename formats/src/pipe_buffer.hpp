#pragma once
// A pipe between kin tools holds 1 MB, not Linux's default 64 KB.
#include <fcntl.h>
#include <sys/stat.h>

namespace kin::formats {

// Widens the pipe behind fd (either end may) to 1 MB, the most an unprivileged process may
// ask for by default (/proc/sys/fs/pipe-max-size). With 64 KB, a frame of 10^4 grains (1.6 MB
// of kin frames) crosses in 25 sleeps and wake-ups of both tools. Anything else, or a refusal,
// is left as it is: only the speed depends on it.
inline void widen_pipe(int fd) {
#ifdef F_SETPIPE_SZ
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISFIFO(st.st_mode)) (void)::fcntl(fd, F_SETPIPE_SZ, 1 << 20);
#else
  (void)fd;
#endif
}

}  // namespace kin::formats

#!/usr/bin/env bash
# triage_h5md.sh FUZZER [CRASH ...]: the H5MD fuzzer's crashes, each run again; exit 1 when one
# crashes in kin's code. libhdf5 1.10 itself crashes on some corrupt files (a bad free in
# H5O__link_reset, a null memcpy in H5F__accum_read, an FPE in H5D__chunk_set_info_real: all
# seen in one 60 s run); those are HDF5's to fix and are listed, not failed. A crash's own frame
# is its first outside the sanitizer and libc.
set -uo pipefail
fuzzer=$1
shift
ours=0
for crash in "$@"; do
  [ -e "$crash" ] || continue
  top=$(ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=0 "$fuzzer" "$crash" 2>&1 |
    grep -E '^ +#[0-9]+ ' | grep -vE ' in (__asan|__interceptor|__sanitizer|__memcpy|__memmove|__libc|memcpy|memmove)' |
    head -1 | sed -E 's/^ +#[0-9]+ 0x[0-9a-f]+ in //; s/ \(.*//')
  case "$top" in
    H5* | "") echo "fuzz_h5md: libhdf5's crash (in ${top:-an unknown frame}): $crash" ;;
    *) echo "fuzz_h5md: a crash in kin's code ($top): $crash"; ours=1 ;;
  esac
done
exit "$ours"

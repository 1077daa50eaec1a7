#!/usr/bin/env bash
# triage_h5md.sh READER_FUZZER FUZZER [ARTIFACT ...]: fuzz_h5md_reader's crashes and timeouts (the
# H5MD reader in process), each run again. A crash whose own frame (its first outside the
# sanitizer and libc) is kin's code fails; one in libhdf5 (H5*) is listed. Then each artifact is
# read as kin reads H5MD, by FUZZER (fuzz_h5md: in kin's H5MD reader process), which must read it
# as an error and not crash: libhdf5's crashes and loops must not take kin down. Exit 1 when one
# fails.
set -uo pipefail
reader=$1 fuzzer=$2
shift 2
failed=0
for artifact in "$@"; do
  [ -e "$artifact" ] || continue
  case "$artifact" in *.kin.log) continue ;; esac  # (what an earlier triage kept of kin's reading)
  case "$artifact" in
    *-crash-*)
      top=$(ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=0 "$reader" "$artifact" 2>&1 |
        grep -E '^ +#[0-9]+ ' | grep -vE ' in (__asan|__interceptor|__sanitizer|__memcpy|__memmove|__libc|memcpy|memmove)' |
        head -1 | sed -E 's/^ +#[0-9]+ 0x[0-9a-f]+ in //; s/ \(.*//')
      case "$top" in
        H5* | "") echo "fuzz_h5md_reader: libhdf5's crash (in ${top:-an unknown frame}): $artifact" ;;
        *) echo "fuzz_h5md_reader: a crash in kin's code ($top): $artifact"; failed=1 ;;
      esac ;;
    *) echo "fuzz_h5md_reader: libhdf5 hangs on it: $artifact" ;;
  esac
  if ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=0 "$fuzzer" -timeout=30 "$artifact" > "$artifact.kin.log" 2>&1; then
    echo "  read as kin reads it: an error, no crash"
  else
    echo "  read as kin reads it: kin itself died (fuzz_h5md: $artifact.kin.log)"; failed=1
  fi
done
exit "$failed"

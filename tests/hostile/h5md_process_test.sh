#!/usr/bin/env bash
# H5MD in a process of its own (issue 34, item 10): libhdf5 1.10 crashes and loops on some
# damaged files, and kin must not die of one. A file on which libhdf5 crashes is one line and
# exit 1 with nothing written; a file read past the time limit is refused in one line saying how
# to raise it; a reader process that is killed (the OOM killer) or runs out of memory is one
# line; what the reader process reads is what kin read in process before, byte for byte.
TOOLS=$1
data=$(cd "$(dirname "$0")" && pwd)/data
source "$(dirname "$0")/lib.sh"

"$TOOLS/kin-convert" -q s.xyz s.h5
"$TOOLS/kin-convert" -q "$inputs/flow3d.dump" d3.h5
"$TOOLS/kin-convert" -q --columns id,x,y s.xyz few.h5

# The reader process is the one reading: one that cannot be found is said.
expect_status 1 env KIN_H5MD_READER=/nonexistent/kin-h5md-reader "$TOOLS/kin-info" s.h5
expect_stderr "kin-info: error: s.h5: KIN_H5MD_READER=/nonexistent/kin-h5md-reader: not a program this process may run (the path of kin's kin-h5md-reader)"

# Through the process, the bytes kin wrote reading in process (KIN_H5MD_READER=in-process): every
# frame, a selection of them (passed over unparsed), a column selection, --dim, a shard by
# blocks (a first pass counting frames), the notes of kin-info, a statistic.
same_as_in_process() {  # same_as_in_process NAME CMD...: stdout and stderr of both ways
  local n=$1
  shift
  "$@" > "child.$n.out" 2> "child.$n.err"
  local a=$?
  KIN_H5MD_READER=in-process "$@" > "inproc.$n.out" 2> "inproc.$n.err"
  local b=$?
  if [ "$a" -eq 0 ] && [ "$b" -eq 0 ] && cmp -s "child.$n.out" "inproc.$n.out" && cmp -s "child.$n.err" "inproc.$n.err"; then
    pass
  else
    fail "$n: through the reader process (exit $a) differs from in process (exit $b): $(head -c 300 "child.$n.err")"
  fi
}
for f in s.h5 d3.h5 few.h5; do
  same_as_in_process "$f.kinf" "$TOOLS/kin-convert" "$f" --to kin -
  same_as_in_process "$f.xyz" "$TOOLS/kin-convert" "$f" -
  same_as_in_process "$f.step2" "$TOOLS/kin-convert" --frames ::2 "$f" --to kin -
  same_as_in_process "$f.last" "$TOOLS/kin-convert" --frames 2 "$f" --to kin -
  same_as_in_process "$f.columns" "$TOOLS/kin-convert" --columns id,x "$f" --to kin -
  same_as_in_process "$f.info" "$TOOLS/kin-info" "$f"
  same_as_in_process "$f.pdf" "$TOOLS/kin-pdf" -c x,y "$f"
  same_as_in_process "$f.shard" "$TOOLS/kin-pdf" -c y --shard 2/2 --shard-by block "$f"
done
same_as_in_process dim "$TOOLS/kin-convert" --dim 2 s.h5 --to kin -
same_as_in_process two "$TOOLS/kin-convert" s.h5 few.h5 --to kin -
# Errors the reader gives arrive as it gave them: --dim against the file's.
expect_status 1 "$TOOLS/kin-convert" --dim 3 s.h5 -
expect_stderr "kin-convert: error: s.h5: the file's box is 2D, but --dim 3 was given"

# Files on which libhdf5 1.10 crashes (found by `make fuzz`, fuzz/triage_h5md.sh; kept gzip'ed, 3 kB
# each): one line, exit 1, no output file. (A libhdf5 that reads them as damaged gives its own
# one line.)
for f in "$data"/h5md_libhdf5_crash_*.h5.gz; do
  name=$(basename "$f" .gz)
  gunzip -c "$f" > "$name"
  expect_status 1 "$TOOLS/kin-convert" "$name" out.xyz
  expect_one_line
  expect_stderr_has "kin-convert: error: $name: "
  [ ! -e out.xyz ] && pass || fail "$name: kin-convert wrote out.xyz"
  [ -z "$(ls -A | grep '^\.out')" ] && pass || fail "$name: a temporary was left"
  grep -q "libhdf5 crashed" "$work/err" && echo "$name: $(cat "$work/err")"
done

# The time limit: past it, the file is refused in one line saying how to raise it.
expect_status 1 env KIN_H5MD_TIME_LIMIT=0.001 "$TOOLS/kin-info" s.h5
expect_stderr "kin-info: error: s.h5: refused: opening it took longer than its time limit, 0.001 s (libhdf5 loops forever on some damaged files; --h5md-time-limit SECONDS or KIN_H5MD_TIME_LIMIT raises the limit)"
expect_status 1 "$TOOLS/kin-convert" --h5md-time-limit 0.001 s.h5 out.xyz
expect_one_line
expect_stderr_has "time limit, 0.001 s"
[ ! -e out.xyz ] && pass || fail "kin-convert past the time limit wrote out.xyz"
expect_status 2 "$TOOLS/kin-pdf" -c vx --h5md-time-limit 0 s.h5
expect_stderr "kin-pdf: error: --h5md-time-limit: must be a positive number of seconds"
expect_status 2 env KIN_H5MD_TIME_LIMIT=soon "$TOOLS/kin-pdf" -c vx s.h5
expect_stderr "kin-pdf: error: KIN_H5MD_TIME_LIMIT=soon: expected a positive number of seconds"
# A file on which libhdf5 loops forever (found by `make fuzz`), with a limit of 2 s.
for f in "$data"/h5md_libhdf5_loop_*.h5.gz; do
  name=$(basename "$f" .gz)
  gunzip -c "$f" > "$name"
  expect_status 1 env KIN_H5MD_TIME_LIMIT=2 timeout 20 "$TOOLS/kin-info" "$name"
  expect_one_line
  expect_stderr_has "took longer than its time limit, 2 s (libhdf5 loops forever on some damaged files; --h5md-time-limit SECONDS or KIN_H5MD_TIME_LIMIT raises the limit)"
done

# A reader process that dies of a signal, is killed (the OOM killer sends SIGKILL), or runs out
# of memory.
printf '#!/bin/sh\nkill -SEGV $$\n' > segv.sh
printf '#!/bin/sh\nkill -KILL $$\n' > killed.sh
printf '#!/bin/sh\nulimit -v 150000\nexec "%s" "$@"\n' "$TOOLS/kin-h5md-reader" > small.sh
# 321.5 MB: the 320 MB of the frame below may be had (kin's own check passes), but not with the
# program's own code and libraries beside them (an allocation fails).
printf '#!/bin/sh\nulimit -v 314000\nexec "%s" "$@"\n' "$TOOLS/kin-h5md-reader" > medium.sh
chmod +x segv.sh killed.sh small.sh medium.sh
expect_status 1 env KIN_H5MD_READER="$work/segv.sh" "$TOOLS/kin-info" s.h5
expect_stderr "kin-info: error: s.h5: libhdf5 crashed opening it (signal 11: SIGSEGV)"
expect_status 1 env KIN_H5MD_READER="$work/killed.sh" "$TOOLS/kin-pdf" -c vx s.h5
expect_stderr "kin-pdf: error: s.h5: kin's H5MD reader process was killed opening it (signal 9: SIGKILL; by the kernel for want of memory, as a rule)"
if /usr/bin/python3 -c "import h5py" 2> /dev/null; then
  # 10^7 particles' positions, never written (HDF5 keeps no chunk of them): 160 MB to read.
  /usr/bin/python3 - <<'EOF'
import h5py, numpy as np
with h5py.File("big.h5", "w") as f:
    f.create_group("h5md").attrs["version"] = np.array([1, 1])
    box = f.create_group("particles/all/box")
    box.attrs["dimension"] = 2
    box.attrs["boundary"] = np.array([b"periodic", b"periodic"])
    box.create_dataset("edges", data=np.array([10.0, 10.0]))
    pos = f.create_group("particles/all/position")
    pos.create_dataset("value", shape=(1, 10**7, 2), dtype="f8", chunks=(1, 1 << 16, 2))
    pos.create_dataset("step", data=np.array([0]))
EOF
  # Refused before it is allocated, the reader's own message; or, past kin's check, out of memory.
  expect_status 1 env KIN_H5MD_READER="$work/small.sh" "$TOOLS/kin-pdf" -c x big.h5
  expect_one_line
  expect_stderr_has "kin-pdf: error: big.h5: frame 0 of 10000000 particles needs 320 MB, more than the "
  expect_status 1 env KIN_H5MD_READER="$work/medium.sh" "$TOOLS/kin-pdf" -c x big.h5
  expect_stderr "kin-pdf: error: big.h5: frame 0: out of memory reading it"
fi
finish

#!/usr/bin/env bash
# The cost of reading H5MD in kin's reader process (kin-h5md-reader, as kin reads it) against
# reading in process (KIN_H5MD_READER=in-process): N runs of `kin-info FILE` each way, alternated
# so that both see the same load of a shared machine; the median wall time of each and their
# ratio. Usage: h5md_process.sh BUILD_DIR FILE.h5 [N=40]
set -euo pipefail
tools=$(cd "$1" && pwd)/tools
file=$2 n=${3:-40}
times=$(mktemp)
trap 'rm -f "$times"' EXIT
"$tools/kin-info" "$file" > /dev/null  # (the page cache filled)
for _ in $(seq "$n"); do
  t0=$(date +%s%N)
  "$tools/kin-info" "$file" > /dev/null
  t1=$(date +%s%N)
  KIN_H5MD_READER=in-process "$tools/kin-info" "$file" > /dev/null
  t2=$(date +%s%N)
  echo "$(((t1 - t0) / 1000)) $(((t2 - t1) / 1000))"
done > "$times"
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
child=$(cut -d' ' -f1 "$times" | median)
here=$(cut -d' ' -f2 "$times" | median)
awk -v c="$child" -v h="$here" -v n="$n" -v f="$(basename "$file")" -v load="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
  printf "kin-info %s, median of %d runs each (load average %s): in its reader process %.1f ms, in process %.1f ms, ratio %.3f\n",
    f, n, load, c / 1000, h / 1000, c / h }'

#!/usr/bin/env bash
# parallel.sh N FLOW OUT [FLOW OUT ...] : the same as submit.sh on one node with GNU parallel:
# the N parts of every flow's frames, JOBS at a time (default: the cores), then each flow's merge.
set -euo pipefail
if [ $# -lt 3 ] || [ $(($# % 2)) -ne 1 ]; then
  echo "usage: [JOBS=J] parallel.sh N FLOW OUT [FLOW OUT ...]" >&2
  exit 2
fi
n=$1
shift
[[ $n =~ ^[1-9][0-9]*$ ]] || { echo "parallel.sh: N must be a positive number of parts, not '$n'" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
jobs=${JOBS:-$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)}  # (nproc answers those)
export OMP_NUM_THREADS=1
tasks=() outs=()
while [ $# -gt 0 ]; do
  for k in $(seq "$n"); do tasks+=("$1" "$2/part-$k" "$k/$n"); done
  outs+=("$2")
  shift 2
done
printf '%s\n' "${tasks[@]}" | parallel --will-cite --halt now,fail=1 -j "$jobs" -N3 "$here/analyse.sh" {1} {2} {3}
printf '%s\n' "${outs[@]}" | parallel --will-cite --halt now,fail=1 -j "$jobs" "$here/merge.sh" {} "$n"

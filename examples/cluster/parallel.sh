#!/usr/bin/env bash
# parallel.sh N FLOW OUT [FLOW OUT ...] : the same as submit.sh on one node with GNU parallel:
# the N parts of every flow's frames, JOBS at a time (default: the cores), then each flow's merge.
set -euo pipefail
usage="usage: [JOBS=J] parallel.sh N FLOW OUT [FLOW OUT ...]"
source "$(dirname "$0")/flows.sh"
read_flows "$@"
[ ${#rest[@]} -eq 0 ] || { echo "$usage" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
jobs=${JOBS:-$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)}  # (nproc answers those)
export OMP_NUM_THREADS=1
tasks=()
for f in "${!flows[@]}"; do
  for k in $(seq "$n"); do tasks+=("${flows[$f]}" "${outs[$f]}/part-$k" "$k/$n"); done
done
printf '%s\n' "${tasks[@]}" | parallel --will-cite --halt now,fail=1 -j "$jobs" -N3 "$here/analyse.sh" {1} {2} {3}
printf '%s\n' "${outs[@]}" | parallel --will-cite --halt now,fail=1 -j "$jobs" "$here/merge.sh" {} "$n"

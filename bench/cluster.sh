#!/usr/bin/env bash
# The scheduler's cost (issue 13): the statistics of FLOW... (examples/cluster/analyse.sh) as
# one Slurm job array of PARTS parts of each flow plus its merge job, on the one-node cluster of
# tests/cluster/slurm_cluster.sh, against the same analyses of the whole flows run two at a
# time on the same machine (GNU parallel -j2, as make -j2 would). Prints a kin table of the two
# wall times (the best of REPEATS alternate runs of each, 3 by default) and their ratio. Needs
# root (the Slurm daemons). Usage:
#   cluster.sh TOOLS PARTS FLOW...
set -euo pipefail
tools=$(cd "$1" && pwd) parts=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
flows=()
for f in "$@"; do flows+=("$(realpath "$f")"); done
work=$(mktemp -d)
source "$here/../tests/cluster/slurm_cluster.sh"
cluster_usable || { echo "cluster.sh: needs root and Slurm (make deps)" >&2; exit 77; }
trap 'cluster_stop; rm -rf "$work"' EXIT
export KIN_TOOLS=$tools OMP_NUM_THREADS=1
cd "$work"
# The machine is shared and noisy: each side timed REPEATS times, alternately, and the best of
# each kept (as bench/run.sh's best_of_3).
repeats=${REPEATS:-3}
cluster_start "$work/cluster" > /dev/null
best_parallel="" best_slurm=""
for r in $(seq "$repeats"); do
  rm -rf one split
  t0=$(date +%s.%N)
  printf '%s\n' "${flows[@]}" | parallel --will-cite -j2 "$here/../examples/cluster/analyse.sh" {} "one/{#}"
  t1=$(date +%s.%N)
  pairs=()
  for k in "${!flows[@]}"; do pairs+=("${flows[$k]}" "split/$k"); done
  read -r array merge <<< "$("$here/../examples/cluster/submit.sh" "$parts" "${pairs[@]}")"
  ids=("$array" "$merge")
  cluster_wait "${ids[@]}"
  t2=$(date +%s.%N)
  if [ -n "${KIN_BENCH_VERBOSE:-}" ]; then
    for j in "${ids[@]}"; do scontrol show job "$j" | grep -oE "JobId=[0-9]+|SubmitTime=\S+|StartTime=\S+|EndTime=\S+" | paste -s -d" " >&2; done
  fi
  best_parallel=$(awk -v a="$t0" -v b="$t1" -v m="$best_parallel" 'BEGIN { t = b - a; print (m == "" || t < m) ? t : m }')
  best_slurm=$(awk -v a="$t1" -v b="$t2" -v m="$best_slurm" 'BEGIN { t = b - a; print (m == "" || t < m) ? t : m }')
done
echo "# tool=bench/cluster.sh"
echo "# flows=$#"
echo "# parts=$parts"
echo "# repeats=$repeats (the best of each)"
echo "# types=real real real"
printf "parallel_j2_seconds\tslurm_seconds\tslurm_over_parallel\n"
awk -v p="$best_parallel" -v s="$best_slurm" 'BEGIN { printf "%.3f\t%.3f\t%.3f\n", p, s, s / p }'

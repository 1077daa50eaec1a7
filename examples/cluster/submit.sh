#!/usr/bin/env bash
# submit.sh N FLOW OUT [FLOW OUT ...] [-- SBATCH_OPTION ...] : the statistics of each FLOW on a
# Slurm cluster, its tables in its OUT, as one job array of N tasks per flow (each task one part
# of one flow's frames: analyse.sh) and one merge job for every flow that runs when every task
# has succeeded (--dependency=afterok); prints the two job IDs. The tables in each OUT are then
# those of `analyse.sh FLOW OUT` on one machine. Options after `--` go to both sbatch calls (a
# partition, an account, --time). Many flows in one array rather than an array each: each job
# costs Slurm a launch and each merge job a CPU slot (README.md, "How many parts").
set -euo pipefail
usage="usage: submit.sh N FLOW OUT [FLOW OUT ...] [-- SBATCH_OPTION ...]"
source "$(dirname "$0")/flows.sh"
read_flows "$@"
pairs=()
for k in "${!flows[@]}"; do
  outs[$k]=$(realpath -m "${outs[$k]}")  # (the tasks may start in another folder)
  pairs+=("$(realpath -m "${flows[$k]}")" "${outs[$k]}")
done
here=$(cd "$(dirname "$0")" && pwd)
for out in "${outs[@]}"; do mkdir -p "$out/logs"; done
export KIN_CLUSTER=$here
# Each task and the merge write their logs in their flow's OUT/logs (analyse.sbatch,
# merge.sbatch): a Slurm --output pattern cannot name the flow of an array task.
array=$(sbatch --parsable --export=ALL --array="1-$((n * ${#outs[@]}))" --output=/dev/null "${rest[@]}" \
  "$here/analyse.sbatch" "$n" "${pairs[@]}")
array=${array%%;*}  # (--parsable prints "id;cluster" on a federation)
merge=$(sbatch --parsable --export=ALL --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output=/dev/null "${rest[@]}" "$here/merge.sbatch" "$n" "${outs[@]}")
echo "$array ${merge%%;*}"

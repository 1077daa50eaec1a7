#!/usr/bin/env bash
# The job that adds up the array's tables (arguments: N OUT [OUT ...]); submit.sh runs it
# afterok. Each flow's merge logs to OUT/logs/merge.log; one that fails does not keep the others
# from merging, and makes the job fail.
#SBATCH --job-name=kin-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -uo pipefail
n=$1
shift
status=0
for out in "$@"; do
  "$KIN_CLUSTER/merge.sh" "$out" "$n" > "$out/logs/merge.log" 2>&1 || status=1
done
exit $status

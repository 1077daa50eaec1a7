#!/usr/bin/env bash
# One task of the job array that submit.sh sends (arguments: N FLOW OUT [FLOW OUT ...]): task T
# is part K = (T-1) % N + 1 of the N parts of flow (T-1) / N + 1, its log OUT/logs/analyse-K.log.
# Slurm runs a copy of this script, so the folder of analyse.sh comes in the environment
# (KIN_CLUSTER, set by submit.sh).
#SBATCH --job-name=kin-analyse
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
n=$1
shift
pairs=("$@")
flow_index=$(((SLURM_ARRAY_TASK_ID - 1) / n)) k=$(((SLURM_ARRAY_TASK_ID - 1) % n + 1))
flow=${pairs[$((2 * flow_index))]} out=${pairs[$((2 * flow_index + 1))]}
exec > "$out/logs/analyse-$k.log" 2>&1
exec "$KIN_CLUSTER/analyse.sh" "$flow" "$out/part-$k" "$k/$n"

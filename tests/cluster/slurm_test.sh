#!/usr/bin/env bash
# examples/cluster on a real one-node Slurm cluster (Debian's slurm-wlm and munge, started in a
# temporary directory: slurm_cluster.sh): one job array of 3 parts of each of two runs and the
# merge job after it write the tables of each unsplit run. Skipped (77) unless root with Slurm
# installed.
TOOLS=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../tools/lib.sh"
source "$here/slurm_cluster.sh"
cluster_usable || { echo "skipped: needs root, munged, slurmctld, slurmd and sbatch"; exit 77; }
trap 'cluster_stop; rm -rf "$work"' EXIT
cd "$work"
export KIN_TOOLS=$TOOLS REV_WIDTHS=2:8:1 GRID_CELLS=40,40 CORR_MAX=8
"$TOOLS/kin-shear" -q -I 0.1 -N 400 -L 20 --preshear 0.5 --strain 1.1 --every 0.1 -o - |
  "$TOOLS/kin-nonaffine" -q | "$TOOLS/kin-gradient" -q -o flow.xyz
# A second flow of other frames (another inertial number, 7 frames): a task that analysed or
# merged the other flow's part would show.
"$TOOLS/kin-shear" -q -I 0.3 -N 400 -L 20 --preshear 0.5 --strain 0.7 --every 0.1 -o - |
  "$TOOLS/kin-nonaffine" -q | "$TOOLS/kin-gradient" -q -o flow2.xyz
"$here/../../examples/cluster/analyse.sh" flow.xyz one
"$here/../../examples/cluster/analyse.sh" flow2.xyz one2
cluster_start "$work/cluster" || { fail "the Slurm cluster did not start"; finish; exit; }

jobs=$("$here/../../examples/cluster/submit.sh" 3 flow.xyz split flow2.xyz split2) && pass || fail "submit.sh failed: $jobs"
read -r array merge <<< "$jobs"
cluster_wait $array $merge && pass || fail "the jobs did not complete: $(cat split*/logs/*.log 2> /dev/null | head -20)"
[ "$(ls split/logs/analyse-*.log split2/logs/analyse-*.log | wc -l)" -eq 6 ] && pass ||
  fail "not 3 task logs a flow: $(ls split*/logs)"
[ "$(grep -l . split*/logs/*.log 2> /dev/null | wc -l)" -eq 0 ] && pass ||
  fail "the jobs printed: $(cat split*/logs/*.log)"
for table in pdf rev corr corrmap zones; do
  for pair in one:split one2:split2; do
    python3 "$here/../tools/same_table.py" "${pair%:*}/$table.tsv" "${pair#*:}/$table.tsv" > diff.txt && pass ||
      fail "${pair#*:}/$table.tsv from Slurm differs from the unsplit run: $(cat diff.txt)"
  done
done
grep -qx '# frames=11' split/pdf.tsv && pass || fail "the merged pdf does not count 11 frames"
grep -qx '# frames=7' split2/pdf.tsv && pass || fail "the second flow's merged pdf does not count 7 frames"
[ ! -e split/part-1 ] && [ ! -e split2/part-1 ] && pass || fail "the parts were left"

expect_status 2 "$here/../../examples/cluster/submit.sh" 2 flow.xyz same flow2.xyz same/ -- --time 5
expect_stderr "submit.sh: same/ is the OUT of two flows"
# A task that fails (a flow that is not there) keeps the merge from running.
jobs=$("$here/../../examples/cluster/submit.sh" 2 nosuch.xyz broken)
read -r array merge <<< "$jobs"
cluster_wait $array $merge 2> /dev/null && fail "jobs on a missing flow completed" || pass
[ ! -e broken/pdf.tsv ] && pass || fail "the merge ran after a failed task"
grep -q "nosuch.xyz" broken/logs/analyse-1.log && pass || fail "the failed task's log does not name the flow: $(cat broken/logs/*)"
finish

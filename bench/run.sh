#!/usr/bin/env bash
# make bench: reading throughput of kin against the readers users have today, on the same
# files in one run. Writes BUILD_DIR/bench-results/read.tsv (ratios are the point: absolute times drift
# on a shared machine). Usage: run.sh BUILD_DIR [N] [FRAMES]
set -euo pipefail
build=$(cd "$1" && pwd)
n=${2:-10000}
frames=${3:-100}
here=$(cd "$(dirname "$0")" && pwd)
data=${KIN_BENCH_DATA:-$build/bench-data}
results=$build/bench-results
mkdir -p "$data" "$results"
dump=$data/traj_${n}x${frames}.dump
[ -f "$dump" ] || "$build/bench/bench_make_trajectory" "$n" "$frames" "$dump"
[ -f "${dump%.dump}.xyz" ] || "$build/tools/kin-convert" -q "$dump" "${dump%.dump}.xyz"
[ -f "${dump%.dump}.h5" ] || "$build/tools/kin-convert" -q "$dump" "${dump%.dump}.h5"
xyz=${dump%.dump}.xyz h5=${dump%.dump}.h5

# Seconds of wall time for a command, best of 3 (after a warm-up that fills the page cache).
best_of_3() {
  "$@" > /dev/null 2>&1
  local best=""
  for _ in 1 2 3; do
    local t0 t1 d
    t0=$(date +%s.%N)
    "$@" > /dev/null 2>&1
    t1=$(date +%s.%N)
    d=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f", b - a }')
    if [ -z "$best" ] || awk -v d="$d" -v b="$best" 'BEGIN { exit !(d < b) }'; then best=$d; fi
  done
  echo "$best"
}

mb() { echo "$1" | awk -v s="$(stat -c %s "$2")" '{printf "%.0f", s / 1e6 / $1}'; }

out=$results/read.tsv
{
  echo "# tool=bench/run.sh n=$n frames=$frames date=$(date -u +%FT%TZ)"
  echo "# dump_bytes=$(stat -c %s "$dump") extxyz_bytes=$(stat -c %s "$xyz") h5md_bytes=$(stat -c %s "$h5")"
  printf "what\tfile\tseconds\tMB_per_s\n"
  for f in "$dump" "$xyz" "$h5"; do
    t=$(best_of_3 cat "$f"); printf "cat\t%s\t%s\t%s\n" "$(basename "$f")" "$t" "$(mb "$t" "$f")"
  done
  for f in "$dump" "$xyz" "$h5"; do
    t=$(best_of_3 "$build/tools/kin-convert" -q "$f" --to extxyz -)
    printf "kin-convert --to extxyz\t%s\t%s\t%s\n" "$(basename "$f")" "$t" "$(mb "$t" "$f")"
  done
  if /usr/bin/python3 -c "import MDAnalysis" 2> /dev/null; then
    t=$(best_of_3 env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$here/mdanalysis_read.py" "$dump" "$n")
    printf "MDAnalysis LAMMPSDUMP\t%s\t%s\t%s\n" "$(basename "$dump")" "$t" "$(mb "$t" "$dump")"
  fi
  if /usr/bin/python3 -c "import ase" 2> /dev/null; then
    t=$(best_of_3 env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$here/ase_read.py" "$xyz")
    printf "ASE extxyz\t%s\t%s\t%s\n" "$(basename "$xyz")" "$t" "$(mb "$t" "$xyz")"
  fi
} > "$out"
"$build/bench/bench_read" "$dump" "$xyz" "$h5" --benchmark_min_time=2 --benchmark_out="$results/read_loop.json" \
  --benchmark_out_format=json | tee "$results/read_loop.txt"
column -t -s $'\t' "$out"

#!/usr/bin/env bash
# The Python module against the tools and numpy (issue 27), on the synthetic sheared 2D dump of
# N grains x F frames (default 10^4 x 20): kin.read + kin.gradient + kin.Pdf against
# kin-gradient | kin-pdf and against numpy/scipy's gradient (bench/gradient_numpy.py); the peak
# RSS of reading; two Python threads, one kin thread each, against one. Writes
# BUILD_DIR/bench-results/python.tsv. Part of make bench; alone: bench/python.sh BUILD_DIR [N] [F]
set -euo pipefail
build=$(cd "$1" && pwd)
n=${2:-10000}
frames=${3:-20}
here=$(cd "$(dirname "$0")" && pwd)
data=${KIN_BENCH_DATA:-$build/bench-data}
results=$build/bench-results
mkdir -p "$data" "$results"
[ -d "$build/python/kin" ] || { echo "bench/python.sh: no Python module in $build" >&2; exit 0; }
dump=$data/traj_${n}x${frames}.dump
[ -f "$dump" ] || "$build/bench/bench_make_trajectory" "$n" "$frames" "$dump"
xyz=${dump%.dump}.xyz
[ -f "$xyz" ] || "$build/tools/kin-convert" -q "$dump" "$xyz"
t=$build/tools
py="env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE PYTHONPATH=$build/python /usr/bin/python3"
. "$(dirname "$0")/timing.sh"
rss() { /usr/bin/time -f %M bash -c "$1 > /dev/null" 2>&1 | tail -1; }  # peak RSS in KiB
row() { printf "%s\t%s\t%s\t%s\n" "$1" "$2" "$(awk -v a="$2" -v b="$3" 'BEGIN { printf "%.2f", a / b }')" "$4"; }
out=$results/python.tsv
{
  echo "# tool=bench/python.sh n=$n frames=$frames date=$(date -u +%FT%TZ)"
  printf "what\tvalue\tratio\tagainst\n"
  cli=$(best "$t/kin-gradient -q --gdot 0.01 --to kin $dump | $t/kin-pdf -q -c eps_s")
  cli_text=$(best "$t/kin-gradient -q --gdot 0.01 $dump | $t/kin-pdf -q -c eps_s")
  python=$(best "$py $here/python_bench.py pipeline $dump 0.01")
  row "kin-gradient --to kin | kin-pdf (s)" "$cli" "$cli" "itself"
  row "kin-gradient | kin-pdf, text between (s)" "$cli_text" "$cli" "kin-gradient --to kin | kin-pdf"
  row "kin.read + kin.gradient + kin.Pdf (s)" "$python" "$cli" "kin-gradient --to kin | kin-pdf"
  if /usr/bin/python3 -c "import scipy" 2> /dev/null; then
    np=$(best "$py $here/gradient_numpy.py $xyz 2 0.01")
    row "numpy/scipy gradient, bench/gradient_numpy.py (s)" "$np" "$python" "kin.read + kin.gradient + kin.Pdf"
  fi
  floor=$(rss "$py $here/python_bench.py import")
  drop=$(rss "$py $here/python_bench.py read $dump drop")
  hold=$(rss "$py $here/python_bench.py read $dump hold")
  frame_kib=$(( n * 8 * 8 / 1024 ))  # the dump's 8 columns of 8-byte numbers
  row "peak RSS over import, reading one frame at a time (KiB)" "$((drop - floor))" "$frame_kib" "one frame's columns"
  row "peak RSS over import, holding every frame (KiB)" "$((hold - floor))" "$frame_kib" "one frame's columns"
  one=$(OMP_NUM_THREADS=1 $py "$here/python_bench.py" threads "$dump" 0.01 1)
  two=$(OMP_NUM_THREADS=1 $py "$here/python_bench.py" threads "$dump" 0.01 2)
  row "two Python threads, each kin.gradient of every frame, 1 kin thread each (s)" "$two" "$one" "one Python thread"
} > "$out"
column -t -s $'\t' "$out"

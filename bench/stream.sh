#!/usr/bin/env bash
# Pipelines of kin tools with text or kin's binary frames between them (issue 26), against
# kin-gradient alone (two stages) or the slowest stage alone (three), and numpy/scipy, on one
# synthetic sheared 2D dump of N grains x F frames (default 10^4 x 20, bench_make_trajectory's). Writes BUILD_DIR/bench-results/stream.tsv.
# Part of make bench; alone: bench/stream.sh BUILD_DIR [N] [F]
set -euo pipefail
build=$(cd "$1" && pwd)
n=${2:-10000}
frames=${3:-20}
data=${KIN_BENCH_DATA:-$build/bench-data}
results=$build/bench-results
mkdir -p "$data" "$results"
dump=$data/traj_${n}x${frames}.dump
[ -f "$dump" ] || "$build/bench/bench_make_trajectory" "$n" "$frames" "$dump"
t=$build/tools
. "$(dirname "$0")/timing.sh"
out=$results/stream.tsv
{
  echo "# tool=bench/stream.sh n=$n frames=$frames date=$(date -u +%FT%TZ)"
  printf "what\tseconds\tratio\tagainst\n"
  # The reference of a pipeline of two is kin-gradient alone on the dump (issue 26); of three,
  # the slowest of its stages alone on files (the frames each one reads, written beforehand).
  g=$(best "$t/kin-gradient -q --gdot 0.01 $dump")
  "$t/kin-nonaffine" -q --gdot 0.01 "$dump" -o "$data/stream_nonaffine.kinf"
  "$t/kin-gradient" -q "$data/stream_nonaffine.kinf" -o "$data/stream_gradient.kinf"
  s1=$(best "$t/kin-nonaffine -q --gdot 0.01 --to kin $dump > /dev/null")
  s2=$(best "$t/kin-gradient -q --to kin $data/stream_nonaffine.kinf > /dev/null")
  s3=$(best "$t/kin-pdf -q -c eps_s $data/stream_gradient.kinf")
  slowest=$(printf "%s\n" "$s1" "$s2" "$s3" | sort -g | tail -1)
  row() { printf "%s\t%s\t%s\t%s\n" "$1" "$2" "$(awk -v a="$2" -v b="$3" 'BEGIN { printf "%.2f", a / b }')" "$4"; }
  row "kin-gradient alone" "$g" "$g" "kin-gradient alone"
  row "kin-nonaffine | kin-gradient (text)" "$(best "$t/kin-nonaffine -q --gdot 0.01 $dump | $t/kin-gradient -q")" \
    "$g" "kin-gradient alone"
  row "kin-nonaffine --to kin | kin-gradient" "$(best "$t/kin-nonaffine -q --gdot 0.01 --to kin $dump | $t/kin-gradient -q")" \
    "$g" "kin-gradient alone"
  row "stage kin-nonaffine --to kin alone" "$s1" "$slowest" "slowest stage"
  row "stage kin-gradient --to kin alone" "$s2" "$slowest" "slowest stage"
  row "stage kin-pdf alone" "$s3" "$slowest" "slowest stage"
  row "kin-nonaffine | kin-gradient | kin-pdf (text)" \
    "$(best "$t/kin-nonaffine -q --gdot 0.01 $dump | $t/kin-gradient -q | $t/kin-pdf -q -c eps_s")" "$slowest" "slowest stage"
  p3=$(best "$t/kin-nonaffine -q --gdot 0.01 --to kin $dump | $t/kin-gradient -q --to kin | $t/kin-pdf -q -c eps_s")
  row "kin-nonaffine --to kin | kin-gradient --to kin | kin-pdf" "$p3" "$slowest" "slowest stage"
  # The numpy/scipy gradient (bench/gradient_numpy.py, on the same frames as extended XYZ): one
  # stage of numpy against kin's two, so the ratio is a floor of the two stages'.
  if /usr/bin/python3 -c "import scipy" 2> /dev/null; then
    xyz=${dump%.dump}.xyz
    [ -f "$xyz" ] || "$t/kin-convert" -q "$dump" "$xyz"
    here=$(cd "$(dirname "$0")" && pwd)
    np=$(best "env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 $here/gradient_numpy.py $xyz 2 0.01")
    two=$(best "$t/kin-nonaffine -q --gdot 0.01 --to kin $dump | $t/kin-gradient -q")
    row "numpy/scipy gradient (bench/gradient_numpy.py)" "$np" "$two" "kin-nonaffine --to kin | kin-gradient"
    # numpy keeps its gradients in memory; kin's last stage writing them as text (52 MB here) is
    # half its time: the same pipeline with the gradients left as kin frames.
    binary=$(best "$t/kin-nonaffine -q --gdot 0.01 --to kin $dump | $t/kin-gradient -q --to kin > /dev/null")
    row "numpy/scipy gradient (bench/gradient_numpy.py)" "$np" "$binary" "kin-nonaffine --to kin | kin-gradient --to kin"
  fi
  rm -f "$data/stream_nonaffine.kinf" "$data/stream_gradient.kinf"
} > "$out"
column -t -s $'\t' "$out"

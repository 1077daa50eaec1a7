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
# The benchmark programs are not beside kin's H5MD reader process (the tools are).
export KIN_H5MD_READER=${KIN_H5MD_READER:-$build/tools/kin-h5md-reader}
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
  # H5MD read in kin's reader process (kin-h5md-reader, as kin reads it) and in process: reading alone.
  t=$(best_of_3 "$build/tools/kin-info" "$h5")
  printf "kin-info, H5MD in its reader process\t%s\t%s\t%s\n" "$(basename "$h5")" "$t" "$(mb "$t" "$h5")"
  t=$(best_of_3 env KIN_H5MD_READER=in-process "$build/tools/kin-info" "$h5")
  printf "kin-info, H5MD in process\t%s\t%s\t%s\n" "$(basename "$h5")" "$t" "$(mb "$t" "$h5")"
  if /usr/bin/python3 -c "import MDAnalysis" 2> /dev/null; then
    t=$(best_of_3 env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$here/mdanalysis_read.py" "$dump" "$n")
    printf "MDAnalysis LAMMPSDUMP\t%s\t%s\t%s\n" "$(basename "$dump")" "$t" "$(mb "$t" "$dump")"
  fi
  if /usr/bin/python3 -c "import ase" 2> /dev/null; then
    t=$(best_of_3 env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$here/ase_read.py" "$xyz")
    printf "ASE extxyz\t%s\t%s\t%s\n" "$(basename "$xyz")" "$t" "$(mb "$t" "$xyz")"
  fi
} > "$out"
# In-process read loop (Google Benchmark), on one thread and on all cores.
for threads in 1 "$(nproc)"; do
  OMP_NUM_THREADS=$threads "$build/bench/bench_read" "$dump" "$xyz" "$h5" --benchmark_min_time=1 \
    --benchmark_repetitions=3 --benchmark_format=csv 2> /dev/null > "$results/read_loop_$threads.csv"
  # name,iterations,real_time,cpu_time,time_unit,... -> what, file, best seconds of the repetitions
  awk -F, -v t="$threads" 'NR > 1 && $1 ~ /^"read\// && $1 !~ /_(mean|median|stddev|cv)"$/ {
      split($1, part, "/"); f = part[2]; s = $3 / 1000;
      if (!(f in best) || s < best[f]) best[f] = s }
    END { for (f in best) printf "kin read loop, %s thread%s\t%s\t%.4f\n", t, (t == 1 ? "" : "s"), f, best[f] }' \
    "$results/read_loop_$threads.csv" | while IFS=$'\t' read -r what f secs; do
      printf "%s\t%s\t%s\t%s\n" "$what" "$f" "$secs" "$(mb "$secs" "$data/$f")"
    done >> "$out"
done

# H5MD in kin's reader process against in process, alternated runs (the shared machine's load).
bash "$here/h5md_process.sh" "$build" "$h5" 20 > "$results/h5md_process.txt"

# Ratios against the baselines, from this run.
awk -F'\t' 'NR > 3 { t[$1 "|" $2] = $3 }
  END {
    m = t["MDAnalysis LAMMPSDUMP|" f1]; a = t["ASE extxyz|" f2];
    for (k in t) {
      split(k, p, "|");
      if (p[1] ~ /^kin/ && p[2] == f1 && m > 0) printf "MDAnalysis / (%s on the dump)\t%.1f\n", p[1], m / t[k];
      if (p[1] ~ /^kin/ && p[2] == f2 && a > 0) printf "ASE / (%s on the extxyz)\t%.1f\n", p[1], a / t[k];
    }
    c = t["kin-info, H5MD in its reader process|" f3]; i = t["kin-info, H5MD in process|" f3];
    if (i > 0) printf "H5MD in its reader process / in process (kin-info)\t%.2f\n", c / i;
  }' f1="$(basename "$dump")" f2="$(basename "$xyz")" f3="$(basename "$h5")" "$out" | sort > "$results/ratios.tsv"
{ echo; printf "ratio\tvalue\n"; cat "$results/ratios.tsv"; } >> "$out"
column -t -s $'\t' "$out"

# The velocity gradient (issue 3): kin-gradient end to end (read the stream, compute, write it)
# and the library call alone, against the numpy/scipy version, on the same extended XYZ.
# The trajectory has no shear_rate in its frames; its Lees-Edwards rate is 0.01.
grad=$results/gradient.tsv
{
  echo "# tool=bench/run.sh gradient n=$n frames=$frames cutoff=2 shear_rate=0.01"
  printf "what\tseconds\tgrains_per_s\n"
  for threads in 1 "$(nproc)"; do
    t=$(best_of_3 env OMP_NUM_THREADS=$threads "$build/tools/kin-gradient" -q --gdot 0.01 "$xyz")
    printf "kin-gradient end to end, %s thread(s)\t%s\t%s\n" "$threads" "$t" "$(awk -v t="$t" -v g=$((n * frames)) 'BEGIN { printf "%.0f", g / t }')"
  done
  for threads in 1 "$(nproc)"; do
    OMP_NUM_THREADS=$threads "$build/bench/bench_gradient" "$xyz" 0.01 --benchmark_min_time=1 --benchmark_format=csv 2> /dev/null |
      awk -F, -v t="$threads" 'NR == 2 { printf "library VelocityGradient::apply, %s thread(s)\t-\t%.0f\n", t, $(NF) }'
  done
  if /usr/bin/python3 -c "import scipy" 2> /dev/null; then
    t0=$(date +%s.%N)
    env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$here/gradient_numpy.py" "$xyz" 2 0.01 > /dev/null
    t1=$(date +%s.%N)
    t=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f", b - a }')
    printf "numpy/scipy (cKDTree + least squares)\t%s\t%s\n" "$t" "$(awk -v t="$t" -v g=$((n * frames)) 'BEGIN { printf "%.0f", g / t }')"
  fi
} > "$grad"
column -t -s $'\t' "$grad"

# REV curves and correlation against numpy/scipy (bench/rev_corr_numpy.py) on the extended XYZ
# trajectory; numpy's C(Delta) is timed on a few frames (it takes seconds per frame) and
# scaled per frame.
rc=$results/rev_corr.tsv
{
  echo "# tool=bench/run.sh rev+corr n=$n frames=$frames column=vy widths=2..40d deltas=0..20d/0.5d"
  printf "what\tseconds\tframes\tseconds_per_frame\n"
  t=$(best_of_3 "$build/tools/kin-pdf" -q -c vy --range -1:1 "$xyz"); printf "kin-pdf (reading, for scale)\t%s\t%s\t-\n" "$t" "$frames"
  t=$(best_of_3 "$build/tools/kin-rev" -q -c vy --cells tiled "$xyz"); printf "kin-rev, 39 widths\t%s\t%s\t-\n" "$t" "$frames"
  t=$(best_of_3 "$build/tools/kin-corr" -q -c vy --frames 0:10 "$xyz"); printf "kin-corr, 41 deltas\t%s\t10\t-\n" "$t"
  if /usr/bin/python3 -c "import scipy" 2> /dev/null; then
    py() { env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$here/rev_corr_numpy.py" "$@"; }
    t=$(best_of_3 py rev "$xyz" vy); printf "numpy REV, 39 widths\t%s\t%s\t-\n" "$t" "$frames"
    t0=$(date +%s.%N); py corr "$xyz" vy 2 > /dev/null; t1=$(date +%s.%N)
    printf "numpy/scipy C(Delta), 41 deltas\t%s\t2\t-\n" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f", b - a }')"
  fi
} > "$rc"
column -t -s $'\t' "$rc"

# Other groups' files (issue 12): a 10^5-particle, 50-frame .vtu series as VTK writes it
# (appended raw data, zlib; bench/make_vtu_series.py) read whole by kin (kin-info reads every
# frame), by VTK's own reader and by meshio (bench/vtk_read.py: points and every array as
# numpy arrays).
vt=$results/vtk_read.tsv
if /usr/bin/python3 -c "import vtk, meshio" 2> /dev/null; then
  series=$data/vtu_100000x50
  [ -f "$series/series.pvd" ] || /usr/bin/python3 "$here/make_vtu_series.py" "$series" 100000 50
  {
    echo "# tool=bench/run.sh vtk n=100000 frames=50 bytes=$(du -sb "$series" | cut -f1)"
    printf "what\tseconds\tratio_to_kin\n"
    tk=$(best_of_3 "$build/tools/kin-info" "$series/series.pvd")
    tv=$(best_of_3 /usr/bin/python3 "$here/vtk_read.py" vtk "$series"/series_*.vtu)
    tm=$(best_of_3 /usr/bin/python3 "$here/vtk_read.py" meshio "$series"/series_*.vtu)
    printf "kin (kin-info series.pvd)\t%s\t1\n" "$tk"
    printf "VTK vtkXMLUnstructuredGridReader (python3-vtk9)\t%s\t%s\n" "$tv" "$(awk -v a="$tv" -v b="$tk" 'BEGIN { printf "%.2f", a / b }')"
    printf "meshio.read\t%s\t%s\n" "$tm" "$(awk -v a="$tm" -v b="$tk" 'BEGIN { printf "%.2f", a / b }')"
  } > "$vt"
  column -t -s $'\t' "$vt"
fi

# 3D against 2D per grain (issue 12): the same number of grains and frames, 2D at 1.25 grains
# per d^2 and 3D at 1.15 per d^3 (bench_make_trajectory ... 3d), full-precision extended XYZ.
d3=$results/3d_vs_2d.tsv
for d in 2 3; do
  t=$data/flow${d}d_10000x20
  [ -f "$t.xyz" ] || { "$build/bench/bench_make_trajectory" 10000 20 "$t.dump" full $([ $d = 3 ] && echo 3d) &&
    "$build/tools/kin-convert" -q "$t.dump" "$t.xyz" && rm "$t.dump"; }
done
{
  echo "# tool=bench/run.sh 3d n=10000 frames=20 (same grains and frames in 2D and 3D: the time ratio is the per-grain ratio)"
  printf "what\t2D_seconds\t3D_seconds\tratio_3D_to_2D\n"
  for tool in "kin-gradient -q --gdot 0.01" "kin-rev -q -c vy" "kin-corr -q -c vy" "kin-pdf -q -c vy --range -1:1"; do
    # shellcheck disable=SC2086
    t2=$(best_of_3 "$build/tools/"$tool "$data/flow2d_10000x20.xyz")
    # shellcheck disable=SC2086
    t3=$(best_of_3 "$build/tools/"$tool "$data/flow3d_10000x20.xyz")
    printf "%s\t%s\t%s\t%s\n" "$tool" "$t2" "$t3" "$(awk -v a="$t3" -v b="$t2" 'BEGIN { printf "%.2f", a / b }')"
  done
} > "$d3"
column -t -s $'\t' "$d3"

# Merging is cheap (issue 13): the trajectory's frames as 100 parts (--shard K/100), each part's
# REV (39 widths) and PDF (80 bins) table computed, then the 100 tables merged by kin-merge;
# the merge against the sum of the parts' computing.
mg=$results/merge.tsv
parts=100
{
  echo "# tool=bench/run.sh merge n=$n frames=$frames parts=$parts"
  printf "what\tcompute_seconds\tmerge_seconds\tmerge_over_compute\n"
  for what in rev pdf; do
    rm -rf "$data/parts" && mkdir -p "$data/parts"
    t0=$(date +%s.%N)
    for k in $(seq "$parts"); do
      if [ "$what" = rev ]; then
        # (--diameter: this trajectory's radii change from frame to frame, so each part would
        # take its first frame's mean as d, and kin-merge refuses widths in other units)
        "$build/tools/kin-rev" -q -c vy --diameter 1 --shard "$k/$parts" "$xyz" > "$data/parts/$k.tsv"
      else
        "$build/tools/kin-pdf" -q -c vy --bins 80 --range -1:1 --shard "$k/$parts" "$xyz" > "$data/parts/$k.tsv"
      fi
    done
    t1=$(date +%s.%N)
    t=$(best_of_3 "$build/tools/kin-merge" -q -o "$data/parts/merged.tsv" $(seq -f "$data/parts/%g.tsv" "$parts"))
    printf "%s\t%s\t%s\t%s\n" "kin-$what" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')" "$t" \
      "$(awk -v a="$t0" -v b="$t1" -v m="$t" 'BEGIN { printf "%.4f", m / (b - a) }')"
  done
  rm -rf "$data/parts"
} > "$mg"
column -t -s $'\t' "$mg"

# One read for several statistics (issue 23): kin-stats computing a PDF, REV curves, C along y
# and the pair-velocity PDF of the 10^4-grain 2D file in one pass, against the separate tools
# (kin-pdf, kin-rev, kin-corr, kin-pairs | kin-pdf) run one after the other on it.
st=$results/stats.tsv
f2=$data/flow2d_10000x20.xyz
separate() {
  "$build/tools/kin-pdf" -q -c vy --bins 80 "$f2" > /dev/null
  "$build/tools/kin-rev" -q -c vy "$f2" > /dev/null
  "$build/tools/kin-corr" -q -c vy "$f2" > /dev/null
  "$build/tools/kin-pairs" -q --gdot 0.01 "$f2" | "$build/tools/kin-pdf" -q -c dvy --bins 80 > /dev/null
}
{
  echo "# tool=bench/run.sh stats n=10000 frames=20 (2D)"
  printf "what\tseconds\tratio_to_kin_stats\n"
  ts=$(best_of_3 "$build/tools/kin-stats" -q "$f2" --pdf "/dev/null -c vy --bins 80" --rev "/dev/null -c vy" \
    --corr "/dev/null -c vy" --pairs-pdf "/dev/null -c dvy --bins 80 --gdot 0.01")
  tt=$(best_of_3 separate)
  printf "kin-stats (pdf, rev, corr, pairs-pdf)\t%s\t1\n" "$ts"
  printf "separate tools\t%s\t%s\n" "$tt" "$(awk -v a="$tt" -v b="$ts" 'BEGIN { printf "%.2f", a / b }')"
} > "$st"
column -t -s $'\t' "$st"

# Pipelines with text or kin's binary frames between the tools (issue 26).
"$here/stream.sh" "$build"

# The Python module against the tools and numpy (issue 27).
"$here/python.sh" "$build"

# kin-msd against MDAnalysis's EinsteinMSD (issue 24).
"$here/msd.sh" "$build"

# The reference DEM against LAMMPS, and its rheology.
"$here/dem/run.sh" "$build"

#!/usr/bin/env bash
# kin-msd and kin-vacf on a DEM run: parts of the origins (--shard K/N) merge into the unsplit
# table; the first origin alone; C(0) = 1; Green-Kubo on a longer run; frames they cannot follow
# are refused in one line.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
same=$(cd "$(dirname "$0")" && pwd)/same_table.py
cd "$work"
"$TOOLS/kin-shear" -q -I 0.1 -N 400 -L 20 --preshear 0.5 --strain 1.1 --every 0.1 -o run.xyz
expect_status 0 "$TOOLS/kin-msd" -q --max-lag 5 --blocks 2 run.xyz
cp "$work/out" all.tsv
grep -q '^# D_y=' all.tsv && pass || fail "no D_y in $(head -20 all.tsv)"
for n in 2 3 7; do
  parts=()
  for k in $(seq "$n"); do
    "$TOOLS/kin-msd" -q --max-lag 5 --blocks 2 --shard "$k/$n" run.xyz > "p$k.tsv" || fail "part $k/$n"
    parts+=("p$k.tsv")
  done
  "$TOOLS/kin-merge" "${parts[@]}" > merged.tsv || fail "merging $n parts"
  python3 "$same" all.tsv merged.tsv > diff.txt && pass || fail "$n parts: $(cat diff.txt)"
  rm -f p*.tsv
done
# kin-vacf: C = 1 at lag 0, and its parts merge too.
"$TOOLS/kin-nonaffine" -q run.xyz > na.xyz
expect_status 0 "$TOOLS/kin-vacf" -q --max-lag 4 --blocks 2 na.xyz
cp "$work/out" vacf.tsv
[ "$("$TOOLS/kin-table" vacf.tsv -c C_dvx,C_dvy -w lag=0)" = $'1\t1' ] && pass || fail "C(0): $(head -20 vacf.tsv)"
for k in 1 2 3; do "$TOOLS/kin-vacf" -q --max-lag 4 --blocks 2 --shard "$k/3" na.xyz > "v$k.tsv"; done
"$TOOLS/kin-merge" v1.tsv v2.tsv v3.tsv > vmerged.tsv && python3 "$same" vacf.tsv vmerged.tsv > diff.txt && pass ||
  fail "kin-vacf parts: $(cat diff.txt)"
# The same part twice is refused (its origins are in both).
"$TOOLS/kin-msd" -q --max-lag 5 --blocks 2 --shard 1/2 run.xyz > p1.tsv
cp p1.tsv copy.tsv
expect_status 1 "$TOOLS/kin-merge" p1.tsv copy.tsv
# --origin first: lag k is the displacement from frame 0, one origin each.
expect_status 0 "$TOOLS/kin-msd" -q --max-lag 10 --origin first --blocks 1 run.xyz
[ "$("$TOOLS/kin-table" "$work/out" -c origins | sort -u)" = 1 ] && pass || fail "--origin first: $(cat "$work/out")"

# Green-Kubo on a DEM run (I = 0.1, 600 grains, 12 strains in 600 frames): the integral of the
# unnormalised VACF of the velocity fluctuations equals kin-msd's D, per component, within two
# combined errors from blocks of origins (measured: x 0.0343 +- 0.0054 against 0.0317 +- 0.0029,
# y 0.0132 +- 0.0015 against 0.0137 +- 0.0008; a factor 2 in either fails).
"$TOOLS/kin-shear" -q -I 0.1 -N 600 -L 27 --preshear 1 --strain 12 --every 0.02 -o long.xyz
"$TOOLS/kin-nonaffine" -q long.xyz -o long_na.xyz
"$TOOLS/kin-vacf" -q --max-lag 150 --blocks 5 long_na.xyz > gk_vacf.tsv || fail "kin-vacf on the long run"
"$TOOLS/kin-msd" -q --max-lag 150 --blocks 5 long.xyz > gk_msd.tsv || fail "kin-msd on the long run"
for a in x y; do
  read -r g ge < <("$TOOLS/kin-table" gk_vacf.tsv -k "dv$a.integral,dv$a.integral_error")
  read -r d de < <("$TOOLS/kin-table" gk_msd.tsv -k "D_$a,D_${a}_error")
  awk -v g="$g" -v ge="$ge" -v d="$d" -v de="$de" 'BEGIN { x = g - d; exit !(x * x <= 4 * (ge * ge + de * de) && d > 0) }' &&
    pass || fail "Green-Kubo along $a: integral $g +- $ge, D $d +- $de"
done
rm -f long.xyz long_na.xyz

# A LAMMPS dump of the run carries no shear rate: its tilted box is refused (the affine motion
# would count as nonaffine), and with --gdot it gives the run's table.
"$TOOLS/kin-convert" -q run.xyz run.dump
expect_status 1 "$TOOLS/kin-msd" -q --max-lag 5 --blocks 2 run.dump
grep -q "give --gdot" "$work/err" && pass || fail "tilted dump without a rate: $(cat "$work/err")"
expect_status 0 "$TOOLS/kin-msd" -q --max-lag 5 --blocks 2 --gdot 0.1 run.dump
grep -v '^# part=' all.tsv > all_frames.tsv && grep -v '^# part=' "$work/out" > dump_frames.tsv  # (other files)
python3 "$same" all_frames.tsv dump_frames.tsv > diff.txt && pass || fail "--gdot on the dump: $(cat diff.txt)"

# What it cannot follow.
"$TOOLS/kin-convert" -q --columns x,y,vx,vy run.xyz noids.xyz
expect_status 1 "$TOOLS/kin-msd" -q --max-lag 2 noids.xyz
grep -q "no id column" "$work/err" && pass || fail "no ids: $(cat "$work/err")"
"$TOOLS/kin-convert" -q --frames 0:3 run.xyz a.xyz && "$TOOLS/kin-convert" -q --frames 4:8 run.xyz b.xyz
expect_status 1 "$TOOLS/kin-msd" -q --max-lag 2 a.xyz b.xyz
grep -q "not evenly spaced in steps: frame 3 is at step 9810, 8829 expected" "$work/err" && pass || fail "uneven: $(cat "$work/err")"
expect_status 2 "$TOOLS/kin-msd" -q --max-lag 11 run.xyz
expect_stderr "kin-msd: error: --max-lag 11 is not shorter than the run (11 frames)"
finish

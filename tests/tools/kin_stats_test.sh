#!/usr/bin/env bash
# kin-stats: several statistics in one read give, byte for byte, the tables of the separate
# tools (kin-pdf, kin-rev, kin-corr, kin-zones --report), and per block the tables of the same
# tool with --shard K/B --shard-by block; the pair-velocity PDF in process gives the table of
# kin-pairs | kin-pdf but for the lines that say what was read (inputs, part, frames: the pipe's
# table is one frame of pairs).
TOOLS=$1
source "$(dirname "$0")/lib.sh"
same_table=$(cd "$(dirname "$0")" && pwd)/same_table.py
cd "$work"
# 11 frames of a pressure-controlled run: the box height changes from frame to frame.
"$TOOLS/kin-shear" -q -I 0.1 -N 400 -L 20 --preshear 0.5 --strain 1.1 --every 0.1 -o - |
  "$TOOLS/kin-nonaffine" -q | "$TOOLS/kin-gradient" -q -o grad.xyz

pdf="-c dvy,eps_s,w,eps_v --units inertial"
pairs="-c dvy,dvx --units inertial --density 1 --pressure 1"
rev="-c eps_s,w --widths 2:8:1 --threshold 0.95,0.9"
corr="-c dvy --max 6"
expect_status 0 "$TOOLS/kin-stats" -q grad.xyz --pdf "s_pdf.tsv $pdf --fits --bins 20" --pairs-pdf "s_pairs.tsv $pairs --fits --bins 30" \
  --rev "s_rev.tsv $rev" --corr "s_corr.tsv $corr" --corr "s_map.tsv -c dvy --map --grid 2" \
  --zones "s_zones.tsv -c eps_s,w -k 1.5" --blocks 3 --pdf "s_pdf.{block}.tsv $pdf --bins 1" \
  --pairs-pdf "s_pairs.{block}.tsv $pairs --bins 1" --rev "s_rev.{block}.tsv $rev" \
  --corr "s_corr.{block}.tsv $corr"

same() {  # same NAME A B : the two files are byte for byte the same
  if cmp -s "$2" "$3"; then pass; else fail "$1: $(diff "$2" "$3" | head -6)"; fi
}
"$TOOLS/kin-pdf" -q $pdf --fits --bins 20 grad.xyz > pdf.tsv && same "--pdf" pdf.tsv s_pdf.tsv
"$TOOLS/kin-rev" -q $rev grad.xyz > rev.tsv && same "--rev" rev.tsv s_rev.tsv
"$TOOLS/kin-corr" -q $corr grad.xyz > corr.tsv && same "--corr" corr.tsv s_corr.tsv
"$TOOLS/kin-corr" -q -c dvy --map --grid 2 grad.xyz > map.tsv && same "--corr --map" map.tsv s_map.tsv
"$TOOLS/kin-zones" -q -c eps_s,w -k 1.5 --report zones.tsv --report-only grad.xyz && same "--zones" zones.tsv s_zones.tsv
for k in 1 2 3; do
  part="--shard $k/3 --shard-by block"
  "$TOOLS/kin-pdf" -q $part $pdf --bins 1 grad.xyz > pdf.$k.tsv && same "--pdf block $k" pdf.$k.tsv s_pdf.$k.tsv
  "$TOOLS/kin-rev" -q $part $rev grad.xyz > rev.$k.tsv && same "--rev block $k" rev.$k.tsv s_rev.$k.tsv
  "$TOOLS/kin-corr" -q $part $corr grad.xyz > corr.$k.tsv && same "--corr block $k" corr.$k.tsv s_corr.$k.tsv
done

# The pairs: kin-pairs | kin-pdf reads one table, a frame of every pair; in process, N frames.
without_reading() { grep -v -e '^# inputs=' -e '^# part=' -e '^# frames=' "$1"; }
"$TOOLS/kin-pairs" -q grad.xyz | "$TOOLS/kin-pdf" -q $pairs --fits --bins 30 > pairs.tsv
same "--pairs-pdf" <(without_reading pairs.tsv) <(without_reading s_pairs.tsv)
grep -qx '# frames=11' s_pairs.tsv && pass || fail "--pairs-pdf: $(grep frames= s_pairs.tsv)"
"$TOOLS/kin-pairs" -q --shard 2/3 --shard-by block grad.xyz | "$TOOLS/kin-pdf" -q $pairs --bins 1 > pairs.2.tsv
same "--pairs-pdf block 2" <(without_reading pairs.2.tsv) <(without_reading s_pairs.2.tsv)
# The blocks are distinct parts of the frames, and merge into the whole run's statistic.
"$TOOLS/kin-merge" s_rev.1.tsv s_rev.2.tsv s_rev.3.tsv > merged.tsv &&
  python3 "$same_table" rev.tsv merged.tsv > diff.txt && pass || fail "blocks merged: $(cat diff.txt)"

# Requests that cannot be met are refused before anything is read or written.
expect_status 2 "$TOOLS/kin-stats" grad.xyz --pdf "b.{block}.tsv -c dvy"
expect_stderr "kin-stats: error: --pdf: 'b.{block}.tsv' holds {block}: give --blocks B"
expect_status 2 "$TOOLS/kin-stats" grad.xyz --rev "r.tsv -c eps_s --cells nope"
[ ! -e r.tsv ] && pass || fail "a refused request left r.tsv"
expect_status 2 "$TOOLS/kin-stats" grad.xyz --pdf "grad.xyz -c dvy"
[ "$(head -c 2 grad.xyz)" != "# " ] && pass || fail "the input was overwritten"
expect_status 1 "$TOOLS/kin-stats" grad.xyz --blocks 12 --pdf "b.{block}.tsv -c dvy"
expect_stderr "kin-stats: error: grad.xyz: 11 frames for 12 blocks"
finish

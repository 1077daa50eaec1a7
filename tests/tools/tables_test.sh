#!/usr/bin/env bash
# Every table a kin tool writes (kin-fit weighted too) is read back by kin's table reader with the types its
# '# types=' line declares (kin-info lists the columns it read as name:type), and a table is
# written whole: its rows have as many cells as it has names.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
cd "$work"
"$TOOLS/kin-shear" -q -I 0.1 -N 300 -L 16 --preshear 0.3 --strain 0.3 --every 0.1 -o run.xyz
"$TOOLS/kin-nonaffine" -q run.xyz | "$TOOLS/kin-gradient" -q -o grad.xyz
"$TOOLS/kin-pdf" -q -c dvy,eps_s --fits grad.xyz > pdf.tsv
"$TOOLS/kin-pairs" -q run.xyz > pairs.tsv
"$TOOLS/kin-rev" -q -c eps_s,w --widths 2:6:1 grad.xyz > rev.tsv
"$TOOLS/kin-fit" -q -x W -y sigma rev.tsv > fit.tsv
"$TOOLS/kin-corr" -q -c dvy grad.xyz > corr.tsv
"$TOOLS/kin-corr" -q -c dvy --map grad.xyz > map.tsv
"$TOOLS/kin-zones" -q -c eps_s,w --report zones.tsv -o zoned.xyz grad.xyz
"$TOOLS/kin-grid" -q -c eps_s --cell 1 grad.xyz > grid.tsv
"$TOOLS/kin-meta" -q run.xyz > meta.tsv
"$TOOLS/kin-merge" -q rev.tsv > merged.tsv
"$TOOLS/kin-blocks" -q -c friction_coefficient --blocks 2 meta.tsv > blocks.tsv
"$TOOLS/kin-fit" -q -x W -y sigma -e cells rev.tsv > weighted.tsv
for t in pdf pairs rev fit corr map zones grid meta merged blocks weighted; do
  want=$(awk -F'\t' '/^# types=/ { n = split(substr($0, 9), ty, " ") } !/^#/ && !seen { seen = 1
    for (k = 1; k <= NF; k++) print $k ":" ty[k] }' "$t.tsv" | sort | tr '\n' ' ')
  expect_status 0 "$TOOLS/kin-info" "$t.tsv"
  # (as frames, kin's own column names come first: compared as sets)
  got=$(sed -n 's/^columns: //p' "$work/out" | tr ' ' '\n' | sort | tr '\n' ' ')
  [ -n "$want" ] && [ "$got" = "$want" ] && pass || fail "$t.tsv: read as '$got', written as '$want'"
  awk -F'\t' '!/^#/ && NF > 0 { if (!n) n = NF; else if (NF != n) bad = 1 } END { exit bad || !n }' "$t.tsv" && pass ||
    fail "$t.tsv: rows of other lengths than its names"
done
# Text, integer and NaN cells come back as they were written, through a table and out again.
printf '# types=text integer real\nname\tcount\tvalue\na\t3\tnan\nb\t-7\t0.1\n' > mixed.tsv
expect_status 0 "$TOOLS/kin-convert" mixed.tsv --to extxyz
grep -q 'Properties=name:S:1:count:I:1:value:R:1' "$work/out" && pass || fail "types lost: $(sed -n 2p "$work/out")"
[ "$(tail -n 2 "$work/out" | tr -s ' \t' ' ')" = "$(printf 'a 3 nan\nb -7 0.1')" ] && pass ||
  fail "cells changed: $(tail -n 2 "$work/out")"
# A TSV without kin's '#' lines (pandas' to_csv(sep="\t", index=False), a spreadsheet) is a table.
printf 'I\tsigma\n0.01\t0.03\n0.1\t0.12\n1\t0.5\n' > plain.tsv
expect_status 0 "$TOOLS/kin-fit" -x I -y sigma plain.tsv
[ "$(grep -v '^#' "$work/out" | awk -F'\t' 'NR == 2 { print $6 }')" = 3 ] && pass || fail "plain TSV not fitted: $(cat "$work/out")"
finish

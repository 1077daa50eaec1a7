#!/usr/bin/env bash
# kin-blocks: block errors by arithmetic (block values 1, 2, 3: mean 2, error 1/sqrt(3); the
# series 1..12 in 3 blocks: means 2.5, 6.5, 10.5, error 4/sqrt(3)), the errors of a run's blocks
# of frames as the blocks' own spread, and bad input in one line.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
cd "$work"
for k in 1 2 3; do printf '# tool=hand\n# s=%s\nx\n1\n' "$k" > b$k.tsv; done
expect_status 0 "$TOOLS/kin-blocks" -k s b1.tsv b2.tsv b3.tsv
row=$(grep -v '^#' "$work/out" | awk -F'\t' 'NR == 2 { printf "%s %.15g %.15g %s", $1, $2, $3, $4 }')
want=$(awk 'BEGIN { printf "s 2 %.15g 3", 1 / sqrt(3) }')
[ "$row" = "$want" ] && pass || fail "-k: got '$row', want '$want'"
{ printf '# tool=hand\nframe\tmu\n'; for i in $(seq 12); do printf '%d\t%d\n' "$i" "$i"; done; } > series.tsv
expect_status 0 "$TOOLS/kin-blocks" -c mu --blocks 3 series.tsv
row=$(grep -v '^#' "$work/out" | awk -F'\t' 'NR == 2 { printf "%s %.15g %.15g %s %s", $1, $2, $3, $4, $5 }')
want=$(awk 'BEGIN { printf "mu 6.5 %.15g 3 4", 4 / sqrt(3) }')
[ "$row" = "$want" ] && pass || fail "-c: got '$row', want '$want'"
# A run in 3 blocks of frames: the error of sigma(v_y) is the spread of the blocks' own values.
"$TOOLS/kin-shear" -q -I 0.3 -N 300 -L 15 --preshear 0.3 --strain 0.9 --every 0.1 -o run.xyz
"$TOOLS/kin-nonaffine" -q run.xyz > na.xyz
for k in 1 2 3; do "$TOOLS/kin-pdf" -q -c dvy --bins 1 --shard $k/3 --shard-by block na.xyz > pdf.$k.tsv; done
want=$(for k in 1 2 3; do sed -n 's/^# dvy.std=//p' pdf.$k.tsv; done |
  awk '{ s += $1; q += $1 * $1; n++ } END { m = s / n; printf "%.10g", sqrt((q - n * m * m) / (n - 1) / n) }')
expect_status 0 "$TOOLS/kin-blocks" -k dvy.std pdf.1.tsv pdf.2.tsv pdf.3.tsv
got=$(grep -v '^#' "$work/out" | awk -F'\t' 'NR == 2 { printf "%.10g", $3 }')
[ "$got" = "$want" ] && pass || fail "dvy.std's error $got, the blocks give $want"
expect_status 1 "$TOOLS/kin-blocks" -k nosuch b1.tsv b2.tsv
expect_stderr "kin-blocks: error: b1.tsv: no 'nosuch' in the table's header"
expect_status 1 "$TOOLS/kin-blocks" -c mu --blocks 13 series.tsv
expect_stderr "kin-blocks: error: series.tsv: 12 rows of 'mu', fewer than 13 blocks"
expect_status 2 "$TOOLS/kin-blocks" -c mu series.tsv
expect_status 2 "$TOOLS/kin-blocks" -k s b1.tsv
expect_status 0 "$TOOLS/kin-blocks" --help
finish

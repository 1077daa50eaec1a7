#!/usr/bin/env bash
# kin-corr, kin-zones and kin-grid from the shell, on a kin-shear stream: thread-independent
# output, the tables' invariants, and bad input.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
cd "$work"
"$TOOLS/kin-shear" -q -I 0.1 -N 800 -L 28 --preshear 0.5 --strain 0.3 --every 0.1 -o - |
  "$TOOLS/kin-nonaffine" -q | "$TOOLS/kin-gradient" -q -o flow.xyz

# kin-corr: the same bytes on 1 and 2 threads; C(0) is the largest; the map is 1 at zero offset.
expect_status 0 env OMP_NUM_THREADS=1 "$TOOLS/kin-corr" -c dvy --max 10 flow.xyz
cp "$work/out" corr1.tsv
expect_status 0 env OMP_NUM_THREADS=2 "$TOOLS/kin-corr" -c dvy --max 10 flow.xyz
cmp -s corr1.tsv "$work/out" && pass || fail "kin-corr: 1 and 2 threads differ"
grep -q '^# ell=[0-9]' corr1.tsv && pass || fail "kin-corr: no ell in the header"
awk -F'\t' '!/^#/ && $1 != "delta" { if (first == "") first = $2; else if ($2 > first) bad = 1 } END { exit bad }' corr1.tsv &&
  pass || fail "kin-corr: C(0) is not the largest"
expect_status 0 "$TOOLS/kin-corr" -c dvy --map flow.xyz
awk -F'\t' '$1 == "0" && $2 == "0" { found = 1; if ($5 < 0.999999999 || $5 > 1.000000001) bad = 1 } END { exit !found || bad }' "$work/out" &&
  pass || fail "kin-corr --map: C(0, 0) is not 1"
grep -q '^# ell_y=[0-9]' "$work/out" && pass || fail "kin-corr --map: no ell_y"
expect_status 1 "$TOOLS/kin-corr" -c nosuch flow.xyz
expect_stderr "kin-corr: error: flow.xyz: frame 0: no column 'nosuch'"
expect_status 2 "$TOOLS/kin-corr" flow.xyz

# kin-zones: a zone column per column, and a column coincides with itself fully.
expect_status 0 "$TOOLS/kin-zones" -c eps_s,w --report zones.tsv -o zoned.xyz flow.xyz
grep -q 'eps_s_zone:I:1' zoned.xyz && grep -q 'w_zone:I:1' zoned.xyz && pass || fail "kin-zones: no zone columns"
awk -F'\t' '$1 == $2 && $1 != "a" && $5 != 1 { bad = 1 } END { exit bad }' zones.tsv && pass ||
  fail "kin-zones: a column does not coincide with itself"
awk -F'\t' '$1 == "eps_s" && $2 == "w" { ok = ($3 > 0.01 && $3 < 0.1) } END { exit !ok }' zones.tsv && pass ||
  fail "kin-zones: outlier fraction out of range"
expect_status 2 "$TOOLS/kin-zones" -c eps_s --report - flow.xyz
# --report-only: the same report, to a file or stdout, and no frames.
expect_status 0 "$TOOLS/kin-zones" -c eps_s,w --report only.tsv --report-only flow.xyz
cmp -s zones.tsv only.tsv && pass || fail "kin-zones --report-only: another report: $(diff zones.tsv only.tsv | head -5)"
[ ! -s "$work/out" ] && pass || fail "kin-zones --report-only wrote frames"
expect_status 0 "$TOOLS/kin-zones" -c eps_s,w --report - --report-only flow.xyz
cmp -s zones.tsv "$work/out" && pass || fail "kin-zones --report - --report-only: another report"
expect_status 2 "$TOOLS/kin-zones" -c eps_s --report-only flow.xyz
expect_stderr "kin-zones: error: --report-only: needs --report FILE"
expect_status 2 "$TOOLS/kin-zones" -c eps_s --report z.tsv --report-only -o z.xyz flow.xyz
expect_stderr "kin-zones: error: --report-only: writes no frames for -o"
expect_status 1 "$TOOLS/kin-zones" -c nosuch -o none.xyz flow.xyz
expect_stderr "kin-zones: error: flow.xyz: frame 0: no column 'nosuch'"

# kin-grid: every grain lands in one cell.
expect_status 0 "$TOOLS/kin-grid" -c dvy --cell 2 --frames 0:1 flow.xyz
total=$(awk -F'\t' '!/^#/ && NF == 5 && $1 != "frame" { s += $5 } END { print s }' "$work/out")
[ "$total" = 800 ] && pass || fail "kin-grid: counts add up to $total, not 800"
expect_status 1 "$TOOLS/kin-grid" -c nosuch flow.xyz
for t in kin-corr kin-zones kin-grid; do expect_status 0 "$TOOLS/$t" --help; done
finish

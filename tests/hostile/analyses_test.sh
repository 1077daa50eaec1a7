#!/usr/bin/env bash
# Hostile input, the analyses (issue 15, items 11, 12, 15, 17): nothing to histogram is an
# error, not an invented histogram; requests the data cannot justify are refused with the
# numbers before anything is allocated; errors name the file and frame; a failed run leaves
# no output behind.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
"$TOOLS/kin-gradient" -q s.xyz > g.xyz
header=$(grep -n '^ITEM: ATOMS' s.dump | head -1 | cut -d: -f1)

# 11. A column of NaN only; a column of equal values with --fits.
awk -v h="$header" '/^ITEM: ATOMS/ { a = 1; print; next } /^ITEM:/ { a = 0 } a { $7 = "nan" } { print }' s.dump > nanvx.dump
expect_status 1 "$TOOLS/kin-pdf" -c vx nanvx.dump
expect_stderr "kin-pdf: error: column 'vx' has nothing to histogram: all 363 of its values are NaN"
expect_no_stdout
awk -v h="$header" '/^ITEM: ATOMS/ { a = 1; print; next } /^ITEM:/ { a = 0 } a { $7 = 0.25 } { print }' s.dump > flatvx.dump
expect_status 0 "$TOOLS/kin-pdf" -c vx --fits flatvx.dump
grep -q -- '-nan' "$work/out" && fail "kin-pdf --fits printed -nan" || pass
expect_stderr_has "standard deviation 0 (every value equal): its normal and Laplace densities are nan"

# 12. Requests the data cannot justify: refused at once, with the numbers.
awk 'NR == 10 { $2 = 1e8 } NR == 11 { $2 = 1e8 } { print }' s.dump > bigbox.dump
expect_status 1 timeout 60 "$TOOLS/kin-grid" -c vx --cell 1 --diameter 1 bigbox.dump
expect_stderr "kin-grid: error: bigbox.dump: frame 0: a grid of 1e+08 x 1e+08 cells for 121 grains is over 1000 cells a grain: raise --cell"
expect_no_stdout
"$TOOLS/kin-nonaffine" -q s.xyz > na.xyz
expect_status 2 "$TOOLS/kin-corr" -c dvy --step 1e-7 na.xyz
expect_stderr "kin-corr: error: --step: --max 20 in steps of 1e-07 is over 100000 separations"
expect_status 2 "$TOOLS/kin-corr" -c dvy --max 1e9 na.xyz
expect_status 1 timeout 60 "$TOOLS/kin-corr" -c dvy --map --grid 1e-4 na.xyz
expect_stderr_has "na.xyz: frame 0: a correlation map of 120799 x 169553 cells for 200 grains is over 1000 cells a grain"

# 15. Errors name the file, and the frame or line.
awk 'NR == 10 || NR == 11 { $2 = 1e6 } { print }' s.dump > widebox.dump
expect_status 2 "$TOOLS/kin-rev" -c vx --widths 2 --diameter 1 widebox.dump
expect_stderr "kin-rev: error: widebox.dump: frame 0: cell width 2 is too small for the box (2.5e+11 cells, over 2^32)"
# Issue 22, item 8: cell counts past what a size_t holds, and cells past a ulimit, refused.
expect_status 2 "$TOOLS/kin-rev" -c vx --widths 1e-20 --frames 0 s.dump
expect_stderr "kin-rev: error: s.dump: frame 0: cell width 1e-20 is too small for the box (1.44e+42 cells, over 2^32)"
"$TOOLS/kin-rev" -q -c eps_s --widths 2:4:1 g.xyz > a.tsv
"$TOOLS/kin-rev" -q -c eps_s --widths 2:5:1 g.xyz > b.tsv
expect_status 1 "$TOOLS/kin-merge" a.tsv b.tsv
expect_stderr "kin-merge: error: b.tsv: widths differs: 2,3,4,5 here, 2,3,4 in the first table"
awk -F'\t' -v OFS='\t' '!/^#/ && $1 == "eps_s" && $2 == 3 { $8 = "25x" } { print }' a.tsv > bad.tsv
line=$(grep -n '^eps_s	3	' bad.tsv | cut -d: -f1)
expect_status 1 "$TOOLS/kin-merge" a.tsv bad.tsv
expect_stderr "kin-merge: error: bad.tsv:$line: column 'sigma_sum': '25x' is not a number"
sed '2s/pressure=1/pressure=25x/' s.xyz > pressure.xyz
expect_status 1 "$TOOLS/kin-pdf" -c vx --units inertial pressure.xyz
expect_stderr "kin-pdf: error: pressure.xyz: frame 0: metadata 'pressure' is not a number: '25x'"
expect_status 1 "$TOOLS/kin-convert" s.xyz --columns id,nosuch
expect_stderr "kin-convert: error: s.xyz: frame 0: no column 'nosuch' in the frame"
# Memory that cannot be had: the file and the frame are named (a 120 MB limit on a 160 MB request
# that passes the data checks).
# (Not under AddressSanitizer, whose shadow memory alone is past any such limit.)
if [ -z "${ASAN_OPTIONS:-}" ]; then
  expect_status 1 bash -c "ulimit -v 120000; exec \"$TOOLS/kin-corr\" -q -c dvy --max 8 --step 0.00008 na.xyz"
  expect_stderr "kin-corr: error: na.xyz: frame 0: the correlation of 200 grains at 100001 separations needs 160 MB, more than the 123 MB this process may have (ulimit)"
  expect_status 2 bash -c "ulimit -v 400000; exec \"$TOOLS/kin-rev\" -q -c vx --widths 1e-3 --frames 0 s.dump"
  expect_stderr_has "kin-rev: error: s.dump: frame 0: REV cells of side 0.001 needs"
  # Issue 22, item 30: neighbour cells bounded by the grains, not the box: 300 grains in a box
  # 10^5 wide took 19.5 GB (cells of the cutoff); now a few MB, run under a 500 MB limit.
  awk 'BEGIN { srand(3); print "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n300\nITEM: BOX BOUNDS pp pp pp\n0 100000\n0 100000\n-0.5 0.5\nITEM: ATOMS id type x y vx vy radius"
    for (i = 1; i <= 300; i++) printf "%d 1 %.6f %.6f %.4f %.4f 0.5\n", i, rand() * 1e5, rand() * 1e5, rand(), rand() }' > sparse.dump
  expect_status 0 bash -c "ulimit -v 500000; exec \"$TOOLS/kin-gradient\" --gdot 0 sparse.dump"
  expect_stderr_has "grains 300, NaN: 300 with too few neighbours"
fi

# 17. A run that fails leaves no output: nothing on stdout, no file.
expect_status 1 "$TOOLS/kin-pairs" --cutoff 1e9 s.xyz
expect_no_stdout
head -c 60000 s.xyz > cut.xyz
expect_status 1 "$TOOLS/kin-grid" -c vx cut.xyz
expect_no_stdout
expect_status 1 "$TOOLS/kin-zones" -c eps_s -o z.xyz --report nodir/r.tsv g.xyz
expect_stderr "kin-zones: error: nodir/r.tsv: cannot create: No such file or directory"
[ ! -e z.xyz ] && pass || fail "kin-zones wrote z.xyz, then failed"
expect_status 1 "$TOOLS/kin-rev" -c eps_s,nosuch g.xyz
expect_no_stdout
# Issue 22, items 23-25: widths with no whole cell, separations past half the box, a shear in xz.
# (s.xyz's box is 12.08 x 16.96 d.)
expect_status 2 "$TOOLS/kin-rev" -c vx --widths 2:40:1 s.xyz
expect_stderr "kin-rev: error: s.xyz: frame 0: --widths: W = 40 d has no whole cell in the box (12.0799 x 16.9553 d): the largest width that fits is 12.0799 d (or --partial, or --cells tiled)"
expect_status 0 "$TOOLS/kin-rev" -c vx s.xyz
expect_stderr "kin-rev: widths: the default 2:40:1 cut to W <= 12 d: the box is 12.0799 x 16.9553 d (the normalisation is <sigma> at the largest width kept)"
grep -qx '# widths_cut=the default 2:40:1 cut to W <= 12 d: the box is 12.0799 x 16.9553 d' "$work/out" && pass || fail "the table does not say the widths were cut"
awk -F'\t' '$1 == "vx" { last = $2; if ($3 == "nan") bad = 1 } END { exit !(last == 12 && !bad) }' "$work/out" && pass ||
  fail "kin-rev's default widths: rows past the box or NaN: $(grep -v '^#' "$work/out" | tail -2)"
grep -q '^# vx.W0_0.95=[0-9]' "$work/out" && pass || fail "no W0 from the cut widths: $(grep W0 "$work/out")"
expect_status 2 "$TOOLS/kin-rev" -c vx --shard 1/2 s.xyz
expect_stderr_has "give every part of a --shard run the same --widths"
expect_status 0 "$TOOLS/kin-corr" -c dvy na.xyz
expect_stderr "kin-corr: --max: the default 20 d cut to 8 d, within Ly/2 = 8.47764 d (ell integrates C from 0 to it)"
grep -qx '# max=8' "$work/out" && grep -q '^# max_cut=' "$work/out" && pass || fail "kin-corr's table does not say max was cut"
[ "$(grep -v '^#' "$work/out" | tail -1 | cut -f1)" = 8 ] && pass || fail "C along y past Ly/2: $(tail -1 "$work/out")"
expect_status 2 "$TOOLS/kin-corr" -c dvy --max 10 na.xyz
expect_stderr "kin-corr: error: na.xyz: frame 0: --max 10 d is past half the box (Ly/2 = 8.47764 d): beyond it C is that of the periodic image"
awk 'BEGIN { srand(5); print "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n100\nITEM: BOX BOUNDS xy xz yz pp pp pp\n0 13 0\n0 10 2.5\n0 10 0\nITEM: ATOMS id type x y z vx vy vz radius"
  for (i = 1; i <= 100; i++) printf "%d 1 %.6f %.6f %.6f %.4f %.4f %.4f 0.5\n", i, rand() * 10, rand() * 10, rand() * 10, rand(), rand(), rand() }' > xz.dump
expect_status 1 "$TOOLS/kin-corr" -c vz --max 4 xz.dump
expect_stderr "kin-corr: error: xz.dump: frame 0: the box is tilted in xz (a shear in xz?): kin's shear is flow x, gradient y; bring the run to kin's axes first (kin-convert --axes x,z,y for a shear in xz)"
expect_status 0 bash -o pipefail -c "'$TOOLS/kin-convert' -q --axes x,z,y xz.dump - | '$TOOLS/kin-corr' -q -c vz --max 4"
finish

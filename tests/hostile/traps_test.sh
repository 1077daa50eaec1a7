#!/usr/bin/env bash
# 3D and VTK traps (issue 22, items 26-29): notes that say what is so, columns named as users
# read them, every resolved default stated.
TOOLS=$1
source "$(dirname "$0")/lib.sh"

# 27. A .pvd whose pieces have ids: no "no ids" note from the tools that read few columns.
"$TOOLS/kin-convert" -q s.xyz p.pvd
for tool in "kin-pdf -c vx" "kin-rev -c vx --widths 2:4:1" "kin-corr -c vx --max 4" "kin-zones -c vx --report - --report-only"; do
  expect_status 0 $TOOLS/$tool p.pvd
  grep -q "no ids" "$work/err" && fail "$tool says 'no ids' of a .pvd with ids: $(cat "$work/err")" || pass
done
"$TOOLS/kin-convert" -q --columns x,y,vx,vy s.xyz noid.pvd
expect_status 0 "$TOOLS/kin-pdf" -c vx noid.pvd
expect_stderr_has "no ids in the file: ids are the points' order in it, from 1"
# 29. -v states the resolved defaults; a slab along any axis; an empty or outside slab refused.
expect_status 0 "$TOOLS/kin-gradient" -v s.xyz -o g.xyz
expect_stderr_has "kin-gradient: cutoff 1.9867710889113843 (2 d, the default), d = 0.9933855444556922 (the mean of the radius column), at least 3 neighbours"
expect_status 0 "$TOOLS/kin-gradient" -v --cutoff 1.5 --diameter 1.1 s.xyz -o g.xyz
expect_stderr_has "kin-gradient: cutoff 1.5 (--cutoff), d = 1.1 (--diameter)"
# A 3D frame of an affine field vx = z: an x-z map of vx (slab along y) varies along z only.
awk 'BEGIN { srand(2); print "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2000\nITEM: BOX BOUNDS pp pp pp\n0 10\n0 10\n0 10\nITEM: ATOMS id type x y z vx vy vz radius"
  for (i = 1; i <= 2000; i++) { z = rand() * 10; printf "%d 1 %.6f %.6f %.6f %.6f 0 0 0.5\n", i, rand() * 10, rand() * 10, z, z } }' > field3d.dump
expect_status 0 "$TOOLS/kin-grid" -c vx --cell 2 --slab y=2:8 field3d.dump
head -c 2000 "$work/out" | grep -q $'^frame\tx\tz\tvx\tcount$' && pass || fail "a slab along y: not an x-z table: $(grep -v '^#' "$work/out" | head -2)"
awk -F'\t' '!/^#/ && NF == 5 && $1 != "frame" && $5 > 0 { d = $4 - $3; if (d < -1 || d > 1) bad = 1; n++ } END { exit !(n == 25 && !bad) }' "$work/out" &&
  pass || fail "the x-z map of vx = z is not z in each cell: $(grep -v '^#' "$work/out" | head -4)"
expect_status 2 "$TOOLS/kin-grid" -c vx --slab "" field3d.dump
expect_stderr "kin-grid: error: --slab: expected AXIS=A:B (AXIS x, y or z) with A < B (in d), got ''"
expect_status 2 "$TOOLS/kin-grid" -c vx --slab z=20:30 field3d.dump
expect_stderr "kin-grid: error: field3d.dump: frame 0: the slab 20:30 along z is outside the box's [0, 10): no grain is in it"
# 28. 3D gradients as nine scalar columns Lxx ... Lzz (and Dxx ...), not vectors Lx, Dx; angular
# velocity as one vector omega in x, y, z order.
awk '/^ITEM: ATOMS/ { print $0 " omegax omegay omegaz"; next } NR > 9 { print $0 " 0.1 0.2 0.3"; next } { print }' field3d.dump > omega3d.dump
expect_status 0 "$TOOLS/kin-gradient" -q --gdot 0 omega3d.dump
header=$(sed -n 2p "$work/out")
for c in Lxx:R:1 Lxy:R:1 Lzz:R:1 Dxx:R:1 Dyz:R:1 omega:R:3; do
  case "$header" in *"$c"*) pass ;; *) fail "no $c in $header" ;; esac
done
case "$header" in *Lx:R:3* | *Dx:R:3* | *omegaz:R:1*) fail "vectors of tensor rows or a split omega: $header" ;; *) pass ;; esac
# omega's three values in x, y, z order: 0.1 0.2 0.3 follow radius.
sed -n 3p "$work/out" | awk '{ for (k = 1; k <= NF; k++) if ($k == 0.1 && $(k + 1) == 0.2 && $(k + 2) == 0.3) ok = 1 } END { exit !ok }' &&
  pass || fail "omega not in x, y, z order: $(sed -n 3p "$work/out" | cut -c1-200)"
# 26. A VTK file without its box: a shear rate there says it has no images; --box-from (the
# run's extended XYZ, matched by step) and --box give the gradients of the file with the box.
"$TOOLS/kin-convert" -q --frames 1 s.xyz nb.vtp && rm nb_boundingBox.vt?
expect_status 0 "$TOOLS/kin-gradient" --gdot 0.1 nb.vtp -o nb.xyz
expect_stderr_has "the box is not periodic along y: no Lees-Edwards images, only the affine flow uses it"
"$TOOLS/kin-gradient" -q --frames 1 s.xyz | "$TOOLS/kin-convert" -q --columns id,Lxx,Lxy,Lyx,Lyy - direct.xyz
expect_status 0 bash -o pipefail -c "'$TOOLS/kin-gradient' --box-from s.xyz nb.vtp | '$TOOLS/kin-convert' -q --columns id,Lxx,Lxy,Lyx,Lyy - boxed.xyz"
expect_stderr_has "box: boxes from s.xyz, matched by step"
grep -q "a non-periodic box around the points" "$work/err" && fail "the made-up box is still noted: $(cat "$work/err")" || pass
cmp -s <(tail -n +3 direct.xyz) <(tail -n +3 boxed.xyz) && pass || fail "--box-from: other gradients than the file with its box"
[ "$(sed -n 2p direct.xyz | grep -o 'Lattice="[^"]*"')" = "$(sed -n 2p boxed.xyz | grep -o 'Lattice="[^"]*"')" ] && pass ||
  fail "--box-from: another box: $(sed -n 2p boxed.xyz | cut -c1-120)"
"$TOOLS/kin-convert" -q --frames 0 field3d.dump f3.vtp && rm f3_boundingBox.vt?
"$TOOLS/kin-gradient" -q --gdot 0 field3d.dump | "$TOOLS/kin-convert" -q --columns id,Lxz,Lzz - direct3.xyz
expect_status 0 bash -o pipefail -c "'$TOOLS/kin-gradient' -q --gdot 0 --box 0:10,0:10,0:10 f3.vtp | '$TOOLS/kin-convert' -q --columns id,Lxz,Lzz - boxed3.xyz"
cmp -s <(tail -n +3 direct3.xyz) <(tail -n +3 boxed3.xyz) && pass || fail "--box: other gradients than the dump with its box"
expect_status 0 "$TOOLS/kin-convert" --periodic x,y field3d.dump -
sed -n 2p "$work/out" | grep -q 'pbc="T T F"' && pass || fail "--periodic x,y: $(sed -n 2p "$work/out" | grep -o 'pbc="[^"]*"')"
expect_status 2 "$TOOLS/kin-pdf" -c vx --periodic x,w field3d.dump
expect_stderr "kin-pdf: error: --periodic: expected axes like 'x,y' (or 'none'), got 'x,w'"
expect_status 2 "$TOOLS/kin-pdf" -c vx --box 10,-1 field3d.dump
expect_stderr "kin-pdf: error: --box: the edge along y is not positive in '10,-1'"
expect_status 1 "$TOOLS/kin-pdf" -c vx --box-from field3d.dump s.xyz
expect_stderr_has "kin-pdf: error: s.xyz: frame 0: no box for step"
finish

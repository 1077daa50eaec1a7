#!/usr/bin/env bash
# A 2D granular shear dump written by LAMMPS itself (fix deform ... remap v, triclinic box)
# is read with the right box, tilt and columns; LAMMPS reads kin's dump back unchanged.
TOOLS=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../tools/lib.sh"
if ! command -v lmp > /dev/null; then
  echo "SKIP: lmp (Debian package lammps) is not installed; 'make deps' installs it"
  exit 77
fi
cd "$work"
expect_status 0 lmp -in "$here/shear2d.lmp" -var out shear.dump -log none -screen none
[ -s shear.dump ] && pass || fail "LAMMPS wrote no dump"

expect_status 0 "$TOOLS/kin-info" shear.dump
for line in "format: lammps" "frames: 6" "particles: 121" "dimension: 2" \
    "columns: id:integer type:integer x:real y:real vx:real vy:real radius:real omegaz:real" \
    "box lo: 0 0" "box hi: 12 12" "steps: 0..500" "time: 0..0.5" "meta units: lj"; do
  grep -qxF "$line" "$work/out" && pass || fail "kin-info lacks '$line': $(cat "$work/out")"
done
# Last frame: tilt = erate * Ly * t = 0.5 * 12 * 0.5 = 3, the bounding box [0, 15] x [0, 12].
expect_status 0 "$TOOLS/kin-convert" shear.dump --frames 5 --to extxyz
grep -q 'Lattice="12 0 0 3 12 0 0 0 1"' "$work/out" && pass || fail "last frame box: $(sed -n 2p "$work/out" | cut -c1-120)"
# Radii are half the dumped diameters; positions are the dump's numbers.
awk 'NR>2 && $1==5 {print $3, $4, $9}' "$work/out" > kin.txt
awk '/ITEM: TIMESTEP/{s=0} /^500$/{s=1} s && $1==5 && NF==10 {print $4, $5, $3/2}' shear.dump > lmp.txt
[ -s kin.txt ] && cmp -s kin.txt lmp.txt && pass || fail "atom 5 differs: kin '$(cat kin.txt)' lammps '$(cat lmp.txt)'"

# LAMMPS reads kin's dump back: same box and the same numbers.
expect_status 0 "$TOOLS/kin-convert" shear.dump --frames 5 kin.dump
expect_status 0 lmp -in "$here/readback.lmp" -var in kin.dump -var step 500 -var out again.dump -log none -screen none
expect_status 0 "$TOOLS/kin-convert" again.dump --columns id,x,y,vx,vy --to extxyz
sed -n '3,$p' "$work/out" > again.txt
expect_status 0 "$TOOLS/kin-convert" kin.dump --columns id,x,y,vx,vy --to extxyz
grep -q 'Lattice="12 0 0 3 12 0 0 0 1"' "$work/out" && pass || fail "box changed"
sed -n '3,$p' "$work/out" > kin.txt
# Ids and velocities exactly; positions to LAMMPS's own triclinic remapping (x -> lamda -> x).
paste -d' ' again.txt kin.txt | awk '{ n = NF / 2; for (i = 1; i <= n; i++) { a = $i; b = $(i + n);
    d = a - b; if (d < 0) d = -d; tol = (i == 2 || i == 3) ? 1e-13 * (a < 0 ? -a : a) + 1e-300 : 0;
    if (d > tol || (tol == 0 && a != b)) { print "field " i ": " a " vs " b; bad = 1 } } } END { exit bad }' > diff.txt \
  && pass || fail "LAMMPS read kin's dump differently: $(head -3 diff.txt)"
finish

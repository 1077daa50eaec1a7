#!/usr/bin/env bash
# 3D granular shear runs written by LAMMPS itself (shear3d.lmp), sheared in xy and in xz, each
# dumped as custom, custom/gz, custom/zstd, with an element column, and one file per snapshot:
# every variant reads equal, column by column and bit for bit, to the plain custom dump; the
# element column is kept as text and written back; the xz run brought to kin's axes with
# kin-convert --axes x,z,y gives the xy run's statistics (and without it, an error).
TOOLS=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../tools/lib.sh"
if ! command -v lmp > /dev/null; then
  echo "SKIP: lmp (Debian package lammps) is not installed; 'make deps' installs it"
  exit 77
fi
cd "$work"
for plane in xy xz; do
  expect_status 0 lmp -in "$here/shear3d.lmp" -var plane $plane -log none -screen none
done
columns=id,type,radius,x,y,z,vx,vy,vz,omegax,omegay,omegaz

for plane in xy xz; do
  "$TOOLS/kin-convert" -q $plane.dump plain.xyz || fail "kin-convert $plane.dump"
  expect_status 0 "$TOOLS/kin-info" $plane.dump
  grep -qxF "frames: 4" "$work/out" && grep -qxF "particles: 216" "$work/out" && grep -qxF "dimension: 3" "$work/out" \
    && pass || fail "$plane.dump: $(cat "$work/out")"
  # Compressed dumps, bit for bit.
  for variant in $plane.dump.gz $plane.dump.zst; do
    expect_status 0 "$TOOLS/kin-convert" -q $variant -
    cmp -s "$work/out" plain.xyz && pass || fail "$variant reads differently from $plane.dump"
  done
  expect_status 0 "$TOOLS/kin-info" $plane.dump.zst
  grep -qxF "format: lammps (zstd)" "$work/out" && pass || fail "$plane.dump.zst: $(cat "$work/out")"
  # The element column: the other columns bit for bit, the element kept as text.
  expect_status 0 "$TOOLS/kin-convert" -q --columns $columns $plane.element.dump -
  cmp -s "$work/out" plain.xyz && pass || fail "$plane.element.dump's numeric columns differ"
  expect_status 0 "$TOOLS/kin-info" $plane.element.dump
  grep -q "element:text" "$work/out" && pass || fail "no text column element: $(grep columns "$work/out")"
  # ... written back into a LAMMPS dump that kin reads again, the same.
  expect_status 0 "$TOOLS/kin-convert" -q $plane.element.dump back.dump
  expect_status 0 "$TOOLS/kin-convert" -q --columns id,element back.dump -
  n_gr=$(awk 'NF == 2 && $2 == "Gr"' "$work/out" | wc -l)
  [ "$n_gr" -eq 864 ] && pass || fail "element read back: $n_gr rows of 'Gr', 4 x 216 expected"
  expect_status 0 "$TOOLS/kin-convert" -q back.dump -
  "$TOOLS/kin-convert" -q $plane.element.dump - > direct.xyz || fail "kin-convert $plane.element.dump"
  cmp -s "$work/out" direct.xyz && pass || fail "the element dump written by kin reads differently"
  # One file per snapshot, given in the shell's (lexical) order 1000 1250 500 750: read in
  # step order, the same frames as the single dump.
  [ "$(echo $plane.*.txt)" = "$plane.1000.txt $plane.1250.txt $plane.500.txt $plane.750.txt" ] && pass \
    || fail "LAMMPS's series: $(echo $plane.*.txt)"
  expect_status 0 "$TOOLS/kin-convert" -q $plane.*.txt -
  cmp -s "$work/out" plain.xyz && pass || fail "the per-snapshot series reads differently from $plane.dump"
done

# The shear in xz: refused as it is, and through --axes x,z,y the xy run's statistics. The two
# runs are the same motion with y and z exchanged (LAMMPS gives it bit for bit), but
# create_atoms numbers the lattice sites in another order, so sums over grains add in another
# order: the statistics agree to round-off, not to the bit.
expect_status 1 "$TOOLS/kin-gradient" --gdot 0.5 xz.dump
grep -q "tilted in xz.*kin-convert --axes x,z,y" "$work/err" && pass || fail "xz run not refused: $(cat "$work/err")"
stats() {  # stats INPUT-COMMAND...: the PDFs and moments of the gradient and the nonaffine velocities
  "$@" | "$TOOLS/kin-gradient" -q --gdot 0.5 - | "$TOOLS/kin-nonaffine" -q --gdot 0.5 - \
    | "$TOOLS/kin-pdf" -q -c eps_s,w,eps_v,Lxy,Lyx,Lzz,dvx,dvy,dvz,omegaz --bins 20 -
}
# (Their part records name different inputs: left out.)
stats "$TOOLS/kin-convert" -q xy.dump - | grep -v '^# part=' > xy.tsv
stats "$TOOLS/kin-convert" -q --axes x,z,y xz.dump - | grep -v '^# part=' > xz.tsv
[ "$(grep -c '\.kurtosis=' xy.tsv)" -eq 10 ] && pass || fail "no moments: $(head -5 xy.tsv)"
# Field by field: text equal, numbers within 1e-12 relative (1e-15 absolute near zero).
paste -d'\t' <(tr '=' '\t' < xy.tsv) <(tr '=' '\t' < xz.tsv) | awk -F'\t' '{
    n = NF / 2; for (i = 1; i <= n; i++) { a = $i; b = $(i + n);
      if (a == b) continue;
      if (a !~ /^[-+0-9.e]+$/ || b !~ /^[-+0-9.e]+$/) { print NR ": " a " vs " b; bad = 1; continue }
      d = a - b; if (d < 0) d = -d; s = a < 0 ? -a : a;
      if (d > 1e-12 * s + 1e-15) { print NR ": " a " vs " b; bad = 1 } } }
  END { exit bad }' > diff.txt && pass || fail "xz run through --axes differs from the xy run: $(head -3 diff.txt)"
# And the statistics are not trivially equal: the shear moves the grains.
grep -q '^# Lxy.mean=0\.[0-9]' xy.tsv && pass || fail "no shear in the xy run: $(grep Lxy.mean xy.tsv)"
finish

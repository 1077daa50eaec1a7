#!/usr/bin/env bash
# Crashes (issue 22, items 7-9 and the VTK messages of 34): loops of VTK pieces, collections of
# collections and directories named as files are refused in one line; H5MD output on a full
# disk is one line naming the file and errno, and leaves nothing.
TOOLS=$1
source "$(dirname "$0")/lib.sh"

# 7. A .pvtp whose piece names itself, two that name each other, a .pvd naming such a file.
"$TOOLS/kin-convert" -q s.xyz --frames 0 piece.vtp
pvtp() {  # pvtp NAME SOURCE: a parallel file with one piece
  printf '<?xml version="1.0"?>\n<VTKFile type="PPolyData" version="1.0">\n  <PPolyData>\n    <PPoints><PDataArray type="Float64" NumberOfComponents="3"/></PPoints>\n    <Piece Source="%s"/>\n  </PPolyData>\n</VTKFile>\n' "$2" > "$1"
}
pvd() {  # pvd NAME FILE: a collection of one data set
  printf '<?xml version="1.0"?>\n<VTKFile type="Collection" version="1.0">\n  <Collection>\n    <DataSet timestep="0" file="%s"/>\n  </Collection>\n</VTKFile>\n' "$2" > "$1"
}
pvtp self.pvtp self.pvtp
expect_status 1 "$TOOLS/kin-info" self.pvtp
expect_stderr "kin-info: error: self.pvtp: its piece self.pvtp leads back to a file being read (a loop of pieces)"
pvtp a.pvtp b.pvtp && pvtp b.pvtp a.pvtp
expect_status 1 "$TOOLS/kin-convert" a.pvtp -
expect_stderr "kin-convert: error: b.pvtp: its piece a.pvtp leads back to a file being read (a loop of pieces)"
pvd loop.pvd self.pvtp
expect_status 1 "$TOOLS/kin-pdf" -c vx loop.pvd
expect_stderr "kin-pdf: error: self.pvtp: its piece self.pvtp leads back to a file being read (a loop of pieces)"
pvtp good.pvtp piece.vtp
expect_status 0 "$TOOLS/kin-info" good.pvtp
# 34. A collection of collections, a data set that is a directory.
pvd inner.pvd piece.vtp && pvd outer.pvd inner.pvd
expect_status 1 "$TOOLS/kin-info" outer.pvd
expect_stderr "kin-info: error: inner.pvd: a .pvd collection named by another file (outer.pvd): kin reads collections of data files, not collections of collections"
mkdir -p adir && pvd dir.pvd adir
expect_status 1 "$TOOLS/kin-info" dir.pvd
expect_stderr "kin-info: error: dir.pvd: adir is a directory, not a VTK file"

# 9. H5MD output on a full disk (a small tmpfs; skipped where mounting is not allowed).
mkdir -p small
if mount -t tmpfs -o size=64k tmpfs small 2> /dev/null; then
  "$TOOLS/kin-convert" -q s.xyz big.xyz
  # (Six copies at other steps: the same frame twice is refused as counted twice.)
  for k in 1 2 3 4 5 6; do sed "s/Timestep=\([0-9]*\)/Timestep=\1$k/" big.xyz; done > bigger.xyz
  expect_status 1 "$TOOLS/kin-convert" bigger.xyz small/full.h5
  expect_one_line
  expect_stderr_has "small/full.h5"
  expect_stderr_has "No space left on device"
  [ -z "$(ls -A small)" ] && pass || fail "a failed H5MD write left $(ls -A small)"
  umount small
else
  echo "crashes_test: no tmpfs mount here: the full-disk H5MD check is skipped"
fi
# 31. A VTK ascii file declaring 10^9 points in a few hundred bytes: refused with the numbers.
cat > huge.vtp <<'VTP'
<?xml version="1.0"?>
<VTKFile type="PolyData" version="1.0">
  <PolyData>
    <Piece NumberOfPoints="1000000000">
      <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">0 0 0 1 1 1</DataArray></Points>
    </Piece>
  </PolyData>
</VTKFile>
VTP
expect_status 1 "$TOOLS/kin-info" huge.vtp
expect_stderr "kin-info: error: huge.vtp: DataArray '' has at most 6 values in its 11 bytes of text, 3000000000 expected"

# 33. An extended XYZ comment line past 16 MiB is refused with the limit; one under it reads.
make_comment() {  # make_comment BYTES FILE: one frame whose comment line holds BYTES of padding
  { echo 1; printf 'Properties=species:S:1:pos:R:3 pad="'; head -c "$1" /dev/zero | tr '\0' x; echo '"'; echo 'H 0 0 0'; } > "$2"
}
make_comment $((16 * 1024 * 1024)) long.xyz
expect_status 1 "$TOOLS/kin-info" long.xyz
expect_stderr "kin-info: error: long.xyz:2: a line longer than 16 MiB: no line of a trajectory or table is that long (a binary file?)"
make_comment $((15 * 1024 * 1024)) shorter.xyz
expect_status 0 "$TOOLS/kin-info" shorter.xyz
# 34. Messages that name the file and say what is wrong; usage errors exit 2.
mkdir -p ckdir
expect_status 1 "$TOOLS/kin-shear" -q --restart --checkpoint ckdir -o r.xyz
expect_stderr "kin-shear: error: ckdir: is a directory, not a checkpoint"
expect_status 2 "$TOOLS/kin-meta" -k strain,strain s.xyz
expect_stderr "kin-meta: error: -k: names 'strain' twice"
expect_status 2 "$TOOLS/kin-blocks" -k vx.std,vx.std s.xyz s.xyz
expect_stderr "kin-blocks: error: --keys: names 'vx.std' twice"
expect_status 2 "$TOOLS/kin-convert" --axes "" s.xyz -
expect_stderr_has "kin-convert: error: --axes"
awk 'NR == 10 { $1 = 5; $2 = 1 } { print }' s.dump > xbad.dump
expect_status 1 "$TOOLS/kin-info" xbad.dump
expect_stderr "kin-info: error: xbad.dump:10: the box has zero or negative extent along x (5 to 1, the tilts taken off)"
finish

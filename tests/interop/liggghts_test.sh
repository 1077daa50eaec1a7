#!/usr/bin/env bash
# LIGGGHTS itself (Debian's liggghts) writes the test data: dump custom/vtk and a full-precision
# text dump of the same steps of a run with walls in z and periodic x and y. kin finds the box
# file under LIGGGHTS's name, takes its extents only (no axis periodic unless the user says),
# takes the periodicity from the text dump with --box-from, reads every frame as LIGGGHTS's text
# has it (positions rounded to Float32, as the VTK file holds them), and computes the same
# gradients from the VTK files as from the text dump.
TOOLS=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../tools/lib.sh"
require liggghts liggghts
cd "$work"
mkdir -p post txt
# (LIGGGHTS crashes writing to a screen or log it was told is none: both go to files.)
expect_status 0 liggghts -in "$here/liggghts_walls.liggghts" -log liggghts.log -screen liggghts.screen
[ -f post/dump3000.vtp ] && [ -f post/dumpboundingBox_3000.vtr ] && [ -f txt/dump3000.txt ] && pass ||
  fail "LIGGGHTS wrote $(ls post txt | tr '\n' ' ')"

# The box file under LIGGGHTS's name (post/dumpboundingBox_1000.vtr): the region's extents, and
# no axis periodic, which a note says.
expect_status 0 "$TOOLS/kin-info" post/dump1000.vtp
for line in "box lo: 0 0 0" "box hi: 0.012 0.012 0.024" "periodic: no no no" "particles: 400"; do
  grep -qxF "$line" "$work/out" && pass || fail "kin-info lacks '$line': $(cat "$work/out")"
done
grep -q "dumpboundingBox_1000.vtr, as LIGGGHTS writes it), which holds extents only: no axis is taken as periodic" \
  "$work/out" && pass || fail "no note on the box's periodicity: $(cat "$work/out")"
# A shell glob names the box files too: they are the frames' boxes, not frames.
expect_status 0 "$TOOLS/kin-info" post/dump*
[ "$(grep -c '^file: post/dump[0-9]*.vtp$' "$work/out")" = 3 ] && [ "$(grep -c '^file:' "$work/out")" = 3 ] &&
  grep -q "3 of the inputs are the box files of the VTK files beside them" "$work/err" && pass ||
  fail "post/dump*: $(cat "$work/out" "$work/err")"
expect_status 0 "$TOOLS/kin-convert" post/dump* glob.xyz
grep -c '^400$' glob.xyz | grep -qx 3 && grep -q "3 of the inputs are the box files of the VTK files beside them" "$work/err" && pass ||
  fail "kin-convert post/dump*: $(cat "$work/err")"
# The run's boundaries from its text dump: x and y periodic, z not; the note is gone.
"$TOOLS/kin-convert" --box-from 'txt/dump*.txt' --columns id,x,y,z,vx,vy,vz,radius post/dump*.vtp vtk.xyz 2> box.err
grep -c 'pbc="T T F"' vtk.xyz | grep -qx 3 && pass || fail "--box-from: $(sed -n 2p vtk.xyz | cut -c1-200)"
grep -q "periodic" box.err && fail "a note on periodicity despite --box-from: $(cat box.err)" || pass
# Every frame as LIGGGHTS's text has it.
expect_status 0 /usr/bin/python3 "$here/liggghts_compare.py" frames vtk.xyz txt/dump1000.txt txt/dump2000.txt txt/dump3000.txt

# The same gradients from the VTK files as from the text dump (the positions differ by their
# Float32 rounding only), and the periodic images matter: without them, grains at the x and y
# faces lose their neighbours across.
gradient() { "$TOOLS/kin-gradient" -q --cutoff 0.0015 "$@" | "$TOOLS/kin-convert" -q --columns id,eps_s,neighbours - -; }
gradient --box-from 'txt/dump*.txt' post/dump*.vtp > g_vtk.xyz
gradient txt/dump*.txt > g_txt.xyz
expect_status 0 /usr/bin/python3 "$here/liggghts_compare.py" gradient g_vtk.xyz g_txt.xyz
gradient post/dump*.vtp > g_open.xyz
sum_neighbours() { awk 'NF == 3 && $1 ~ /^[0-9]+$/ { s += $3 } END { print s }' "$1"; }
[ "$(sum_neighbours g_open.xyz)" -lt "$(sum_neighbours g_vtk.xyz)" ] && pass ||
  fail "neighbours without periodic x, y: $(sum_neighbours g_open.xyz), with: $(sum_neighbours g_vtk.xyz)"

# The boundaries reach the analyses: kin-corr needs every axis periodic and refuses the run's
# walls in z, from the VTK files given the text dump's boundaries as from the text dump itself.
for source in vtk text; do
  if [ $source = vtk ]; then
    expect_status 1 "$TOOLS/kin-corr" -q -c vz --box-from 'txt/dump*.txt' post/dump1000.vtp
  else
    expect_status 1 "$TOOLS/kin-corr" -q -c vz txt/dump1000.txt
  fi
  grep -q "correlations need a box periodic along every axis: this one is not along z" "$work/err" && pass ||
    fail "kin-corr on the $source frames: $(cat "$work/err")"
done

# A triclinic box: LIGGGHTS's box file is the hexahedron (post/dumpboundingBox_<step>.vtu), its
# corners Float32 like the points; the text dump gives the tilt exactly and the boundaries.
mkdir -p tri/post tri/txt
(cd tri && liggghts -in "$here/liggghts_triclinic.liggghts" -log liggghts.log -screen liggghts.screen) && pass ||
  fail "LIGGGHTS's triclinic run failed"
expect_status 0 "$TOOLS/kin-info" tri/post/dump1000.vtp
for line in "box tilt: xy=0.003000000026077032 xz=0 yz=0" "periodic: no no no" "particles: 140"; do
  grep -qxF "$line" "$work/out" && pass || fail "triclinic: kin-info lacks '$line': $(cat "$work/out")"
done
grep -q "dumpboundingBox_1000.vtu, as LIGGGHTS writes it" "$work/out" &&
  grep -q "warning: the box file's corners are Float32" "$work/out" && pass || fail "triclinic: $(cat "$work/out")"
expect_status 0 "$TOOLS/kin-convert" --box-from 'tri/txt/dump*.txt' --columns id,x,y,z,vx,vy,vz,radius \
  tri/post/dump*.vtp tri.xyz
grep -c 'Lattice="0.012 0 0 0.003 0.012 0 0 0 0.024" Origin="0 0 0" .* pbc="T T F"' tri.xyz | grep -qx 3 && pass ||
  fail "triclinic --box-from: $(sed -n 2p tri.xyz | cut -c1-200)"
expect_status 0 /usr/bin/python3 "$here/liggghts_compare.py" frames tri.xyz tri/txt/dump1000.txt tri/txt/dump2000.txt \
  tri/txt/dump3000.txt

# A box file missing for one step of the series is an error naming the file, not a frame with a
# box around its points among boxed ones.
rm post/dumpboundingBox_2000.vtr
for tool in kin-info kin-convert; do
  expect_status 1 "$TOOLS/$tool" post/dump*.vtp $([ $tool = kin-convert ] && echo -)
  grep -q "post/dump2000.vtp: no box file beside it (post/dumpboundingBox_2000.vtr ...), post/dump1000.vtp has one" \
    "$work/err" && pass || fail "$tool, a missing box file: $(cat "$work/err")"
done
finish

#!/usr/bin/env bash
# YADE itself (Debian's yade) writes the test data: a periodic cell sheared by velGrad, recorded
# by VTKRecorder with the cell (pericell), and the same iterations exported as text by the
# script. kin takes YADE's cell as the box (periodic along every axis), takes a tilt past Lx/2 as
# the Lees-Edwards offset and wraps the positions into it, reads every frame as YADE's state has
# it, and measures the simple shear it was given: eps_s and |w| are gdot/2.
TOOLS=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../tools/lib.sh"
require yade yade
cd "$work"
expect_status 0 yade -n -x "$here/yade_shear.py" 1000
[ -f yade-spheres.900.vtu ] && [ -f yade-pericell.900.vtu ] && [ -f export.900.txt ] && pass ||
  fail "YADE wrote $(ls | tr '\n' ' '): $(tail -5 "$work/err")"

# The cell beside the spheres (yade-pericell.<iter>.vtu): 12 x 12 x 12, periodic; at iteration
# 900 its tilt is 0.9 Lx (10.8), taken as -0.099 Lx.
expect_status 0 "$TOOLS/kin-info" yade-spheres.900.vtu
for line in "box lo: 0 0 0" "box hi: 12 12 12" "periodic: yes yes yes" "columns: id:integer x:real y:real z:real vx:real vy:real vz:real radius:real omegax:real omegay:real omegaz:real linVelLen:real angVelLen:real"; do
  grep -qxF "$line" "$work/out" && pass || fail "kin-info lacks '$line': $(cat "$work/out")"
done
tilt=$(sed -n 's/^box tilt: xy=\([^ ]*\) .*/\1/p' "$work/out")
awk -v t="$tilt" 'BEGIN { exit !(t < -1.18 && t > -1.19) }' && pass || fail "tilt at iteration 900: '$tilt'"
grep -q "note: YADE's cell tilts past Lx/2: taken as the Lees-Edwards offset" "$work/out" && pass ||
  fail "no note on the tilt: $(cat "$work/out")"
# A glob names the cell files too: boxes, not frames.
expect_status 0 "$TOOLS/kin-convert" --columns id,x,y,z,vx,vy,vz,radius yade-*.vtu kin.xyz
grep -q "10 of the inputs are the box files of the VTK files beside them" "$work/err" && pass || fail "yade-*.vtu: $(cat "$work/err")"
# Every frame is YADE's state: positions wrapped into kin's box, velocities as VTKRecorder
# writes them (at the wrapped position), radii.
expect_status 0 /usr/bin/python3 "$here/yade_compare.py" frames kin.xyz export.*.txt
# The simple shear it was given (velGrad's xy, gdot 0.5), from the frames after the first.
"$TOOLS/kin-gradient" -q --gdot 0.5 --cutoff 3 --frames 1: yade-spheres.*.vtu 2> /dev/null |
  "$TOOLS/kin-convert" -q --columns id,eps_s,w - g.xyz
expect_status 0 /usr/bin/python3 "$here/yade_compare.py" shear g.xyz 0.5

# A cell missing for one iteration of the series is an error naming the file.
rm yade-pericell.500.vtu
expect_status 1 "$TOOLS/kin-convert" yade-spheres.*.vtu -
grep -q "yade-spheres.500.vtu: no box file beside it (yade-pericell.500.vtu ...)" "$work/err" && pass ||
  fail "a missing cell: $(cat "$work/err")"
finish

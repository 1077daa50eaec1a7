#!/usr/bin/env bash
# The kinematics tools on bad input: one clear line on stderr, exit status 1 (2 for usage).
TOOLS=$1
source "$(dirname "$0")/lib.sh"
cd "$work"
cat > sheared.xyz <<'XYZ'
4
Lattice="10 0 0 1 10 0 0 0 1" Origin="0 0 -0.5" Properties=id:I:1:pos:R:3:velo:R:3:radius:R:1 Timestep=0 dimension=2 shear_rate=0.1
1 0.5 0.5 0 0.01 0.02 0 0.5
2 1.5 0.7 0 0.03 -0.01 0 0.5
3 0.7 1.6 0 0.11 0.00 0 0.5
4 1.6 1.5 0 0.12 0.01 0 0.5
XYZ
sed 's/ shear_rate=0.1//' sheared.xyz > norate.xyz
sed 's/:radius:R:1//; s/ 0.5$//' norate.xyz > noradius.xyz

expect_status 1 "$TOOLS/kin-pdf" -c nosuch sheared.xyz
expect_stderr "kin-pdf: error: sheared.xyz: frame 0: no column 'nosuch'"
expect_status 1 "$TOOLS/kin-gradient" --gdot 0.1 noradius.xyz
expect_stderr "kin-gradient: shear rate: --gdot 0.1
kin-gradient: error: noradius.xyz: frame 0: the frames have no radius column nor mean_diameter metadata: give --diameter D"
expect_status 0 "$TOOLS/kin-gradient" --gdot 0.1 --diameter 1 noradius.xyz
expect_status 1 "$TOOLS/kin-nonaffine" norate.xyz
expect_stderr "kin-nonaffine: error: norate.xyz: frame 0: the box is tilted (sheared?) but the frames carry no shear rate: give --gdot RATE or --gdot auto (--gdot 0 for a static cell)"
expect_status 0 "$TOOLS/kin-nonaffine" --gdot auto norate.xyz
grep -q 'shear rate: fitted to vx(y)' "$work/err" && pass || fail "--gdot auto not reported: $(cat "$work/err")"
: > empty.xyz
expect_status 1 "$TOOLS/kin-gradient" empty.xyz
expect_stderr "kin-gradient: error: empty.xyz: empty input"
expect_status 1 bash -c "'$TOOLS/kin-pdf' -c dvy < /dev/null"
expect_stderr "kin-pdf: error: stdin: empty input"
expect_status 2 "$TOOLS/kin-pdf" sheared.xyz
expect_status 2 "$TOOLS/kin-nonaffine" --gdot fast sheared.xyz
expect_stderr "kin-nonaffine: error: --gdot: 'fast' is neither a finite number nor 'auto'"
expect_status 1 "$TOOLS/kin-pdf" -c vx --units inertial sheared.xyz
expect_stderr "kin-pdf: error: sheared.xyz: frame 0: inertial units need the density: give --density or put density in the frames' metadata"
expect_status 1 "$TOOLS/kin-fit" -x vx -y vy sheared.xyz
expect_stderr "kin-fit: error: sheared.xyz: frame 0: row 2: (vx, vy) = (0.03, -0.01): a power law needs positive, finite x and y"
for t in kin-nonaffine kin-gradient kin-pairs kin-pdf kin-fit; do
  expect_status 0 "$TOOLS/$t" --help
done
finish

#!/usr/bin/env bash
# The run's Lees-Edwards rate kept (issue 34, item 2): where the frames carry a rate, --gdot
# changes only the flow subtracted; a tool that only images grains refuses one that contradicts
# the frames; where the frames carry none, --gdot gives the box its rate.
TOOLS=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
# kin-shear's frames: Lees-Edwards at 0.1.
grep -q 'shear_rate=0.1 ' s.xyz && pass || fail "the test's input is not sheared at 0.1"

# kin-nonaffine --gdot 0.05 | kin-gradient: the gradients are those of the run (the images move
# at the run's 0.1), not of a box sheared at 0.05 (eps_s std 0.035 -> 0.064-0.101 before).
"$TOOLS/kin-gradient" -q s.xyz > run.xyz
expect_status 0 "$TOOLS/kin-nonaffine" --gdot 0.05 s.xyz -o slow.kinf
expect_stderr_has "shear rate: --gdot 0.05, the flow subtracted; the images keep the frames' Lees-Edwards rate (0.1)"
"$TOOLS/kin-gradient" -q slow.kinf | "$TOOLS/kin-convert" -q --to extxyz - slow_gradients.xyz
columns() { PYTHONPATH=$here /usr/bin/python3 - "$1" <<'PY'
import sys
from xyz_frames import frames
for f in frames(sys.argv[1]):
    for row in f["rows"]:
        print(row[f["cols"]["eps_s"]], row[f["cols"]["w"]], row[f["cols"]["eps_v"]])
PY
}
columns run.xyz > run.cols
columns slow_gradients.xyz > slow.cols
[ -s run.cols ] && cmp -s run.cols slow.cols && pass || fail "kin-nonaffine --gdot 0.05 changed the gradients downstream"
# The frames say both: the run's rate on the box, the flow's under its own key.
"$TOOLS/kin-convert" -q --frames 0 slow.kinf --to extxyz - | sed -n 2p > slow.head
grep -q 'shear_rate=0.1 ' slow.head && grep -q 'affine_shear_rate=0.05' slow.head && pass ||
  fail "the frames do not carry the run's rate and the flow's: $(cut -c1-300 slow.head)"
# The subtraction is the flow's: dvx + 0.05 (y - y_c) is the same for both rates up to each
# frame's streaming velocity, so dvx(0.05) - dvx(0.1) = 0.05 (y - y_c) - its mean.
"$TOOLS/kin-nonaffine" -q s.xyz -o fast.xyz
"$TOOLS/kin-convert" -q slow.kinf slow.xyz
/usr/bin/python3 - fast.xyz slow.xyz <<'PY' && pass || fail "dvx was not taken about the flow of --gdot 0.05"
import re, sys
def frames(path):
    lines, out, k = open(path).read().split("\n"), [], 0
    while k < len(lines) and lines[k]:
        n = int(lines[k])
        head = lines[k + 1]
        names = re.search(r"Properties=(\S+)", head).group(1).split(":")
        at, cols = 0, {}
        for j in range(0, len(names), 3):
            cols[names[j]] = at
            at += int(names[j + 2])
        L = [float(v) for v in re.search(r'Lattice="([^"]*)"', head).group(1).split()]
        lo = [float(v) for v in re.search(r'Origin="([^"]*)"', head).group(1).split()]
        yc = lo[1] + L[4] / 2
        rows = [r.split() for r in lines[k + 2:k + 2 + n]]
        out.append([(float(r[cols["pos"] + 1]) - yc, float(r[cols["dvx"]])) for r in rows])
        k += 2 + n
    return out
for a, b in zip(frames(sys.argv[1]), frames(sys.argv[2])):
    shift = [0.05 * ya for ya, _ in a]
    mean = sum(shift) / len(shift)
    if max(abs((db - da) - (s - mean)) for (ya, da), (yb, db), s in zip(a, b, shift)) > 1e-12:
        sys.exit(1)
PY
# --gdot auto leaves the box's rate as it is (W0 moved from 8.70 to 8.49 before).
"$TOOLS/kin-nonaffine" -q --gdot auto --frames 0 s.xyz - | sed -n 2p > auto.head
grep -q 'shear_rate=0.1 ' auto.head && grep -q 'affine_shear_rate=' auto.head && pass ||
  fail "--gdot auto moved the box's rate: $(cut -c1-300 auto.head)"

# A tool that only images grains refuses a rate that contradicts the frames', naming both, and
# takes the frames' own.
for tool in kin-gradient kin-pairs; do
  expect_status 1 "$TOOLS/$tool" --gdot 0.05 s.xyz
  expect_stderr "$tool: error: s.xyz: frame 0: the shear rate given (0.05) is not the frames' Lees-Edwards rate (0.1): here a rate only images the grains across y, and the images are the run's; leave it out"
  expect_status 1 "$TOOLS/$tool" --gdot auto s.xyz
  expect_stderr_has "the shear rate fitted ("
  expect_status 0 "$TOOLS/$tool" -q --gdot 0.1 s.xyz
done
expect_status 1 "$TOOLS/kin-stats" s.xyz --pairs-pdf '- -c dvx --gdot 0.05'
expect_stderr_has "is not the frames' Lees-Edwards rate (0.1)"

# Where the frames carry no rate (a LAMMPS dump), --gdot is the box's, as before.
expect_status 0 "$TOOLS/kin-nonaffine" --gdot 0.1 --frames 0 s.dump
sed -n 2p "$work/out" | grep -q 'shear_rate=0.1' && ! sed -n 2p "$work/out" | grep -q affine_shear_rate && pass ||
  fail "a rate given for a LAMMPS dump is not the box's: $(sed -n 2p "$work/out" | cut -c1-300)"

# R8. A --gdot that is the frames' rate but for round-off (typed from a log) is the frames': no
# second flow subtracted, said so, and the frames as without it.
expect_status 0 "$TOOLS/kin-nonaffine" --gdot 0.1000000000001 s.xyz -o near.kinf
expect_stderr_has "shear rate: --gdot 0.1000000000001 (the frames' Lees-Edwards rate)"
"$TOOLS/kin-nonaffine" -q s.xyz -o plain.kinf
cmp -s near.kinf plain.kinf && pass || fail "--gdot within round-off of the frames' rate changed the frames"
expect_status 0 "$TOOLS/kin-gradient" --gdot 0.0999999999999 s.xyz

finish

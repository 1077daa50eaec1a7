#!/usr/bin/env bash
# Frames that break the frame model (issue 34, items 6 and 9): one check of a frame for every
# reader and writer, positions placed in the box.
TOOLS=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
craft() { /usr/bin/python3 "$here/craft_kin_stream.py" "$@"; }

# 9. kin-stream frames whose checksums are right but whose content is not a frame: every tool
# refuses them in one line naming the frame (kin-rev aborted, kin-corr asked for a vector past
# max_size, kin-gradient wrote NaN for every grain, kin-convert wrote a file kin cannot read).
craft sound sound.kinf
expect_status 0 "$TOOLS/kin-convert" -q sound.kinf --to extxyz -
[ "$(grep -c '^60$' "$work/out")" = 3 ] && pass || fail "the sound crafted stream did not read as 3 frames of 60"
check_refused() {  # CASE FRAME TEXT: every tool refuses the crafted stream so
  local case=$1 frame=$2 text=$3
  craft "$case" "$case.kinf"
  local tool
  for tool in "kin-convert -q $case.kinf --to extxyz -" "kin-rev -q -c vx $case.kinf" "kin-corr -q -c vx $case.kinf" \
    "kin-gradient -q $case.kinf" "kin-pdf -q -c vx $case.kinf" "kin-info $case.kinf"; do
    # shellcheck disable=SC2086
    expect_status 1 "$TOOLS"/$tool
    expect_one_line
    expect_stderr_has "$case.kinf: frame $frame: "
    expect_stderr_has "$text"
  done
}
check_refused nan_length 0 "the box's edge along x is nan: an edge is finite and positive"
check_refused zero_length 0 "the box's edge along y is 0: an edge is finite and positive"
check_refused negative_length 0 "the box's edge along x is -10: an edge is finite and positive"
check_refused nan_tilt 0 "the box's tilt xy is nan"
check_refused nan_origin 0 "the box's origin along y is nan"
check_refused nan_position 0 "has y = nan: positions are finite numbers"
check_refused switch 2 "the frame is 3D, the frames before it are 2D: one source holds one dimension"
check_refused duplicate_column 0 "column 'vx' twice"
check_refused newline_name 0 "a column 'v\\x0ax' has a control character in its name"
check_refused flags 0 "its flags are 4 (version 1 writes 0)"
check_refused reserved 0 "the 4 bytes after its box flags are not 0"
check_refused periodic_2 0 "a periodic flag is 2, not 0 or 1"

# The same rules for every reader: the same bytes as extended XYZ were refused before, and a
# series whose second file is 3D is refused as one run.
"$TOOLS/kin-convert" -q --frames 0 s.xyz one2d.xyz
"$TOOLS/kin-convert" -q --frames 0 s.xyz - | awk 'NR == 2 { sub(/dimension=2/, "dimension=3") } { print }' > one3d.xyz
expect_status 1 "$TOOLS/kin-pdf" -q -c vx one2d.xyz one3d.xyz
expect_stderr "kin-pdf: error: one3d.xyz: frame 0: the frame is 3D, the frames before it are 2D: one source holds one dimension"

# 6. Positions outside the box. A --box smaller than the grains is refused, naming a grain
# (it was taken: gradients computed in a box the grains are not in).
expect_status 1 "$TOOLS/kin-gradient" -q --box 5,5 s.xyz
expect_one_line
expect_stderr_has "s.xyz: frame 0: grain "
expect_stderr_has ", outside the box given (x from 0 to 5) by "
# Along a periodic axis a grain outside is its image inside: a frame with every grain moved by
# whole box edges gives the same gradients as the frame itself (x by 2 Lx, y by -Ly with the
# Lees-Edwards shift of x and vx).
"$TOOLS/kin-convert" -q --frames 0 s.xyz f0.xyz
/usr/bin/python3 - f0.xyz moved.xyz <<'PY'
import re, sys
lines = open(sys.argv[1]).read().split("\n")
head = lines[1]
L = [float(v) for v in re.search(r'Lattice="([^"]*)"', head).group(1).split()]
rate = float(re.search(r"shear_rate=(\S+)", head).group(1))
out = lines[:2]
for line in lines[2:]:
    if not line:
        out.append(line)
        continue
    f = line.split()
    # x: two a vectors and minus one b; y: minus one b; vx: the image across -b moves at -rate Ly.
    f[2] = repr(float(f[2]) + 2 * L[0] - L[3])
    f[3] = repr(float(f[3]) - L[4])
    f[5] = repr(float(f[5]) - rate * L[4])
    out.append(" ".join(f))
open(sys.argv[2], "w").write("\n".join(out))
PY
"$TOOLS/kin-gradient" -q f0.xyz > at_home.xyz
"$TOOLS/kin-gradient" -q moved.xyz > moved_gradients.xyz
/usr/bin/python3 - at_home.xyz moved_gradients.xyz <<'PY' && pass || fail "frames moved by whole box edges gave other gradients"
import re, sys
def frame(path):
    lines = open(path).read().split("\n")
    names = re.search(r"Properties=(\S+)", lines[1]).group(1).split(":")
    cols, at = {}, 0
    for k in range(0, len(names), 3):
        cols[names[k]] = at
        at += int(names[k + 2])
    return [l.split() for l in lines[2:] if l], cols
a, ca = frame(sys.argv[1])
b, cb = frame(sys.argv[2])
bad = [k for k in range(len(a)) if abs(float(a[k][ca["eps_s"]]) - float(b[k][cb["eps_s"]])) > 1e-9
       or (a[k][ca["eps_s"]] == "nan") != (b[k][cb["eps_s"]] == "nan")]
sys.exit(1 if bad or len(a) != len(b) else 0)
PY
# Along a non-periodic axis a grain further out than its radius is refused.
awk 'NR == 2 { sub(/pbc="T T T"/, "pbc=\"T F T\"") } NR == 5 { $4 = 1e6 } { print }' f0.xyz > far.xyz
expect_status 1 "$TOOLS/kin-pdf" -q -c vx --periodic x far.xyz
expect_one_line
expect_stderr_has "is at y = 1e+06, outside the box"
expect_stderr_has "not periodic) by "

# R5. Without radii, a grain just past a file's own non-periodic box (a wall's, its centre 1% of
# the box beyond) is taken as it is; a box given holds its grains strictly.
"$TOOLS/kin-convert" -q --frames 0 s.dump d0.dump
awk '/^ITEM: BOX BOUNDS/ { sub(/pp pp/, "ff ff") } /^ITEM: ATOMS/ { sub(/ radius/, " size") } { print }' d0.dump > walls.dump
/usr/bin/python3 - walls.dump past.dump <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
at = next(k for k, l in enumerate(lines) if l.startswith("ITEM: BOX BOUNDS"))
xlo, xhi = (float(v) for v in lines[at + 1].split()[:2])
cols = lines[at + 4].split()[2:]
f = lines[at + 5].split()
f[cols.index("x")] = repr(xhi + 0.01 * (xhi - xlo))
lines[at + 5] = " ".join(f)
open(sys.argv[2], "w").write("\n".join(lines))
PY
grep -q "ITEM: BOX BOUNDS ff ff" past.dump && ! grep -q radius past.dump && pass || fail "the test's dump has no walls or radii"
expect_status 0 "$TOOLS/kin-convert" -q past.dump past.xyz
expect_status 0 "$TOOLS/kin-pdf" -q -c vx past.dump

# A grain with a radius is held to it: 0.58 past a wall with radius 0.5 is refused, radii or not
# beside a box of 12 (5% of it, 0.6, is the tolerance only without radii).
/usr/bin/python3 - d0.dump "ff ff" 0.58 radius.dump <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
at = next(k for k, l in enumerate(lines) if l.startswith("ITEM: BOX BOUNDS"))
lines[at] = lines[at].replace("pp pp", sys.argv[2])
xlo, xhi = (float(v) for v in lines[at + 1].split()[:2])
cols = lines[at + 4].split()[2:]
f = lines[at + 5].split()
f[cols.index("x")] = repr(xhi + float(sys.argv[3]))
lines[at + 5] = " ".join(f)
open(sys.argv[4], "w").write("\n".join(lines))
PY
expect_status 1 "$TOOLS/kin-convert" -q radius.dump radius.xyz
expect_stderr_has "outside the box (x from 0 to 12, not periodic) by 0.58"
expect_stderr_has ", more than its radius"
# --frames 1: passes over a damaged frame 0 unread.
awk 'BEGIN { f = 0 } /^ITEM: TIMESTEP/ { f++ } f == 1 && /^1 1 / { $4 = "nan" } { print }' s.dump > nan0.dump
expect_status 1 "$TOOLS/kin-pdf" -q -c vx nan0.dump
expect_status 0 "$TOOLS/kin-pdf" -q -c vx --frames 1: nan0.dump

finish

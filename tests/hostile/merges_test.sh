#!/usr/bin/env bash
# Merges that know their settings and frames (issue 34, items 3 and 4).
TOOLS=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"

# 3. Every setting that changes a number is in the table and compared. kin-msd parts made with
# another --gdot (the flow taken off) merged: D_x 0.240 where the run gives 0.0108.
"$TOOLS/kin-convert" -q --frames 0:3 s.xyz three.xyz
msd() { "$TOOLS/kin-msd" -q --max-lag 1 --blocks 1 "$@" three.xyz; }
msd --shard 1/2 > m1.tsv
msd --shard 2/2 --gdot 0.05 > m2.tsv
grep -qx '# affine_shear_rate=0.1' m1.tsv && grep -qx '# affine_shear_rate=0.05' m2.tsv && pass ||
  fail "kin-msd's table does not say the flow's rate: $(grep affine m1.tsv m2.tsv)"
expect_status 1 "$TOOLS/kin-merge" m1.tsv m2.tsv
expect_stderr "kin-merge: error: m2.tsv: affine_shear_rate differs: 0.05 here, 0.1 in the first table"
msd --shard 2/2 > m2same.tsv
expect_status 0 "$TOOLS/kin-merge" m1.tsv m2same.tsv
# kin-stats --pairs-pdf records the pairs' cutoff and the images' rate; a grain PDF of dvx and a
# pair PDF of dvx (two other quantities under one name) do not merge.
"$TOOLS/kin-stats" -q --shard 1/2 s.xyz --pairs-pdf 'p1.tsv -c dvx --bins 4 --range -1:1 --cutoff 1.1'
"$TOOLS/kin-stats" -q --shard 2/2 s.xyz --pairs-pdf 'p2.tsv -c dvx --bins 4 --range -1:1 --cutoff 1.3'
grep -qx '# rows=pairs' p1.tsv && grep -qx '# pairs_cutoff=1.1' p1.tsv && grep -qx '# pairs_shear_rate=0.1' p1.tsv &&
  pass || fail "the pair PDF's table does not say its rows: $(grep -E 'rows|pairs_' p1.tsv)"
expect_status 1 "$TOOLS/kin-merge" p1.tsv p2.tsv
expect_stderr "kin-merge: error: p2.tsv: pairs_cutoff differs: 1.3 here, 1.1 in the first table"
"$TOOLS/kin-nonaffine" -q s.xyz | "$TOOLS/kin-pdf" -q --shard 2/2 -c dvx --bins 4 --range -1:1 > g2.tsv
grep -qx '# rows=grains' g2.tsv && pass || fail "the grain PDF's table does not say its rows"
expect_status 1 "$TOOLS/kin-merge" p1.tsv g2.tsv
expect_stderr "kin-merge: error: g2.tsv: rows differs: grains here, pairs in the first table"
# The same pairs through kin-pairs | kin-pdf say the same.
"$TOOLS/kin-pairs" -q --cutoff 1.1 --frames 1 s.xyz | "$TOOLS/kin-pdf" -q -c dvx --bins 4 --range -1:1 > piped.tsv
grep -qx '# rows=pairs' piped.tsv && grep -qx '# pairs_cutoff=1.1' piped.tsv && grep -qx '# pairs_shear_rate=0.1' piped.tsv &&
  pass || fail "kin-pairs | kin-pdf does not say its rows: $(grep -E 'rows|pairs_' piped.tsv)"

# 4. The same frames counted twice: a file and the same bytes from stdin, a run's extended XYZ
# and its .kinf, a copy in single precision; a glob over two formats of one run's snapshots.
pdf() { "$TOOLS/kin-pdf" -q -c vx --bins 4 --range -1:1 "$@"; }
pdf s.xyz > file.tsv
pdf - < s.xyz > stdin.tsv
expect_status 1 "$TOOLS/kin-merge" file.tsv stdin.tsv
expect_stderr_has "kin-merge: error: stdin.tsv: it holds the frame of step 10769 (200 grains, the same ids and positions) that another part holds already"
"$TOOLS/kin-convert" -q s.xyz s.kinf
pdf s.kinf > kinf.tsv
expect_status 1 "$TOOLS/kin-merge" file.tsv kinf.tsv
expect_stderr_has "that another part holds already"
# (copy.py IN OUT single|replica: x and y in single precision, or moved by 1e-3: another run.)
cat > copy.py <<'PY'
import sys
import numpy as np
lines, out, k = open(sys.argv[1]).read().split("\n"), [], 0
while k < len(lines) and lines[k]:
    n = int(lines[k])
    out += lines[k:k + 2]
    for row in lines[k + 2:k + 2 + n]:
        f = row.split()
        for j in (2, 3):
            v = float(f[j])
            f[j] = repr(float(np.float32(v))) if sys.argv[3] == "single" else repr(v + 1e-3)
        out.append(" ".join(f))
    k += 2 + n
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
/usr/bin/python3 copy.py s.xyz single.xyz single
pdf single.xyz > single.tsv
expect_status 1 "$TOOLS/kin-merge" file.tsv single.tsv
expect_stderr_has "that another part holds already"
# A run of another seed (the same steps and grains, elsewhere) merges, and parts by --frames.
/usr/bin/python3 copy.py s.xyz replica.xyz replica
pdf replica.xyz > replica.tsv
expect_status 0 "$TOOLS/kin-merge" file.tsv replica.tsv
grep -qx '# frames=6' "$work/out" && pass || fail "a replica's frames did not add up: $(grep frames= "$work/out")"
pdf --frames 0:2 s.kinf > first.tsv && pdf --frames 2: - < s.xyz > rest.tsv
expect_status 0 "$TOOLS/kin-merge" first.tsv rest.tsv
mkdir -p glob
"$TOOLS/kin-convert" -q --frames 0 s.xyz glob/dump10769.txt --to lammps
"$TOOLS/kin-convert" -q --frames 0 s.xyz glob/dump10769.vtp && rm -f glob/dump10769_boundingBox.vt?
expect_status 1 "$TOOLS/kin-pdf" -q -c vx 'glob/dump10769.txt' 'glob/dump10769.vtp'
expect_one_line
expect_stderr_has "its frame of step 10769 is glob/dump10769.txt: frame 0's (the same grains and positions): the inputs hold it twice"

# After review: a part whose inputs begin with a replica holds the run all the same (the first
# frame of the inputs, once recorded, let it merge with the run: counted twice).
pdf replica.xyz s.xyz > both.tsv
expect_status 1 "$TOOLS/kin-merge" file.tsv both.tsv
expect_stderr_has "that another part holds already"
# Frames without steps met twice in one read are refused (numbered over the inputs, a copy has
# other numbers), and frames of one step repeated are told apart by their times: a part of them
# merged with them is refused.
sed 's/ Timestep=[0-9]*//' s.xyz > nostep.xyz && cp nostep.xyz nostep2.xyz
expect_status 1 "$TOOLS/kin-pdf" -q -c vx nostep.xyz nostep2.xyz
expect_stderr_has "(no step) is nostep.xyz: frame 0's (the same grains and positions): the inputs hold it twice"
sed 's/ Timestep=[0-9]*/ Timestep=0/' s.xyz > step0.xyz
pdf step0.xyz > all0.tsv && pdf --frames 1: step0.xyz > late0.tsv
expect_status 1 "$TOOLS/kin-merge" all0.tsv late0.tsv
expect_stderr_has "kin-merge: error: late0.tsv: it holds"

# After review: kin-pairs's pairs read by kin-pdf and kin-stats --pairs-pdf of the same frames
# hold the same pairs, witnessed as a table's rows and as frames: refused (they merged, the pairs
# counted twice).
"$TOOLS/kin-pairs" -q --cutoff 1.1 s.xyz | "$TOOLS/kin-pdf" -q -c dvx --bins 4 --range -1:1 > table_pairs.tsv
"$TOOLS/kin-stats" -q s.xyz --pairs-pdf 'frame_pairs.tsv -c dvx --bins 4 --range -1:1 --cutoff 1.1'
expect_status 1 "$TOOLS/kin-merge" table_pairs.tsv frame_pairs.tsv
expect_stderr_has "frame_pairs.tsv: it holds frames of grains and another part rows of a table"

# R6. A filter passes a frame the inputs hold twice on, said once (the statistic after it refuses
# it): converting such a glob is how one finds and drops the copy.
expect_status 0 "$TOOLS/kin-convert" 'glob/dump10769.txt' 'glob/dump10769.vtp' both.xyz
expect_stderr_has "the inputs hold it twice; passed on (a statistic refuses it)"
[ "$(grep -c Properties= both.xyz)" = 2 ] && pass || fail "kin-convert did not pass both frames on"
expect_status 0 "$TOOLS/kin-nonaffine" -q --gdot 0.1 'glob/dump10769.txt' 'glob/dump10769.vtp' -o both_na.xyz
expect_status 1 "$TOOLS/kin-pdf" -q -c dvx both_na.xyz
expect_stderr_has "the inputs hold it twice, and it would count twice"

finish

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

finish

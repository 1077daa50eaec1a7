#!/usr/bin/env bash
# kin-merge: a run split by --shard into 2, 3 or 7 parts, by stride or by block, merged in
# order and in another grouping, gives the table of the unsplit run (integers exactly, reals to
# 1e-12: tests/tools/same_table.py) for kin-pdf, kin-rev, kin-corr (C along y and the map) and
# kin-zones; tables that do not belong together are refused in one line.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
same=$(cd "$(dirname "$0")" && pwd)/same_table.py
cd "$work"
# 11 frames of a pressure-controlled run: the box height changes from frame to frame.
"$TOOLS/kin-shear" -q -I 0.1 -N 400 -L 20 --preshear 0.5 --strain 1.1 --every 0.1 -o - |
  "$TOOLS/kin-nonaffine" -q | "$TOOLS/kin-gradient" -q -o grad.xyz

# table OUT TOOL ARGS... : the tool's table of $input in OUT.
input=grad.xyz splits="3:stride 2:block 7:block 7:stride"
table() {
  local out=$1 tool=$2
  shift 2
  if [ "$tool" = kin-zones ]; then
    "$TOOLS/$tool" -q "$@" --report "$out" -o zones.xyz "$input"
  else
    "$TOOLS/$tool" -q "$@" "$input" > "$out"
  fi
}

# agrees NAME TOOL ARGS... : every split of $input ($splits: parts:how) merges back to the
# unsplit table.
agrees() {
  local name=$1
  shift
  table all.tsv "$@" || { fail "$name: the unsplit run failed"; return; }
  for split in $splits; do
    local n=${split%:*} by=${split#*:}
    local parts=() reversed=()
    for k in $(seq "$n"); do
      table "part$k.tsv" "$@" --shard "$k/$n" --shard-by "$by" || fail "$name: part $k/$n failed"
      parts+=("part$k.tsv")
      reversed=("part$k.tsv" "${reversed[@]}")
    done
    "$TOOLS/kin-merge" "${parts[@]}" > forward.tsv || fail "$name: merging $n parts by $by failed"
    # ((n, n-1), n-2, ..., 1): a merged table merges again, in another order.
    "$TOOLS/kin-merge" "${reversed[@]:0:2}" > pair.tsv &&
      "$TOOLS/kin-merge" pair.tsv "${reversed[@]:2}" > backward.tsv || fail "$name: merging in pairs failed"
    python3 "$same" all.tsv forward.tsv > diff.txt && pass || fail "$name, $n parts by $by: $(cat diff.txt)"
    python3 "$same" all.tsv backward.tsv > diff.txt && pass || fail "$name, $n parts by $by, regrouped: $(cat diff.txt)"
    rm -f part*.tsv
  done
}

agrees "kin-pdf" kin-pdf -c dvx,eps_s,w --range -0.5:0.5 --bins 40
agrees "kin-rev" kin-rev -c eps_s,w --widths 2:8:1
agrees "kin-rev tiled cells" kin-rev -c eps_s --widths 2,3.5,5 --cells tiled
agrees "kin-corr" kin-corr -c dvy --max 6
# The grid would follow each part's first box (40x42 cells, 40x41 for a later frame).
agrees "kin-corr --map" kin-corr -c dvy --map --grid-cells 40,42
agrees "kin-zones" kin-zones -c eps_s,w
# 3D: LAMMPS's triclinic box sheared in xy (the golden input, 3 frames).
"$TOOLS/kin-nonaffine" -q --gdot 0.5 "$(dirname "$same")/../golden/inputs/flow3d.dump" |
  "$TOOLS/kin-gradient" -q -o grad3d.xyz
input=grad3d.xyz splits="3:stride 2:block"
agrees "kin-rev 3D" kin-rev -c eps_s,w --widths 1,1.5,2,3
agrees "kin-corr 3D" kin-corr -c dvy --max 2 --width 0.5
agrees "kin-corr --map 3D" kin-corr -c dvy --map --grid 1.5 --max 2 --width 0.5
agrees "kin-zones 3D" kin-zones -c eps_s,w -k 1
input=grad.xyz

# The comparison itself sees a count off by one.
table all.tsv kin-pdf -c dvx --range -0.5:0.5 --bins 20
awk -F'\t' -v OFS='\t' '$1 == "dvx" && $4 > 0 && !done { $4 += 1; done = 1 } { print }' all.tsv > off.tsv
python3 "$same" all.tsv off.tsv > /dev/null && fail "a changed count compares equal" || pass

# Tables come from stdin and gzip files too, and go to -o.
table p1.tsv kin-pdf -c dvx --range -0.5:0.5 --bins 20 --shard 1/2
table p2.tsv kin-pdf -c dvx --range -0.5:0.5 --bins 20 --shard 2/2
gzip -k p2.tsv
expect_status 0 bash -o pipefail -c "cat p1.tsv | '$TOOLS/kin-merge' - p2.tsv.gz"
python3 "$same" all.tsv "$work/out" > diff.txt && pass || fail "stdin and gzip: $(cat diff.txt)"
grep -qx '# inputs=2 tables' "$work/out" && pass || fail "the inputs are not counted: $(grep inputs "$work/out")"
expect_status 0 "$TOOLS/kin-merge" -o merged.tsv p1.tsv p2.tsv
python3 "$same" all.tsv merged.tsv > diff.txt && pass || fail "-o: $(cat diff.txt)"

# Refused, in one line, naming the table and the setting.
table b10.tsv kin-pdf -c dvx --range -0.5:0.5 --bins 10 --shard 2/2
expect_status 1 "$TOOLS/kin-merge" p1.tsv b10.tsv
expect_stderr "kin-merge: error: b10.tsv: bins differs: 10 here, 20 in the first table"
table dvy.tsv kin-pdf -c dvy --range -0.5:0.5 --bins 20 --shard 2/2
expect_status 1 "$TOOLS/kin-merge" p1.tsv dvy.tsv
expect_stderr "kin-merge: error: dvy.tsv: columns differs: dvy here, dvx in the first table"
table auto1.tsv kin-pdf -c dvx --bins 20 --shard 1/2
table auto2.tsv kin-pdf -c dvx --bins 20 --shard 2/2
expect_status 1 "$TOOLS/kin-merge" auto1.tsv auto2.tsv
expect_stderr "kin-merge: error: auto2.tsv: a table made without --range has bins over its own min:max, which other parts' do not share: give the same --range to every part to merge them"
table rev.tsv kin-rev -c eps_s --widths 2:4:1
expect_status 1 "$TOOLS/kin-merge" p1.tsv rev.tsv
expect_stderr "kin-merge: error: rev.tsv: a kin-rev table, the first is a kin-pdf table"
table c1.tsv kin-corr -c dvy --max 10 --shard 1/2
table c2.tsv kin-corr -c dvy --max 10 --width 2 --shard 2/2
expect_status 1 "$TOOLS/kin-merge" c1.tsv c2.tsv
expect_stderr "kin-merge: error: c2.tsv: coarse_graining differs: 2 here, 1 in the first table"
table m1.tsv kin-corr -c dvy --map --shard 1/3
table m3.tsv kin-corr -c dvy --map --shard 3/3
expect_status 1 "$TOOLS/kin-merge" m1.tsv m3.tsv
expect_stderr "kin-merge: error: m3.tsv: grid differs: 40x41 here, 40x42 in the first table (the parts' first frames differ in size: give every part the same kin-corr --grid-cells)"
expect_status 2 "$TOOLS/kin-merge" p1.tsv p1.tsv
expect_stderr "kin-merge: error: p1.tsv and p1.tsv are the same file: its frames would count twice"
# By device and inode, not by name (issue 22, item 12).
expect_status 2 "$TOOLS/kin-merge" p1.tsv ./p1.tsv
expect_stderr "kin-merge: error: p1.tsv and ./p1.tsv are the same file: its frames would count twice"
"$TOOLS/kin-fit" -q -x W -y sigma rev.tsv > fit.tsv
expect_status 1 "$TOOLS/kin-merge" fit.tsv
expect_stderr "kin-merge: error: fit.tsv: a kin-fit table: kin-merge adds the tables of statistics (kin-pdf (pdf), kin-rev (rev), kin-corr (correlation), kin-zones (zones), kin-msd (msd), kin-vacf (vacf))"
: > empty.tsv
expect_status 1 "$TOOLS/kin-merge" empty.tsv p1.tsv
expect_stderr "kin-merge: error: empty.tsv: empty input"
expect_status 1 "$TOOLS/kin-pdf" -c dvx --range -0.5:0.5 --shard 12/12 grad.xyz
expect_stderr "kin-pdf: error: grad.xyz: shard 12/12 holds no frames (the selection has 11)"
expect_status 2 "$TOOLS/kin-corr" -c dvy --grid-cells 40,42 grad.xyz
expect_stderr "kin-corr: error: --grid-cells: is for --map"

# --into: folders of a part's tables each (pdf gzipped), merged table by table into a folder,
# the same bytes as merging each table alone.
mkdir -p part1 part2
gzip -c p1.tsv > part1/pdf.tsv.gz && cp c1.tsv part1/corr.tsv && table part1/corrmap.tsv kin-corr -c dvy --map --shard 1/2
cp p2.tsv.gz part2/pdf.tsv.gz && table part2/corr.tsv kin-corr -c dvy --max 10 --shard 2/2 &&
  table part2/corrmap.tsv kin-corr -c dvy --map --shard 2/2
expect_status 0 "$TOOLS/kin-merge" -q --into merged part1 part2
for name in pdf.tsv.gz corr.tsv corrmap.tsv; do
  expect_status 0 "$TOOLS/kin-merge" -q -o "alone-$name" "part1/$name" "part2/$name"
  [ -s "merged/$name" ] && pass || fail "--into wrote no merged/$name"
  cmp -s <(gzip -cdf "merged/$name") <(gzip -cdf "alone-$name") && pass || fail "--into: merged/$name differs from its merge alone"
done
[ "$(ls merged | wc -l)" -eq 3 ] && pass || fail "--into wrote other than the 3 tables: $(ls merged)"
# Folders that do not hold the same tables, and what is not a folder, are refused.
rm part2/corr.tsv
expect_status 1 "$TOOLS/kin-merge" --into again part1 part2
expect_stderr "kin-merge: error: part2: has no corr.tsv (part1 has)"
cp c1.tsv part2/corr.tsv && cp c1.tsv part2/extra.tsv
expect_status 1 "$TOOLS/kin-merge" --into again part1 part2
expect_stderr "kin-merge: error: part2: has extra.tsv, part1 has not"
expect_status 1 "$TOOLS/kin-merge" --into again part1 p1.tsv
expect_stderr "kin-merge: error: p1.tsv: not a folder"
mkdir -p none
expect_status 1 "$TOOLS/kin-merge" --into again none part1
expect_stderr "kin-merge: error: none: holds no tables (*.tsv, *.tsv.gz)"
expect_status 2 "$TOOLS/kin-merge" --into again -o x.tsv part1 part2
[ ! -e again ] && pass || fail "a refused --into made its folder"
expect_status 0 "$TOOLS/kin-merge" --help
finish

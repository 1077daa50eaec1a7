#!/usr/bin/env bash
# Silent wrong answers (issue 22, items 14-18): an empty --frames, a text file cut mid-line, a
# power-law fit of non-finite points, the same input twice, a NaN shear rate.
TOOLS=$1
source "$(dirname "$0")/lib.sh"

# 14. --frames "" (an unset $SLICE) is refused, not frame 0.
expect_status 2 "$TOOLS/kin-pdf" -c vx --frames "" s.xyz
expect_stderr "kin-pdf: error: --frames: is empty (expected FIRST:LAST:STEP, e.g. '0', '::10')"
expect_no_stdout

# 15. A text file cut mid-number, no final newline: an error naming its last line.
head -c -10 s.dump > cut.dump
lines=$(wc -l < cut.dump)
expect_status 1 "$TOOLS/kin-info" cut.dump
expect_stderr "kin-info: error: cut.dump:$((lines + 1)): the last line has no newline: the file was cut short (a whole file ends each line)"
head -c -10 s.xyz > cut.xyz
expect_status 1 "$TOOLS/kin-pdf" -c vx cut.xyz
expect_stderr_has "cut.xyz:$(($(wc -l < cut.xyz) + 1)): the last line has no newline"
expect_status 1 "$TOOLS/kin-convert" --frames 2 cut.xyz -
expect_stderr_has "the last line has no newline"
# A whole file still ends cleanly, through skip() too.
expect_status 0 "$TOOLS/kin-convert" --frames 2 s.dump -

# 16. kin-fit: non-finite points refused, naming the row.
printf 'x\ty\n1\t2\n2\tinf\n3\t5\n4\t6\n' > inf.tsv
expect_status 1 "$TOOLS/kin-fit" -x x -y y inf.tsv
expect_stderr "kin-fit: error: inf.tsv: frame 0: row 2: (x, y) = (2, inf): a power law needs positive, finite x and y"
printf 'x\ty\n1e-300\t3e-300\n1e-100\t1e-100\n1e100\t2e100\n1e300\t1e300\n' > wide.tsv
expect_status 0 "$TOOLS/kin-fit" -x x -y y wide.tsv
awk -F'\t' '!/^#/ && $1 != "prefactor" { if ($1 == "nan" || $2 == "nan" || $5 == "nan" || $5 == 1) exit 1 }' "$work/out" &&
  pass || fail "kin-fit over 1e-300..1e300: $(tail -1 "$work/out")"

# 17. The same input twice, by name, by another name, and as one snapshot compressed.
expect_status 2 "$TOOLS/kin-pdf" -c vx s.xyz s.xyz
expect_stderr "kin-pdf: error: s.xyz and s.xyz are the same file: its frames would count twice"
expect_status 2 "$TOOLS/kin-pdf" -c vx s.xyz ./s.xyz
expect_stderr "kin-pdf: error: s.xyz and ./s.xyz are the same file: its frames would count twice"
ln s.xyz linked.xyz
expect_status 2 "$TOOLS/kin-rev" -c vx s.xyz linked.xyz
expect_stderr_has "s.xyz and linked.xyz are the same file"
"$TOOLS/kin-convert" -q --frames 0 s.dump dump.200.txt --to lammps
gzip -k dump.200.txt
"$TOOLS/kin-convert" -q --frames 1 s.dump dump.100.txt --to lammps
expect_status 2 "$TOOLS/kin-pdf" -c vx dump.100.txt dump.200.txt dump.200.txt.gz
expect_stderr "kin-pdf: error: dump.200.txt and dump.200.txt.gz are one snapshot of a series (step 200): its frames would count twice"

# 18. shear_rate=nan: an error naming the frame's line; NaN velocities counted in the report.
sed '2s/shear_rate=0.1/shear_rate=nan/' s.xyz > nanrate.xyz
expect_status 1 "$TOOLS/kin-nonaffine" nanrate.xyz
expect_stderr "kin-nonaffine: error: nanrate.xyz:2: shear_rate=nan is not a finite number"
awk 'NR == 3 { $7 = "nan" } { print }' s.xyz > nanv.xyz
expect_status 0 "$TOOLS/kin-gradient" --frames 0 nanv.xyz
nans=$(awk 'NR == 2 { n = split($0, f, ":"); } NR > 2 && NR <= 202 && $0 ~ /nan/ { c++ } END { print c + 0 }' "$work/out")
expect_stderr_has "from NaN velocities"
reported=$(grep -o 'NaN: [0-9]* with too few neighbours, [0-9]* near singular, [0-9]* from' "$work/err" | awk '{ print $2 + $7 + $10 }')
[ "$reported" = "$nans" ] && pass || fail "kin-gradient reported $reported NaN grains, wrote $nans: $(cat "$work/err")"
# 12. kin-merge: what identifies a part is in its table (# part=: the frames taken, by what they
# hold), so a copy, the same table through stdin, an edited count, reordered rows or other unit
# scales are refused; parts of one file by --frames still merge.
pdf() { "$TOOLS/kin-pdf" -q -c vx --bins 4 --range -1:1 "$@"; }
pdf --frames 0:2 s.xyz > f01.tsv && pdf --frames 2:3 s.xyz > f2.tsv
expect_status 0 "$TOOLS/kin-merge" f01.tsv f2.tsv
grep -qx '# frames=3' "$work/out" && pass || fail "parts by --frames do not merge to 3 frames"
cp f01.tsv copy.tsv
expect_status 1 "$TOOLS/kin-merge" f01.tsv copy.tsv
expect_stderr_has "kin-merge: error: copy.tsv: it holds the frame of step 10769 (200 grains, the same ids and positions) that another part holds already"
expect_status 1 bash -o pipefail -c "cat f01.tsv | '$TOOLS/kin-merge' - f01.tsv"
expect_stderr_has "that another part holds already"
pdf --frames 1:3 s.xyz > f12.tsv
expect_status 1 "$TOOLS/kin-merge" f01.tsv f12.tsv
expect_stderr_has "kin-merge: error: f12.tsv: it holds the frame of step 11748 (200 grains, the same ids and positions) that another part holds already"
sed 's/^# vx.count=400$/# vx.count=4000/' f01.tsv > edited.tsv
grep -q 'vx.count=4000' edited.tsv && pass || fail "the test's edit did not happen: $(grep vx.count f01.tsv)"
expect_status 1 "$TOOLS/kin-merge" f2.tsv edited.tsv
expect_stderr_has "vx.count is 4000, but its histogram holds 400 values (bins, below and above)"
awk 'BEGIN { FS = OFS = "\t" } /^vx\t/ { n++; if (n == 2) { held = $0; next } if (n == 3) { print; print held; next } } { print }' f01.tsv > swapped.tsv
expect_status 1 "$TOOLS/kin-merge" f2.tsv swapped.tsv
expect_stderr_has "(rows out of order?)"
"$TOOLS/kin-pdf" -q -c vx --bins 4 --range -5:5 --units inertial --pressure 1 --frames 0 s.xyz > P1.tsv
"$TOOLS/kin-pdf" -q -c vx --bins 4 --range -5:5 --units inertial --pressure 4 --frames 1 s.xyz > P4.tsv
expect_status 1 "$TOOLS/kin-merge" P1.tsv P4.tsv
expect_stderr "kin-merge: error: P4.tsv: unit_scales differs: d=frames rho=frames P=4 here, d=frames rho=frames P=1 in the first table"
mkdir -p A B && cp f01.tsv A/pdf.tsv && cp f2.tsv B/pdf.tsv
expect_status 2 "$TOOLS/kin-merge" --into A A B
[ "$(grep '^# frames=' A/pdf.tsv)" = "# frames=2" ] && pass || fail "--into A A B changed A/pdf.tsv"

# 13. kin-blocks: the same table twice, and blocks of unequal length, are refused.
expect_status 1 "$TOOLS/kin-blocks" -k vx.std f01.tsv f01.tsv f2.tsv
expect_stderr_has "f01.tsv: it holds the frame of step 10769"
pdf s.xyz > all3.tsv && pdf --frames 0 s.dump > one.tsv
expect_status 1 "$TOOLS/kin-blocks" -k vx.std all3.tsv one.tsv
expect_stderr "kin-blocks: error: blocks of unequal length: one.tsv holds 1 frames, all3.tsv 3 (equal blocks to within a frame: --shard K/B --shard-by block)"
pdf --frames 1 s.xyz > b1.tsv
expect_status 0 "$TOOLS/kin-blocks" -k vx.std f2.tsv b1.tsv
finish

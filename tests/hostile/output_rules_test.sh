#!/usr/bin/env bash
# Data loss, output rules and messages (issue 34, items 11-13 and 15): a run's several outputs
# are put in place only once all are made; binary frames never reach a terminal, by whatever
# name; two outputs on one stdout are refused; kin-table's and the kin stream's messages say
# what is wrong, and a table's byte order mark is passed over.
TOOLS=$(cd "$1" && pwd)  # lib.sh works in a folder of its own
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/lib.sh"

no_temporaries() {
  [ -z "$(find . -name '.*.tmp*')" ] && pass || fail "temporaries left: $(find . -name '.*.tmp*')"
}

# 11. A run's outputs are put in place only when all are made: kin-merge --into that fails on
# a later table, kin-stats whose second statistic has nothing to histogram.
pdf() { "$TOOLS/kin-pdf" -q s.xyz -c "$1" --range -1:1 --frames "$2"; }
mkdir A B C
pdf vx 0 > A/a_vx.tsv && pdf vy 0 > A/b_vy.tsv
pdf vx 1 > B/a_vx.tsv && pdf vy 1 > B/b_vy.tsv
pdf vx 2 > C/a_vx.tsv && "$TOOLS/kin-pdf" -q s.xyz -c vy --range -1:1 --bins 7 --frames 2 > C/b_vy.tsv
"$TOOLS/kin-merge" -q --into DIR A B
save DIR/a_vx.tsv DIR/b_vy.tsv
expect_status 1 "$TOOLS/kin-merge" --into DIR A C  # C's b_vy.tsv has other bins
expect_stderr_has "C/b_vy.tsv"
unchanged DIR/a_vx.tsv DIR/b_vy.tsv
no_temporaries
# kin-stats: a column all NaN has nothing to histogram, after the tables before it are made.
awk '/Properties=/ { sub(/omegaz:R:1/, "omegaz:R:1:bad:R:1") } NF >= 10 && !/Properties=/ { $0 = $0 " nan" } { print }' \
  s.xyz > nan.xyz
"$TOOLS/kin-stats" -q nan.xyz --blocks 3 --pdf 'first.tsv -c vy' --pdf 'blk{block}.tsv -c vy' --pdf 'last.tsv -c vx'
save first.tsv blk1.tsv blk2.tsv blk3.tsv last.tsv
expect_status 1 "$TOOLS/kin-stats" nan.xyz --blocks 3 --pdf 'first.tsv -c vx' --pdf 'blk{block}.tsv -c vx' \
  --pdf 'last.tsv -c bad'
expect_stderr_has "column 'bad' has nothing to histogram"
unchanged first.tsv blk1.tsv blk2.tsv blk3.tsv last.tsv
no_temporaries
# ... and stdout gets no table of a failed run.
expect_status 1 "$TOOLS/kin-stats" nan.xyz --pdf '- -c vx' --pdf 'last.tsv -c bad'
expect_no_stdout
unchanged last.tsv
# The run that succeeds puts every one in place, stdout's too.
expect_status 0 "$TOOLS/kin-stats" -q nan.xyz --pdf '- -c vx' --pdf 'last.tsv -c vy'
grep -q '^# vx.count=' "$work/out" && pass || fail "stdout's table was not written: $(head -c 200 "$work/out")"
grep -q '^# vy.count=' last.tsv && pass || fail "last.tsv is not the table of vy"

# 12. Binary frames reach no terminal, whatever name it has: the descriptor written is asked.
for name in - /dev/stdout /dev/fd/1 /proc/self/fd/1 /dev/tty; do
  shown=$name
  [ "$name" = - ] && shown=stdout
  expect_status 1 /usr/bin/python3 "$here/on_terminal.py" "$TOOLS/kin-convert" s.xyz "$name" --to kin
  expect_stderr "kin-convert: error: $shown is a terminal: kin frames are binary; pipe them into a kin tool (kin-pdf, kin-convert ...) or give -o FILE.kinf (--to extxyz for text)"
  grep -qa KINF "$work/out" && fail "$name: kin frames reached the terminal" || pass
  expect_no_stdout
done
# Through a pipe, the same names give the frames.
"$TOOLS/kin-convert" s.xyz /dev/stdout --to kin | "$TOOLS/kin-convert" - --to extxyz > through.xyz
cmp -s through.xyz s.xyz && pass || fail "kin frames through /dev/stdout and a pipe differ"

# 13. Two outputs on one stdout are refused before anything is written, naming both options,
# whether stdout is a file or a pipe.
piped() { bash -o pipefail -c '"$@" | cat' piped "$@"; }  # CMD with its stdout a pipe
expect_status 2 "$TOOLS/kin-stats" s.xyz --pdf '- -c vy' --pdf '- -c vx'
expect_stderr "kin-stats: error: --pdf - and --pdf - are both stdout: two outputs would be mixed on it (name a file for one)"
expect_no_stdout
expect_status 2 piped "$TOOLS/kin-stats" s.xyz --pdf '- -c vy' --pdf '- -c vx'
expect_stderr "kin-stats: error: --pdf - and --pdf - are both stdout: two outputs would be mixed on it (name a file for one)"
expect_no_stdout
expect_status 2 piped "$TOOLS/kin-stats" s.xyz --pdf '- -c vy' --pdf '/dev/stdout -c vx'
expect_stderr "kin-stats: error: --pdf - and --pdf /dev/stdout are both stdout: two outputs would be mixed on it (name a file for one)"
expect_no_stdout
expect_status 2 "$TOOLS/kin-stats" s.xyz --pdf '- -c vy' --pdf '/proc/self/fd/1 -c vx'
expect_stderr "kin-stats: error: --pdf - and --pdf /proc/self/fd/1 are both stdout: two outputs would be mixed on it (name a file for one)"
expect_status 2 piped "$TOOLS/kin-zones" s.xyz -c vx --report /dev/fd/1
expect_stderr "kin-zones: error: -o - and --report /dev/fd/1 are both stdout: two outputs would be mixed on it (name a file for one)"
expect_no_stdout
# The report alone on stdout is one output.
expect_status 0 "$TOOLS/kin-zones" -q s.xyz -c vx --report - --report-only
grep -q '^# tool=kin-zones' "$work/out" && pass || fail "kin-zones --report - --report-only wrote no report"

# 15. Messages: kin-table --join names the table at fault; a byte order mark is passed over; a
# key named twice or empty in -k, or twice in a table's header, is refused; an end record of
# another length than 8 is damage, not a count of 0 frames.
printf '# tool=x\nk\tv\n1\t10\n2\t20\n' > a.tsv
printf '# tool=y\nj\tw\n1\t5\n' > nokey.tsv
printf '# tool=y\nk\tw\n1\t5\n1\t6\n' > twice.tsv
expect_status 1 "$TOOLS/kin-table" --join k a.tsv nokey.tsv
expect_stderr "kin-table: error: nokey.tsv: no column 'k' in the table (it has j, w)"
expect_status 1 "$TOOLS/kin-table" --join k a.tsv twice.tsv
expect_stderr "kin-table: error: twice.tsv: two rows have k=1 (--join needs each key once in the second table)"
expect_status 1 "$TOOLS/kin-table" --join k nokey.tsv a.tsv
expect_stderr "kin-table: error: nokey.tsv: no column 'k' in the table (it has j, w)"
printf '\xef\xbb\xbf# a=1\nx\ty\n3\t4\n' > bom.tsv
printf '\xef\xbb\xbfx\ty\n3\t4\n' > bom_names.tsv
expect_status 0 "$TOOLS/kin-table" -k a bom.tsv
[ "$(cat "$work/out")" = 1 ] && pass || fail "the BOM table's key a: '$(cat "$work/out")'"
expect_status 0 "$TOOLS/kin-table" -c x bom_names.tsv
[ "$(cat "$work/out")" = 3 ] && pass || fail "the BOM table's column x: '$(cat "$work/out")'"
expect_status 2 "$TOOLS/kin-table" -k tool,tool a.tsv
expect_stderr "kin-table: error: --keys: names 'tool' twice"
expect_status 2 "$TOOLS/kin-table" -k 'tool,' a.tsv
expect_stderr "kin-table: error: --keys: 'tool,' has an empty name"
printf '# a=1\n# b=2\n# a=3\nx\n1\n' > dup.tsv
expect_status 1 "$TOOLS/kin-table" -k a dup.tsv
expect_stderr "kin-table: error: dup.tsv:3: header key 'a' is given twice (first on line 1)"
expect_status 1 "$TOOLS/kin-pdf" -c x dup.tsv
expect_stderr "kin-pdf: error: dup.tsv:3: header key 'a' is given twice (first on line 1)"
# The end record, rewritten with a payload of 0 and of 16 bytes and its CRC made to match.
"$TOOLS/kin-convert" s.xyz three.kinf
for length in 0 16; do
  /usr/bin/python3 - "$length" three.kinf "end$length.kinf" << 'EOF'
import struct, sys, zlib
length, src, dst = int(sys.argv[1]), sys.argv[2], sys.argv[3]
data = open(src, "rb").read()
assert data[-24:-20] == b"DONE"
record = b"DONE" + struct.pack("<Q", length) + struct.pack("<Q", 3) * (length // 8)
open(dst, "wb").write(data[:-24] + record + struct.pack("<I", zlib.crc32(record)))
EOF
  expect_status 1 "$TOOLS/kin-convert" "end$length.kinf" --to extxyz -o /dev/null
  expect_stderr "kin-convert: error: end$length.kinf: the end record is damaged: its payload is $length bytes, not 8 (one u64, the count of frames)"
done

finish

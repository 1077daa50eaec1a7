#!/usr/bin/env bash
# Output rules and messages (issue 34, items 12, 13 and 15): binary frames never reach a
# terminal, by whatever name; two outputs on one stdout are refused; kin-table's and the kin
# stream's messages say what is wrong, and a table's byte order mark is passed over.
TOOLS=$(cd "$1" && pwd)  # lib.sh works in a folder of its own
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/lib.sh"

save() { mkdir -p saved && cp -p "$@" saved/; }
unchanged() {
  local f
  for f in "$@"; do
    cmp -s "$f" "saved/$(basename "$f")" || { fail "$f was changed or removed"; return; }
  done
  pass
}
no_temporaries() {
  [ -z "$(find . -name '.*.tmp*')" ] && pass || fail "temporaries left: $(find . -name '.*.tmp*')"
}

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

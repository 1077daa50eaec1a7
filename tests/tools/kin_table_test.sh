#!/usr/bin/env bash
# kin-table: header values, columns, selected rows and joins of kin tables by name, exactly as
# the table holds them; what is not there is an error naming it.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
cd "$work"
printf '# tool=test\n# n=3\n# label=a b\n# types=text real integer\nq\tv\tk\nx\t0.5\t1\ny\t-2.25e-07\t2\nx\t4\t3\n' > t.tsv
printf '# tool=test\nk\tw\tv\n3\t30\t9\n1\t10\t7\n' > u.tsv

expect_status 0 "$TOOLS/kin-table" t.tsv -k n,label
[ "$(cat "$work/out")" = $'3\ta b' ] && pass || fail "-k: $(cat "$work/out")"
expect_status 0 "$TOOLS/kin-table" t.tsv -c v,k -w q=x
[ "$(cat "$work/out")" = $'0.5\t1\n4\t3' ] && pass || fail "-c -w: $(cat "$work/out")"
expect_status 0 "$TOOLS/kin-table" t.tsv -c v -w q=x --first
[ "$(cat "$work/out")" = 0.5 ] && pass || fail "--first: $(cat "$work/out")"
# A number matches by value: 2e0 is the integer 2, -2.25e-7 the real written -2.25e-07.
expect_status 0 "$TOOLS/kin-table" t.tsv -c q -w k=2e0 -w v=-2.25e-7
[ "$(cat "$work/out")" = y ] && pass || fail "-w by value: $(cat "$work/out")"
expect_status 0 "$TOOLS/kin-table" t.tsv -c k -w q=x --max v
[ "$(cat "$work/out")" = 3 ] && pass || fail "--max: $(cat "$work/out")"
expect_status 0 "$TOOLS/kin-table" t.tsv --index k
[ "$(cat "$work/out")" = 3 ] && pass || fail "--index: $(cat "$work/out")"
expect_status 0 "$TOOLS/kin-table" t.tsv --names
[ "$(cat "$work/out")" = $'q\nv\nk' ] && pass || fail "--names: $(cat "$work/out")"
# --table keeps the types and renames; the result reads back as a kin table.
expect_status 0 "$TOOLS/kin-table" t.tsv --table -c value=v,k -w q=x -o sub.tsv
[ "$("$TOOLS/kin-table" sub.tsv -c value,k | tr '\n' ' ')" = $'0.5\t1 4\t3 ' ] && pass || fail "--table: $(cat sub.tsv)"
grep -qx '# types=real integer' sub.tsv && pass || fail "--table types: $(cat sub.tsv)"
# --join: the rows with the same key, in the first table's order; a name both have gets _2.
expect_status 0 "$TOOLS/kin-table" t.tsv u.tsv --join k
"$TOOLS/kin-table" "$work/out" -c q,v,k,w,v_2 > joined.txt 2>&1
[ "$(cat joined.txt)" = $'x\t0.5\t1\t10\t7\nx\t4\t3\t30\t9' ] && pass || fail "--join: $(cat joined.txt)"

# What is not there.
expect_status 1 "$TOOLS/kin-table" t.tsv -k nope
expect_stderr "kin-table: error: t.tsv: no 'nope' in the table's header"
expect_status 1 "$TOOLS/kin-table" t.tsv -c v -w q=z --first
expect_stderr "kin-table: error: t.tsv: no row with q=z"
expect_status 1 "$TOOLS/kin-table" t.tsv -c nope
grep -q "no column 'nope'" "$work/err" && pass || fail "-c nope: $(cat "$work/err")"
expect_status 2 "$TOOLS/kin-table" t.tsv -k n -c v
expect_status 2 "$TOOLS/kin-table" t.tsv -c v -w novalue
finish

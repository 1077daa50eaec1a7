#!/usr/bin/env bash
# Hostile input, damaged checkpoints (issue 15, item 3): a checkpoint with any one bit flipped,
# or a frames file beside it with one digit changed, is refused; the intact pair resumes to the
# bytes of an uninterrupted run.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
run=(-I 0.2 -N 200 -L 12 --preshear 0.2 --strain 3 --every 0.1 --seed 3 --threads 1)
"$TOOLS/kin-shear" -q "${run[@]}" -o whole.xyz
"$TOOLS/kin-shear" -q "${run[@]}" --checkpoint run.ckpt -o run.xyz &
pid=$!
# Killed once two frames are in the frames file (frames are 0.1 strain apart).
for _ in $(seq 400); do
  frames=$(grep -c '^200$' run.ckpt.frames.xyz 2> /dev/null)
  [ "${frames:-0}" -ge 2 ] && break
  sleep 0.02
done
kill -KILL "$pid" 2> /dev/null
{ wait "$pid"; } 2> /dev/null
[ -s run.ckpt ] && [ -s run.ckpt.frames.xyz ] || { fail "the killed run left no checkpoint"; finish; exit; }
cp run.ckpt good.ckpt
cp run.ckpt.frames.xyz good.frames

# 30 single-bit flips at random places: every one refused, with one line.
size=$(stat -c %s good.ckpt)
refused=0
for k in $(seq 30); do
  offset=$(( (RANDOM * 32768 + RANDOM) % size ))
  bit=$(( RANDOM % 8 ))
  cp good.ckpt run.ckpt
  cp good.frames run.ckpt.frames.xyz
  /usr/bin/python3 -c "import sys; p, o, b = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]); d = bytearray(open(p, 'rb').read()); d[o] ^= 1 << b; open(p, 'wb').write(d)" run.ckpt "$offset" "$bit"
  "$TOOLS/kin-shear" -q --restart --checkpoint run.ckpt -o flipped.xyz > /dev/null 2> err.txt
  status=$?
  if [ "$status" -eq 1 ] && [ "$(wc -l < err.txt)" -eq 1 ] && [ ! -e flipped.xyz ]; then
    refused=$((refused + 1))
  else
    echo "bit $bit of byte $offset: exit $status, $(cat err.txt)"
  fi
done
[ "$refused" -eq 30 ] && pass || fail "$((30 - refused)) of 30 damaged checkpoints were not refused"

# A digit of the frames file changed (the same length): refused.
cp good.ckpt run.ckpt
awk 'NR == 5 { sub(/[0-9]/, ($0 ~ /^[^0-9]*1/ ? "2" : "1")) } { print }' good.frames > run.ckpt.frames.xyz
cmp -s good.frames run.ckpt.frames.xyz && fail "the frames file was not changed (test)"
expect_status 1 "$TOOLS/kin-shear" -q --restart --checkpoint run.ckpt -o edited.xyz
expect_stderr "kin-shear: error: run.ckpt.frames.xyz: damaged, or not the frames file of run.ckpt (its checksum differs)"
[ ! -e edited.xyz ] && pass || fail "an output was written from a damaged frames file"

# Cut short, or a checkpoint of another version: refused.
head -c $((size / 2)) good.ckpt > run.ckpt
cp good.frames run.ckpt.frames.xyz
expect_status 1 "$TOOLS/kin-shear" -q --restart --checkpoint run.ckpt -o cut.xyz
expect_stderr "kin-shear: error: run.ckpt: checkpoint is truncated or has bytes past its end"
/usr/bin/python3 -c "import sys; d = bytearray(open('good.ckpt', 'rb').read()); d[8] = 7; open('run.ckpt', 'wb').write(d)"
expect_status 1 "$TOOLS/kin-shear" -q --restart --checkpoint run.ckpt -o other.xyz
expect_stderr_has "a checkpoint of version 7, and this kin-shear reads version 3"

# The intact pair: the same bytes as the uninterrupted run.
cp good.ckpt run.ckpt
cp good.frames run.ckpt.frames.xyz
expect_status 0 "$TOOLS/kin-shear" -q --restart --checkpoint run.ckpt -o run.xyz
cmp -s whole.xyz run.xyz && pass || fail "the resumed run differs from the uninterrupted one"
finish

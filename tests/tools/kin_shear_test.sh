#!/usr/bin/env bash
# kin-shear from the shell: bad options, an unwritable output, a killed run restarted from its
# checkpoint giving the same trajectory byte for byte, and the stream it writes read by the tools.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
cd "$work"
small=(-I 0.2 -N 200 -L 12 --preshear 0.2 --strain 0.6 --every 0.1 --seed 3)
long=(-I 0.2 -N 400 -L 16 --preshear 0.2 --strain 4 --every 0.1 --seed 3)

expect_status 2 "$TOOLS/kin-shear" -I -0.1 -o run.xyz
expect_stderr "kin-shear: error: --inertial: '-0.1' is not a number in [1e-06, 10]"
expect_status 2 "$TOOLS/kin-shear" -N 50 -L 100 -o run.xyz
grep -q "too few grains (50) for a box 100.000000 d long" "$work/err" && pass || fail "too few grains: $(cat "$work/err")"
expect_status 2 "$TOOLS/kin-shear" "${small[@]}"
expect_status 1 "$TOOLS/kin-shear" "${small[@]}" -o /nonexistent/run.xyz
grep -q "^kin-shear: error: .*nonexistent" "$work/err" && pass || fail "unwritable output: $(cat "$work/err")"
expect_status 2 "$TOOLS/kin-shear" --restart -o run.xyz
expect_status 1 "$TOOLS/kin-shear" --restart --checkpoint nosuch.ckpt -o run.xyz
expect_stderr "kin-shear: error: nosuch.ckpt: cannot open the checkpoint: No such file or directory"
expect_status 2 "$TOOLS/kin-shear" --restart --checkpoint nosuch.ckpt -I 0.1 -o run.xyz
echo "not a checkpoint" > bad.ckpt
expect_status 1 "$TOOLS/kin-shear" --restart --checkpoint bad.ckpt -o run.xyz
expect_stderr "kin-shear: error: bad.ckpt: not a kin-shear checkpoint"
expect_status 0 "$TOOLS/kin-shear" --help

# The whole run, and the same run killed part-way (SIGKILL: nothing gets to clean up) and
# restarted: the same bytes, and the checkpoint intact after the kill. Frames of 1 and 2
# threads are the same too.
expect_status 0 "$TOOLS/kin-shear" "${small[@]}" --threads 1 -o whole.xyz
expect_status 0 "$TOOLS/kin-shear" "${small[@]}" --threads 2 -o two.xyz
cmp -s whole.xyz two.xyz && pass || fail "1 and 2 threads differ"
[ "$(grep -c Lattice whole.xyz)" -eq 6 ] && pass || fail "expected 6 frames, got $(grep -c Lattice whole.xyz)"
expect_status 0 "$TOOLS/kin-shear" "${long[@]}" -o long.xyz
"$TOOLS/kin-shear" "${long[@]}" --checkpoint run.ckpt -o part.xyz 2> /dev/null &
pid=$!
frames_so_far() { cat run.ckpt.frames.xyz 2> /dev/null | grep -c Lattice; }
for _ in $(seq 1 600); do
  [ "$(frames_so_far)" -ge 3 ] && break
  sleep 0.02
done
kill -9 "$pid" 2> /dev/null
wait "$pid" 2> /dev/null
if [ -f part.xyz ]; then
  echo "note: the run finished before it could be killed; restart not exercised" >&2
else
  [ -f run.ckpt ] && pass || fail "no checkpoint after the kill"
  expect_status 0 "$TOOLS/kin-shear" --restart --checkpoint run.ckpt -o resumed.xyz
  cmp -s long.xyz resumed.xyz && pass || fail "restarted run differs from the whole run"
  [ ! -f run.ckpt ] && [ ! -f run.ckpt.frames.xyz ] && pass || fail "checkpoint left behind after completion"
fi

# A stream into the kinematics tools.
expect_status 0 bash -o pipefail -c "'$TOOLS/kin-shear' ${small[*]} -o - | '$TOOLS/kin-gradient' | '$TOOLS/kin-pdf' -c eps_s > pdf.tsv"
grep -q '^# eps_s.count=' pdf.tsv && pass || fail "no PDF from the kin-shear stream"
finish

#!/usr/bin/env bash
# The filter tools take small frames several at a time, one per thread, and write them in
# input order: the output (every format) and the messages must be those of one thread, also
# when a frame in the middle is bad, whether the reader or the tool finds it. (What reaches
# stdout before an error is what the output buffer had flushed: the same either way.)
TOOLS=$1
source "$(dirname "$0")/lib.sh"
cd "$work"
"$TOOLS/kin-shear" -q -I 0.1 -N 300 -L 17 --preshear 0.2 --strain 1.2 --every 0.05 -o flow.xyz
[ "$(grep -c Lattice flow.xyz)" -eq 24 ] && pass || fail "expected 24 frames"

# Both threads counts, every output format, and the stderr line with the counts.
for ext in xyz dump h5; do
  for t in 1 2; do
    expect_status 0 env OMP_NUM_THREADS=$t bash -o pipefail -c "'$TOOLS/kin-nonaffine' flow.xyz | '$TOOLS/kin-gradient' -o grad$t.$ext"
    cp "$work/err" err$t
  done
  cmp -s grad1.$ext grad2.$ext && pass || fail "1 and 2 threads write different $ext"
  cmp -s err1 err2 && pass || fail "1 and 2 threads say different things: $(cat err1) / $(cat err2)"
done
grep -q "grains 7200, NaN" err1 && pass || fail "kin-gradient's count line: $(cat err1)"
# Run on the frames one by one, the same bytes.
: > one_by_one.xyz
for k in $(seq 0 23); do
  "$TOOLS/kin-nonaffine" -q --frames $k:$((k + 1)) flow.xyz | "$TOOLS/kin-gradient" -q >> one_by_one.xyz ||
    fail "frame $k alone: kin-nonaffine | kin-gradient failed"
done
cmp -s one_by_one.xyz grad1.xyz && pass || fail "frames one at a time differ from the stream"

# A stream cut inside frame 14: the reader's error, after what one thread would have written.
lines=$(awk '/Lattice/ { n++ } n == 14 { print NR + 100; exit }' flow.xyz)
head -n "$lines" flow.xyz > cut.xyz
# nonaffine_failing FILE: kin-nonaffine on 1 and 2 threads, expected to fail; FILE1.xyz FILE2.xyz
# and FILEerr1 FILEerr2 get what each wrote.
nonaffine_failing() {
  for t in 1 2; do
    expect_status 1 env OMP_NUM_THREADS=$t "$TOOLS/kin-nonaffine" -q "$1.xyz"
    cp "$work/out" "$1$t.xyz"
    cp "$work/err" "$1err$t"
  done
}
nonaffine_failing cut
cmp -s cut1.xyz cut2.xyz && pass || fail "a cut stream: 1 and 2 threads write different frames"
cmp -s cuterr1 cuterr2 && pass || fail "a cut stream: different errors: $(cat cuterr1) / $(cat cuterr2)"
grep -q "cut.xyz:$((lines + 1)): expected a particle line" cuterr2 && pass || fail "a cut stream's error: $(cat cuterr2)"

# Frame 10 without its shear rate: kin-nonaffine (which needs it) stops there, with the
# message of one thread, although later frames have been read and done by then.
awk '/Lattice/ { n++ } n == 11 && /Lattice/ { sub(/ shear_rate=[^ ]*/, "") } { print }' flow.xyz > norate.xyz
nonaffine_failing norate
cmp -s norate1.xyz norate2.xyz && pass || fail "a bad frame: 1 and 2 threads write different frames"
grep -q "no shear rate" norateerr2 && cmp -s norateerr1 norateerr2 && pass || fail "a bad frame's error: $(cat norateerr2)"
# And cut inside frame 12, read while frame 10 is being done: frame 10's error still comes first.
lines=$(awk '/Lattice/ { n++ } n == 13 { print NR + 50; exit }' norate.xyz)
head -n "$lines" norate.xyz > both.xyz
nonaffine_failing both
grep -q "no shear rate" botherr2 && cmp -s botherr1 botherr2 && pass || fail "two bad frames: $(cat botherr1) / $(cat botherr2)"
finish

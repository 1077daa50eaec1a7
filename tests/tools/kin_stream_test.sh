#!/usr/bin/env bash
# kin's frame stream between tools: the same tables as extended XYZ between them (the golden
# pipeline's, and with kin-strain), frames through pipes bit-identical, frames and shards
# selected in a stream, a cut stream (an upstream tool that stopped) refused, and no binary to
# a terminal.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
cd "$work"
"$TOOLS/kin-shear" -q -I 0.1 -N 300 -L 18 --preshear 0.5 --strain 0.6 --every 0.1 -o run.xyz
no_part() { grep -v '^# part='; }  # (a table's part names its input's content, text or stream)
"$TOOLS/kin-nonaffine" -q run.xyz | "$TOOLS/kin-gradient" -q | "$TOOLS/kin-pdf" -q -c dvy,eps_s,w,eps_v --bins 8 |
  no_part > text.tsv
"$TOOLS/kin-nonaffine" -q --to kin run.xyz | "$TOOLS/kin-gradient" -q --to kin |
  "$TOOLS/kin-pdf" -q -c dvy,eps_s,w,eps_v --bins 8 | no_part > stream.tsv
cmp -s text.tsv stream.tsv && pass || fail "the pipeline's table differs with the stream: $(diff text.tsv stream.tsv | head -5)"
"$TOOLS/kin-strain" -q --lag 2 --to kin run.xyz | "$TOOLS/kin-pdf" -q -c D2min | no_part > s_stream.tsv
"$TOOLS/kin-strain" -q --lag 2 run.xyz | "$TOOLS/kin-pdf" -q -c D2min | no_part > s_text.tsv
cmp -s s_text.tsv s_stream.tsv && pass || fail "kin-strain's D2min differs through the stream"
# Frames through two pipes and back to text: byte for byte the text written directly.
"$TOOLS/kin-convert" -q --to kin run.xyz - | "$TOOLS/kin-convert" -q --to kin - - | "$TOOLS/kin-convert" -q - back.xyz
"$TOOLS/kin-convert" -q run.xyz direct.xyz
cmp -s back.xyz direct.xyz && pass || fail "frames through the stream differ"
# -o by extension; --frames and --shard pass frames over in a stream as in text.
"$TOOLS/kin-gradient" -q run.xyz -o g.kinf && "$TOOLS/kin-gradient" -q run.xyz -o g.xyz
for select in "--frames 2:5" "--shard 2/3" "--shard 2/3 --shard-by block"; do
  a=$("$TOOLS/kin-pdf" -q -c eps_s $select g.kinf | no_part | grep -v '^# inputs=')
  b=$("$TOOLS/kin-pdf" -q -c eps_s $select g.xyz | no_part | grep -v '^# inputs=')
  [ "$a" = "$b" ] && pass || fail "$select: the stream's table differs"
done
# A stream cut inside a frame, or between frames (a tool upstream that failed), is refused.
size=$(stat -c %s g.kinf)
head -c $((size / 2)) g.kinf > cut.kinf
expect_status 1 "$TOOLS/kin-pdf" -q -c eps_s cut.kinf
grep -q "is cut short: the stream ends inside its record" "$work/err" && pass || fail "cut: $(cat "$work/err")"
head -c $((size - 24)) g.kinf | "$TOOLS/kin-pdf" -q -c eps_s - > /dev/null 2> unended.txt
status=$?
[ "$status" = 1 ] && grep -q "stops after 6 frames without its end record" unended.txt && pass ||
  fail "no end record: exit $status, $(cat unended.txt)"
# Binary never goes to a terminal (script gives the tool a pty for stdout).
if command -v script > /dev/null; then
  script -qec "$TOOLS/kin-convert -q --to kin $work/run.xyz -" /dev/null > tty.txt 2>&1
  status=$?
  [ "$status" = 1 ] && grep -q "stdout is a terminal: kin frames are binary" tty.txt && pass ||
    fail "binary to a terminal: exit $status, $(head -c 300 tty.txt)"
  script -qec "$TOOLS/kin-nonaffine -q --to kin $work/run.xyz" /dev/null > tty2.txt 2>&1
  grep -q "stdout is a terminal" tty2.txt && pass || fail "kin-nonaffine --to kin to a terminal: $(head -c 300 tty2.txt)"
fi
# A stage of a pipeline runs with OpenMP's idle threads waiting passively (tools/common/
# pipe_waiting.cpp), unless the user chose a policy; a tool reading a file does not start again.
# Seen in the environment of the tool while it waits for its input on a FIFO.
policy_of() {  # policy_of FIFO CMD...: the OMP_WAIT_POLICY the command runs with, reading FIFO
  local fifo=$1; shift
  "$@" > /dev/null 2>&1 &
  local pid=$! seen="" k
  exec 3> "$fifo"
  for k in $(seq 50); do
    seen=$(tr '\0' '\n' < /proc/$pid/environ 2> /dev/null | grep '^OMP_WAIT_POLICY=' || true)
    [ -n "$seen" ] && break
    sleep 0.1
  done
  cat g.kinf >&3
  exec 3>&-
  wait $pid
  echo "${seen:-unset}"
}
mkfifo fifo
[ "$(policy_of fifo sh -c "exec '$TOOLS/kin-pdf' -q -c eps_s < fifo")" = OMP_WAIT_POLICY=passive ] && pass ||
  fail "a tool reading a pipe does not wait passively"
[ "$(OMP_WAIT_POLICY=active policy_of fifo sh -c "exec '$TOOLS/kin-pdf' -q -c eps_s < fifo")" = OMP_WAIT_POLICY=active ] &&
  pass || fail "the user's OMP_WAIT_POLICY was not kept"
[ "$(policy_of fifo sh -c "exec '$TOOLS/kin-pdf' -q -c eps_s fifo < /dev/null > out.tsv")" = unset ] && pass ||
  fail "a tool without a pipe on stdin or stdout started again"
# The pipe out of a tool holds 1 MB (formats/src/pipe_buffer.hpp), seen from its reading end once
# the first byte has come (F_GETPIPE_SZ is 1032).
size=$("$TOOLS/kin-convert" -q --to kin run.xyz - | /usr/bin/python3 -c '
import fcntl, sys
sys.stdin.buffer.read(1)
print(fcntl.fcntl(sys.stdin.fileno(), 1032))
sys.stdin.buffer.read()')
[ "$size" -ge 1048576 ] 2> /dev/null && pass || fail "the pipe holds $size bytes"
finish

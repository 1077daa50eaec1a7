#!/usr/bin/env bash
# The time axis (issue 34, items 1, 5, 7, 8 and kin-msd's messages of 15): shards of kin-strain,
# missing snapshots and times as text holds them, NaN in kin-vacf, block shards of origins.
TOOLS=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
"$TOOLS/kin-shear" -q --inertial 0.1 --grains 150 --length 12 --preshear 0.2 --strain 0.6 --every 0.05 --seed 3 -o run.kinf
"$TOOLS/kin-convert" -q run.kinf run.xyz
frames=$(grep -c Properties= run.xyz)
[ "$frames" -ge 10 ] && pass || fail "the run has $frames frames"
# same_frames A B...: the frames of A are the frames of B... together, byte for byte, by step.
same_frames() {
  /usr/bin/python3 - "$@" <<'PY'
import re, sys
def frames(path):
    lines, out, k = open(path).read().split("\n"), {}, 0
    while k < len(lines) and lines[k]:
        n = int(lines[k])
        step = int(re.search(r"Timestep=(-?\d+)", lines[k + 1]).group(1))
        if step in out:
            sys.exit(f"{path}: step {step} twice")
        out[step] = "\n".join(lines[k:k + 2 + n])
        k += 2 + n
    return out
whole, parts = frames(sys.argv[1]), {}
for p in sys.argv[2:]:
    for step, text in frames(p).items():
        if step in parts:
            sys.exit(f"step {step} in two parts")
        parts[step] = text
if sorted(whole) != sorted(parts):
    sys.exit(f"the whole has steps {sorted(whole)}, the parts {sorted(parts)}")
bad = [s for s in whole if whole[s] != parts[s]]
sys.exit(f"{len(bad)} frames differ, the first of step {bad[0]}" if bad else 0)
PY
}

# 1. A shard of kin-strain measures each frame against its own reference (it measured the frame
# two before with --shard 1/2: D2min 0.207 where the run gives 0.066): the shards' frames
# together are the unsplit output, frame for frame, by stride and by block, with a lag and with a
# fixed reference.
for how in "--lag 1" "--lag 3" "--reference 2"; do
  # shellcheck disable=SC2086
  "$TOOLS/kin-strain" -q $how run.kinf -o whole.xyz
  for n in 2 3; do
    for by in stride block; do
      parts=()
      for k in $(seq 1 $n); do
        # shellcheck disable=SC2086
        "$TOOLS/kin-strain" -q $how --shard "$k/$n" --shard-by $by run.kinf -o "part$k.xyz"
        parts+=("part$k.xyz")
      done
      same_frames whole.xyz "${parts[@]}" && pass || fail "kin-strain $how, $n shards by $by: not the unsplit frames"
    done
  done
done

# S2. The default cutoff is 2 d of each reference frame (it was the first frame the tool read,
# which for a shard is not the run's): grains that grow 10% a frame, shards equal the run.
PYTHONPATH=$here /usr/bin/python3 - run.xyz growing.xyz <<'PY'
import re, sys
from xyz_frames import frames, write
run = frames(sys.argv[1])
for j, f in enumerate(run):
    f["comment"] = re.sub(r" mean_diameter=\S+", "", f["comment"])
    for row in f["rows"]:
        row[f["cols"]["radius"]] = repr(float(row[f["cols"]["radius"]]) * (1 + 0.1 * j))
write(sys.argv[2], run)
PY
"$TOOLS/kin-strain" -q --lag 2 growing.xyz -o whole.xyz
"$TOOLS/kin-strain" -q --lag 2 --shard 1/2 --shard-by block growing.xyz -o part1.xyz
"$TOOLS/kin-strain" -q --lag 2 --shard 2/2 --shard-by block growing.xyz -o part2.xyz
same_frames whole.xyz part1.xyz part2.xyz && pass || fail "kin-strain of growing grains: the shards' cutoff is not the run's"

# R7. A shard whose own frames all come before their reference writes its share, none, and says
# so (it was an error, failing an array job whose other shards held the run).
rm -f part*.xyz
"$TOOLS/kin-strain" -q --lag 4 run.kinf -o whole.xyz
parts=()
for k in 1 2 3 4 5; do
  expect_status 0 "$TOOLS/kin-strain" --lag 4 --shard "$k/5" --shard-by block run.kinf -o "part$k.xyz"
  parts+=("part$k.xyz")
done
[ ! -e part1.xyz ] && pass || fail "shard 1/5 of --lag 4 made a file"
expect_status 0 "$TOOLS/kin-strain" --lag 4 --shard 1/5 --shard-by block run.kinf -o part1.h5
expect_stderr_has "shard 1/5: none of its "
[ ! -e part1.h5 ] && pass || fail "shard 1/5 of --lag 4 made an H5MD file"
same_frames whole.xyz part[2-5].xyz && pass || fail "kin-strain --lag 4 in 5 blocks: not the unsplit frames"
# A run too short for its reference is refused by every shard, as unsplit.
expect_status 1 "$TOOLS/kin-strain" --reference 500 --shard 1/2 run.kinf -o p.xyz
expect_stderr_has "kin-strain: error: the input has $frames frames: --reference 500 is not among them"
expect_status 1 "$TOOLS/kin-strain" --lag 500 --shard 2/2 --shard-by block run.kinf -o p.xyz
expect_stderr_has "--lag 500 needs more than 500"

# 8. kin-msd --shard-by block takes a block of the origins (it took a stride's): its part record
# holds consecutive origins, and the parts merge into the whole run's table.
msd() { "$TOOLS/kin-msd" -q --max-lag 3 "$@" run.xyz; }
msd > m.tsv
msd --shard 1/2 --shard-by block > b1.tsv
msd --shard 2/2 --shard-by block > b2.tsv
half=$(( (frames - 1) / 2 ))
grep -q "^# part=[0-9]*:[0-9]*:[0-9]* " b1.tsv && [ "$(grep -c '|' b1.tsv)" = 0 ] && pass ||
  fail "a block shard's origins are not one run: $(grep '^# part=' b1.tsv | cut -c1-80)"
first_stride=$(grep '^# part=' b1.tsv | sed 's/^# part=[0-9-]*:[0-9-]*:\([0-9]*\) .*/\1/')
all_stride=$(grep '^# part=' m.tsv | sed 's/^# part=[0-9-]*:[0-9-]*:\([0-9]*\) .*/\1/')
[ "$first_stride" = "$all_stride" ] && pass || fail "block shard 1/2 steps by $first_stride, the run by $all_stride"
"$TOOLS/kin-merge" b1.tsv b2.tsv > merged.tsv
/usr/bin/python3 "$here/../tools/same_table.py" m.tsv merged.tsv && pass || fail "block shards of kin-msd do not merge into the run"
"$TOOLS/kin-vacf" -q --max-lag 3 -c vx,vy --shard 1/2 --shard-by block run.xyz > v1.tsv
"$TOOLS/kin-vacf" -q --max-lag 3 -c vx,vy --shard 2/2 --shard-by block run.xyz > v2.tsv
"$TOOLS/kin-vacf" -q --max-lag 3 -c vx,vy run.xyz > v.tsv
"$TOOLS/kin-merge" v1.tsv v2.tsv > vmerged.tsv
/usr/bin/python3 "$here/../tools/same_table.py" v.tsv vmerged.tsv && pass || fail "block shards of kin-vacf do not merge into the run"

# 15. kin-msd's messages: more blocks than the run has origins is refused (1000 blocks of 19
# origins were recorded); parts split by --frames are of other frames, said so (not "dt differs");
# on stdin, what is counted first says why.
expect_status 2 "$TOOLS/kin-msd" --blocks 1000 run.xyz
expect_stderr "kin-msd: error: blocks: 1000 blocks of origins, but the run of $frames frames has $((frames - 1)) origins"
"$TOOLS/kin-msd" -q --max-lag 2 --frames 0:6 run.xyz > f1.tsv
"$TOOLS/kin-msd" -q --max-lag 2 --frames 6:12 run.xyz > f2.tsv
expect_status 1 "$TOOLS/kin-merge" f1.tsv f2.tsv
expect_stderr_has "f2.tsv: it is of other frames (steps "
expect_stderr_has "parts of one run split its origins (shard), each reading every frame"
expect_status 1 bash -c "cat run.xyz | '$TOOLS/kin-msd' -q --max-lag 2"
expect_stderr "kin-msd: error: stdin: the run's frames (its longest lag and blocks of origins) are counted first: give files, not stdin"

# 5. Missing snapshots: kin-msd --dt 1 over dump1000 dump2000 dump4000 took the gap for a lag.
for k in 0 1 2; do
  step=$((1000 * (1 << k)))
  "$TOOLS/kin-convert" -q --frames $k s.dump - --to lammps | awk -v s=$step 'p { $0 = s; p = 0 } /^ITEM: TIMESTEP/ { p = 1 } { print }' > "dump.$step.txt"
done
expect_status 1 "$TOOLS/kin-msd" --dt 1 --gdot 0.1 --max-lag 1 dump.1000.txt dump.2000.txt dump.4000.txt
expect_stderr_has "the frames are not evenly spaced in steps"
# Times 100 + k/3 written to 10 digits are even; and a --dt given wins over the frames' times.
/usr/bin/python3 - run.xyz thirds.xyz <<'PY'
import re, sys
lines, out, k, j = open(sys.argv[1]).read().split("\n"), [], 0, 0
while k < len(lines) and lines[k]:
    n = int(lines[k])
    out.append(lines[k])
    out.append(re.sub(r"Time=\S+", "Time=%.10g" % (100 + j / 3), lines[k + 1]))
    out += lines[k + 2:k + 2 + n]
    k, j = k + 2 + n, j + 1
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
expect_status 0 "$TOOLS/kin-msd" -q --max-lag 2 thirds.xyz
/usr/bin/python3 - thirds.xyz uneven.xyz <<'PY'
import sys
text = open(sys.argv[1]).read().replace("Time=100.6666667", "Time=100.7")
open(sys.argv[2], "w").write(text)
PY
expect_status 1 "$TOOLS/kin-msd" -q --max-lag 2 uneven.xyz
expect_stderr_has "the frames are not evenly spaced in time: frame 2 is at 100.7"
expect_status 0 "$TOOLS/kin-msd" --max-lag 2 --dt 0.5 uneven.xyz
expect_stderr_has "the frames' times are not used: they are spaced by the time between frames given"
grep -qx '# dt=0.5' "$work/out" && pass || fail "--dt did not win: $(grep '^# dt=' "$work/out")"

# 7. kin-vacf counts the pairs a NaN leaves out (it dropped them silently).
PYTHONPATH=$here /usr/bin/python3 - run.xyz nanv.xyz <<'PY'
import sys
from xyz_frames import frames, write
run = frames(sys.argv[1])
run[0]["rows"][5][run[0]["cols"]["velo"]] = "nan"  # grain 6's vx in the first frame
write(sys.argv[2], run)
PY
expect_status 0 "$TOOLS/kin-vacf" --max-lag 3 -c vx,vy nanv.xyz
grep -qx '# vx.nan=4' "$work/out" && grep -qx '# vy.nan=0' "$work/out" && pass ||
  fail "kin-vacf's NaN pairs: $(grep '\.nan=' "$work/out")"
expect_stderr_has "4 grain pairs left out: a NaN value of vx in a frame of the pair (vx.nan)"

# R2. Frames without steps (extended XYZ without Timestep=, as ASE writes it) are numbered over
# all the inputs, as one stream: a run in two such files is the run in one (each file numbered
# from 0 gave steps 0, 1, ..., 0, 1, ...: not evenly spaced).
sed 's/ Timestep=[0-9-]*//' run.xyz > nosteps.xyz
! grep -q Timestep= nosteps.xyz && pass || fail "Timestep= left in nosteps.xyz"
"$TOOLS/kin-convert" -q --frames 0:5 nosteps.xyz - --to extxyz | sed 's/ Timestep=[0-9-]*//' > first.xyz
"$TOOLS/kin-convert" -q --frames 5: nosteps.xyz - --to extxyz | sed 's/ Timestep=[0-9-]*//' > rest.xyz
"$TOOLS/kin-msd" -q --max-lag 3 nosteps.xyz > one.tsv
expect_status 0 "$TOOLS/kin-msd" -q --max-lag 3 first.xyz rest.xyz
/usr/bin/python3 "$here/../tools/same_table.py" one.tsv "$work/out" && pass || fail "a run without steps in two files is not the run in one"
grep -q "^# part=0:$((frames - 1)):1 " one.tsv && pass || fail "frames without steps are not numbered in order: $(grep '^# part=' one.tsv | cut -c1-60)"

# S3. With --dt given (it wins over the frames' times), a gap in the frames' times is still a
# snapshot missing: frames without steps, frame 5 left out.
"$TOOLS/kin-convert" -q --frames 6: nosteps.xyz - --to extxyz | sed 's/ Timestep=[0-9-]*//' > late.xyz
expect_status 1 "$TOOLS/kin-msd" -q --max-lag 3 --dt 0.5 first.xyz late.xyz
expect_stderr_has "after the last frame, where the frames before are 0.4999"
expect_status 1 "$TOOLS/kin-vacf" -q --max-lag 3 -c vx --dt 0.5 first.xyz late.xyz
expect_stderr_has "is a snapshot missing?"

# ...but times rounded to fewer digits than dt, or reset by a restart, say nothing of gaps: a
# --dt given wins over them.
/usr/bin/python3 - run.xyz rounded.xyz reset.xyz <<'PY'
import re, sys
text = open(sys.argv[1]).read()
times = iter(range(10**6))
open(sys.argv[2], "w").write(re.sub(r"Time=(\S+)", lambda m: "Time=%d" % round(float(m.group(1))), text))
frames = [0]
def reset(m):
    frames[0] += 1
    return "Time=%r" % (float(m.group(1)) - (100.0 if frames[0] > 6 else 0.0))
open(sys.argv[3], "w").write(re.sub(r"Time=(\S+)", reset, text))
PY
expect_status 0 "$TOOLS/kin-msd" -q --max-lag 3 --dt 0.5 rounded.xyz
expect_status 0 "$TOOLS/kin-msd" -q --max-lag 3 --dt 0.5 reset.xyz
expect_status 0 "$TOOLS/kin-vacf" -q --max-lag 3 -c vx --dt 0.5 reset.xyz

finish

#!/usr/bin/env bash
# Nothing lost (issue 22, items 1-6): a failed VTK write leaves earlier files as they were; the
# names of the tool's own descriptors are written as inherited; an output that is an input, or
# an existing file of the inputs' series, is refused before anything is written; kin-shear's
# three files stay three; a replaced file keeps its mode, and one the user may not write stays.
TOOLS=$1
source "$(dirname "$0")/lib.sh"

# 1. A failed VTK write leaves every file as it was.
"$TOOLS/kin-convert" -q s.xyz --frames 0 keep.vtp
save keep.vtp keep_boundingBox.vt?
expect_status 1 "$TOOLS/kin-convert" s.xyz keep.vtp
expect_stderr "kin-convert: error: keep.vtp: a .vtp file holds one frame, and a second came: write a .pvd collection (a file a frame), or one frame"
unchanged keep.vtp keep_boundingBox.vt?
"$TOOLS/kin-convert" -q s.xyz o.pvd
save o.pvd o_00000[0-2].vtp o_00000[0-2]_boundingBox.vt?
# The third frame's first x made NaN: frames 0 and 1 are written before it fails.
awk 'NR > 1 && /^200$/ { f++ } f == 2 && c == 0 && NF > 8 && !/Lattice/ { $2 = "nan"; c = 1 } { print }' s.xyz > nan3.xyz
expect_status 1 "$TOOLS/kin-convert" nan3.xyz o.pvd
unchanged o.pvd o_00000[0-2].vtp o_00000[0-2]_boundingBox.vt?
[ -z "$(ls -a | grep '\.tmp')" ] && pass || fail "temporaries left: $(ls -a | grep '\.tmp')"

# 2. /dev/stdout, /dev/fd/1, /dev/stderr: the inherited descriptor, appended to, never replaced.
echo keep > log
"$TOOLS/kin-convert" s.dump /dev/stdout --frames 0 --to extxyz >> log
[ "$(head -1 log)" = keep ] && pass || fail "'>> log' through /dev/stdout lost what log held"
[ "$(sed -n 2p log)" = 121 ] && pass || fail "'>> log' through /dev/stdout did not append the frame"
{ echo H; "$TOOLS/kin-convert" s.dump /dev/fd/1 --frames 0 --to extxyz; echo F; } > g
[ "$(head -1 g)" = H ] && [ "$(tail -1 g)" = F ] && pass || fail "a group's output through /dev/fd/1 lost H or F"
echo keep > elog
"$TOOLS/kin-pdf" -c vx --bins 4 s.xyz > p1.tsv
"$TOOLS/kin-merge" -o /dev/stderr p1.tsv 2>> elog
[ "$(head -1 elog)" = keep ] && grep -q '^# tool=kin-pdf' elog && pass || fail "/dev/stderr 2>> elog lost 'keep'"
expect_status 1 "$TOOLS/kin-convert" s.dump /dev/stdout --to h5md
expect_stderr "kin-convert: error: /dev/stdout: H5MD needs a regular file (HDF5 seeks in it), and this is the tool's own descriptor 1"
expect_status 1 "$TOOLS/kin-convert" s.dump /dev/fd/9 --to extxyz
expect_stderr "kin-convert: error: /dev/fd/9: descriptor 9 is not open"
# A symlink keeps today's rule: its target replaced whole, the link kept.
echo old > target.xyz && ln -s target.xyz link.xyz
expect_status 0 "$TOOLS/kin-convert" s.dump link.xyz
[ -L link.xyz ] && [ "$(head -1 target.xyz)" = 121 ] && pass || fail "the symlink's target was not replaced"

# 3. A forgotten output: the series' last file (kin sees it as OUT) is refused.
for n in 100 200 300; do "$TOOLS/kin-convert" -q s.dump --frames $((n / 100 - 1)) "dump.$n.txt" --to lammps; done
save dump.300.txt
expect_status 2 "$TOOLS/kin-convert" dump.100.txt dump.200.txt dump.300.txt
expect_stderr "kin-convert: error: dump.300.txt looks like the next file of the inputs' series (dump.100.txt, ...): did you forget the output? (--force writes over it)"
unchanged dump.300.txt
expect_status 0 "$TOOLS/kin-convert" --force dump.100.txt dump.200.txt dump.300.txt
[ "$(grep -c TIMESTEP dump.300.txt)" -eq 2 ] && pass || fail "--force did not write over dump.300.txt"
# The same file by another name (device and inode), for every tool that writes one.
"$TOOLS/kin-convert" -q s.xyz a.xyz
save a.xyz
ln a.xyz hard.xyz
expect_status 2 "$TOOLS/kin-convert" ./a.xyz hard.xyz
expect_stderr "kin-convert: error: OUT hard.xyz is ./a.xyz, an input: it would be destroyed before it is read (name another output)"
expect_status 2 "$TOOLS/kin-nonaffine" a.xyz -o a.xyz
expect_stderr_has "-o a.xyz is a.xyz, an input"
# stdout that is an input (cat's check): '>> a.xyz' would append to what is being read.
expect_status 2 sh -c "'$TOOLS/kin-pdf' -c vx a.xyz >> a.xyz"
expect_stderr_has "stdout is a.xyz, an input"
unchanged a.xyz
# VTK snapshots: the last one, its box file, and a .pvd whose pieces are the inputs.
for n in 0100 0200 0300; do "$TOOLS/kin-convert" -q s.xyz --frames 0 "run_$n.vtp"; done
save run_0300.vtp run_0300_boundingBox.vt?
expect_status 2 "$TOOLS/kin-convert" run_0100.vtp run_0200.vtp run_0300.vtp
expect_stderr_has "run_0300.vtp looks like the next file of the inputs' series"
expect_status 2 "$TOOLS/kin-convert" run_0100.vtp run_0100_boundingBox.vt? run_0200.vtp run_0200_boundingBox.vt? run_0300_boundingBox.vt?
unchanged run_0300.vtp run_0300_boundingBox.vt?
save o_000001.vtp
expect_status 2 "$TOOLS/kin-gradient" o.pvd -o o.pvd
expect_stderr_has "-o o.pvd is o.pvd, an input"
expect_status 2 "$TOOLS/kin-convert" o_000001.vtp o.pvd
expect_stderr "kin-convert: error: OUT o.pvd would write its pieces over the input o_000001.vtp (name another output)"
unchanged o.pvd o_000001.vtp

# 4. A report or output equal to an input, two outputs that are one file.
expect_status 2 "$TOOLS/kin-zones" -c vx --report a.xyz a.xyz
expect_stderr_has "--report a.xyz is a.xyz, an input"
expect_status 2 "$TOOLS/kin-zones" -c vx --report X.xyz -o X.xyz a.xyz
expect_stderr "kin-zones: error: -o and --report are the same file (X.xyz): one output would destroy the other"
[ ! -e X.xyz ] && pass || fail "a refused run left X.xyz"
# Outputs written through (a device) do not destroy each other: stdout and --report both /dev/null.
expect_status 0 sh -c "'$TOOLS/kin-zones' -c vx --report /dev/null a.xyz > /dev/null"
unchanged a.xyz
expect_status 2 "$TOOLS/kin-merge" -o p1.tsv p1.tsv
expect_stderr_has "-o p1.tsv is p1.tsv, an input"
mkdir -p A && cp p1.tsv A/pdf.tsv && mkdir -p B && cp p1.tsv B/pdf.tsv
expect_status 2 "$TOOLS/kin-merge" --into A A B
expect_stderr_has "--into A/pdf.tsv is A/pdf.tsv, an input"

# 5. kin-shear: the trajectory, the checkpoint and its frames file are three files.
small=(-I 0.2 -N 200 -L 12 --preshear 0.1 --strain 0.1 --every 0.05 --seed 1 --threads 1)
expect_status 2 "$TOOLS/kin-shear" -q "${small[@]}" --checkpoint c -o c.frames.xyz
expect_stderr "kin-shear: error: -o and the checkpoint's frames file are the same file (c.frames.xyz): one output would destroy the other"
expect_status 2 "$TOOLS/kin-shear" -q "${small[@]}" --checkpoint z.xyz -o z.xyz
expect_stderr "kin-shear: error: -o and --checkpoint are the same file (z.xyz): one output would destroy the other"
[ ! -e z.xyz ] && [ ! -e c ] && pass || fail "a refused kin-shear left files"
echo interrupted > run.ckpt && echo frames > run.ckpt.frames.xyz && save run.ckpt run.ckpt.frames.xyz
expect_status 2 "$TOOLS/kin-shear" -q --restart --checkpoint run.ckpt -o run.ckpt.frames.xyz
expect_stderr_has "-o and the checkpoint's frames file are the same file (run.ckpt.frames.xyz)"
expect_status 2 "$TOOLS/kin-shear" -q "${small[@]}" -o run.ckpt.frames.xyz
expect_stderr_has "-o run.ckpt.frames.xyz is the frames file of the checkpoint run.ckpt"
unchanged run.ckpt run.ckpt.frames.xyz

# 6. The replacement keeps the mode; a file the user may not write is refused.
"$TOOLS/kin-convert" -q s.dump m.xyz && chmod 600 m.xyz
expect_status 0 "$TOOLS/kin-convert" s.xyz m.xyz
[ "$(stat -c %a m.xyz)" = 600 ] && pass || fail "m.xyz's mode became $(stat -c %a m.xyz)"
"$TOOLS/kin-convert" -q s.xyz --frames 0 m.h5 && chmod 640 m.h5
expect_status 0 "$TOOLS/kin-convert" s.dump --frames 0 m.h5
[ "$(stat -c %a m.h5)" = 640 ] && pass || fail "m.h5's mode became $(stat -c %a m.h5)"
if [ "$(id -u)" -eq 0 ] && command -v setpriv > /dev/null; then
  mkdir -m 777 shared && cp s.xyz shared/ro.xyz && chmod 444 shared/ro.xyz && chmod 755 "$work" && save shared/ro.xyz
  setpriv --reuid=nobody --regid=nogroup --clear-groups "$TOOLS/kin-convert" s.dump shared/ro.xyz > out 2> err
  status=$?
  [ "$status" -eq 1 ] && pass || fail "an unwritable file: exit $status"
  expect_stderr "kin-convert: error: shared/ro.xyz: cannot replace it: Permission denied"
  unchanged shared/ro.xyz
fi
finish

#!/usr/bin/env bash
# Hostile input, options (issue 15, items 7, 13, 16): every numeric option has a range, said in
# one line, exit 2; lists name columns, once each; usage errors are status 2 and one line.
TOOLS=$1
source "$(dirname "$0")/lib.sh"
"$TOOLS/kin-gradient" -q s.xyz > g.xyz

# usage CMD... : exit status 2, one line on stderr, nothing on stdout.
usage() {
  expect_status 2 "$@"
  expect_one_line
  expect_no_stdout
}

# 7. Values that make no sense.
for value in 0 -1 nan inf; do
  usage "$TOOLS/kin-gradient" --cutoff "$value" s.xyz
  usage "$TOOLS/kin-gradient" --diameter "$value" s.xyz
done
expect_stderr "kin-gradient: error: --diameter: 'inf' is not a positive number"
usage "$TOOLS/kin-gradient" --gdot nan s.xyz
expect_stderr "kin-gradient: error: --gdot: 'nan' is neither a finite number nor 'auto'"
usage "$TOOLS/kin-nonaffine" --gdot inf s.xyz
usage "$TOOLS/kin-pdf" -c vx --units inertial --density 0 s.xyz
expect_stderr "kin-pdf: error: --density: '0' is not a positive number"
usage "$TOOLS/kin-pdf" -c vx --units inertial --pressure -1 s.xyz
usage "$TOOLS/kin-zones" -c eps_s -k nan g.xyz
expect_stderr "kin-zones: error: -k: 'nan' is not a positive number"
usage "$TOOLS/kin-pdf" -c "" s.xyz
expect_stderr "kin-pdf: error: --columns: names no column"
usage "$TOOLS/kin-pdf" -c vx,vx s.xyz
expect_stderr "kin-pdf: error: --columns: names 'vx' twice"
usage "$TOOLS/kin-convert" s.xyz --columns ""
usage "$TOOLS/kin-rev" -c eps_s,eps_s g.xyz
usage "$TOOLS/kin-zones" -c ",," g.xyz
usage "$TOOLS/kin-shear" --strain 1e300 -o run.xyz
expect_stderr "kin-shear: error: --strain: '1e300' is not a number in (0, 1e+06]"
usage "$TOOLS/kin-shear" -I 1e-300 -o run.xyz
expect_stderr "kin-shear: error: --inertial: '1e-300' is not a number in [1e-06, 10]"
usage "$TOOLS/kin-shear" -N 1e12 -o run.xyz
usage "$TOOLS/kin-shear" --friction nan -o run.xyz
usage "$TOOLS/kin-shear" --restitution 0 -o run.xyz
usage "$TOOLS/kin-corr" -c dvy --width nan s.xyz
usage "$TOOLS/kin-grid" -c vx --cell inf s.xyz
usage "$TOOLS/kin-rev" -c eps_s --widths 2,nan g.xyz
usage "$TOOLS/kin-rev" -c eps_s --widths 0:10:1 g.xyz
usage "$TOOLS/kin-rev" -c eps_s --widths 1:1e9:1e-9 g.xyz
usage "$TOOLS/kin-rev" -c eps_s --threshold nan g.xyz
usage "$TOOLS/kin-gradient" --min-eigen-ratio 2 s.xyz
printf '# tool=test\nx\ty\n2\t1\n2\t3\n2\t5\n' > flat.tsv
expect_status 1 "$TOOLS/kin-fit" -x x -y y flat.tsv
expect_stderr "kin-fit: error: power-law fit: every x is 2: no exponent can be fitted"
expect_no_stdout

# 13. More threads than the machine has: capped, and said.
expect_status 0 "$TOOLS/kin-shear" -q --threads 100000 -I 0.2 -N 200 -L 12 --preshear 0.05 --strain 0.05 --every 0.05 -o run.xyz
expect_stderr "kin-shear: warning: 100000 threads asked for, but this process may run on $(nproc) processors (its CPU affinity): using $(nproc)"
# Issue 22, item 32: OMP_NUM_THREADS past the processors, in every tool (libgomp failed to
# create 5000); under taskset the affinity is what counts.
expect_status 0 env OMP_NUM_THREADS=5000 "$TOOLS/kin-pdf" -c vx s.xyz
expect_stderr "kin-pdf: warning: 5000 threads asked for, but this process may run on $(nproc) processors (its CPU affinity): using $(nproc)"
if command -v taskset > /dev/null; then
  expect_status 0 taskset -c 0 env OMP_NUM_THREADS=2 "$TOOLS/kin-gradient" -q s.xyz -o g1.xyz
  expect_stderr "kin-gradient: warning: 2 threads asked for, but this process may run on 1 processors (its CPU affinity): using 1"
fi
# kin-shear without --threads: one thread per 4000 grains (a 200-grain run on one).
expect_status 0 env -u OMP_NUM_THREADS "$TOOLS/kin-shear" -I 0.2 -N 200 -L 12 --preshear 0.05 --strain 0.05 --every 0.05 -o run.xyz
expect_stderr_has ", 1 threads)"

# 16. Usage errors are status 2 (and one line, CLI11's own among them).
usage "$TOOLS/kin-shear" -o x.unknown
expect_stderr "kin-shear: error: --output: cannot tell the format of 'x.unknown' from its extension (use .dump, .xyz or .h5)"
usage "$TOOLS/kin-gradient" --min-neighbours 0 s.xyz
usage "$TOOLS/kin-pdf" -c vx --range 0:inf s.xyz
usage "$TOOLS/kin-shear" --every 1e-300 -o run.xyz
expect_stderr "kin-shear: error: at most 10^7 frame intervals (the strain over --every)"
usage "$TOOLS/kin-pdf" --no-such-option s.xyz
usage "$TOOLS/kin-info"
usage "$TOOLS/kin-rev" -c eps_s --ddof 2 g.xyz
finish

#!/usr/bin/env bash
# rheology.sh RUN.rheology : a shear.lmp run's rheology frame by frame (fix ave/time's file, its
# columns found by their names in its '# TimeStep ...' line) as a kin table with the columns of
# `kin-meta -k friction_coefficient,solid_fraction,coordination,sigma_yy` on a kin-shear run:
# frame, step, then the four quantities.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: rheology.sh RUN.rheology" >&2; exit 2; }
echo "# tool=lammps/rheology.sh"
echo "# inputs=$1"
echo "# types=integer integer real real real real"
awk '
  BEGIN { split("v_mu v_phi v_coordination v_pyy", name, " ")
          split("friction_coefficient solid_fraction coordination sigma_yy", out, " ") }
  $1 == "#" && $2 == "TimeStep" {
    for (k = 3; k <= NF; k++) col[$k] = k - 1
    for (q = 1; q <= 4; q++) if (!(name[q] in col)) { print "rheology.sh: no " name[q] " in " FILENAME > "/dev/stderr"; exit 1 }
    printf "frame\tstep"; for (q = 1; q <= 4; q++) printf "\t%s", out[q]; printf "\n"
    next
  }
  /^#/ { next }
  { printf "%d\t%s", n++, $1; for (q = 1; q <= 4; q++) printf "\t%s", $col[name[q]]; printf "\n" }
  END { if (n < 2) { print "rheology.sh: fewer than two frames in " FILENAME > "/dev/stderr"; exit 1 } }' "$1"

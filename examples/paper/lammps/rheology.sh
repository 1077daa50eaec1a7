#!/usr/bin/env bash
# rheology.sh RUN.rheology : a shear.lmp run's rheology frame by frame (fix ave/time's file,
# which kin reads as a table: its columns named by its '# TimeStep ...' line) as a kin table
# with the columns of `kin-meta -k friction_coefficient,solid_fraction,coordination,sigma_yy` on
# a kin-shear run: step, then the four quantities. TOOLS: the tools' folder.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: rheology.sh RUN.rheology" >&2; exit 2; }
"${TOOLS:+$TOOLS/}kin-table" -q "$1" --table \
  -c step=TimeStep,friction_coefficient=v_mu,solid_fraction=v_phi,coordination=v_coordination,sigma_yy=v_pyy

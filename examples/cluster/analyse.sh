#!/usr/bin/env bash
# analyse.sh FLOW OUT [K/N] : the paper's statistics of one flow (frames with dvx, dvy and the
# velocity gradient: kin-nonaffine | kin-gradient) as kin tables in OUT: pdf.tsv, rev.tsv,
# corr.tsv, corrmap.tsv and zones.tsv. With K/N only the K-th of N parts of the frames is read
# (kin's --shard, by stride); kin-merge adds the N parts' tables up into OUT's of all frames.
#
# Every setting that a merge needs the same in each part is fixed here: the PDF's range (the
# default of each part's own min:max would give each part other bins), the REV widths, the
# largest separation of C along y, and the correlation map's grid (the box height changes from
# frame to frame in a pressure-controlled flow, so each part's first frame would give another
# grid, or cut the default widths and separations to another height).
set -euo pipefail
if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: analyse.sh FLOW OUT [K/N]" >&2
  exit 2
fi
flow=$1 out=$2
shard=()
[ $# -eq 3 ] && shard=(--shard "$3")
tools=${KIN_TOOLS:+$KIN_TOOLS/}
range=${PDF_RANGE:--1:1}
# kin-shear's frames carry d, rho and P for inertial units; other codes' need them given, e.g.
# PDF_UNITS="--units inertial --diameter 1 --density 2500 --pressure 1e4", or "--units raw".
read -r -a units <<< "${PDF_UNITS:---units inertial}"
widths=${REV_WIDTHS:-2:40:1}
grid_cells=${GRID_CELLS:-64,64}
corr_max=${CORR_MAX:-20}
mkdir -p "$out"
# One read of the flow for every statistic (kin-stats), each to its own table.
"${tools}kin-stats" -q "${shard[@]}" "$flow" \
  --pdf "$out/pdf.tsv -c dvy,eps_s,w,eps_v --bins 80 --range $range ${units[*]}" \
  --rev "$out/rev.tsv -c eps_s,w,eps_v,dvy --widths $widths --threshold 0.95,0.9" \
  --corr "$out/corr.tsv -c dvy --max $corr_max" \
  --corr "$out/corrmap.tsv -c dvy --map --grid-cells $grid_cells" \
  --zones "$out/zones.tsv -c eps_s,w,eps_v"

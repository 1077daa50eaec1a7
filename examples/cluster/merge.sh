#!/usr/bin/env bash
# merge.sh OUT N : adds up the tables of parts OUT/part-1 ... OUT/part-N (analyse.sh with
# K/N) into OUT/pdf.tsv, rev.tsv, corr.tsv, corrmap.tsv and zones.tsv, then removes the parts.
# A missing part stops the merge (kin-merge cannot know that a part is missing: the tables say
# how many frames they hold, not how many there were).
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: merge.sh OUT N" >&2
  exit 2
fi
out=$1 n=$2
tools=${KIN_TOOLS:+$KIN_TOOLS/}
parts=()
for ((k = 1; k <= n; k++)); do
  for table in pdf rev corr corrmap zones; do
    [ -s "$out/part-$k/$table.tsv" ] || { echo "merge.sh: $out/part-$k/$table.tsv is missing" >&2; exit 1; }
  done
  parts+=("$out/part-$k")
done
"${tools}kin-merge" -q --into "$out" "${parts[@]}"
rm -r "${parts[@]}"

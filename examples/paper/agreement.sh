#!/usr/bin/env bash
# agreement.sh A_OUT B_OUT I... : do two sets of flows of the same system agree (kin-shear's and
# LAMMPS's, or kin-shear's at two time steps)? For each inertial number: mu and phi (the frames'
# means, rheology.tsv) and sigma(v_y), sigma(eps_s) (over grains and frames, pdf.tsv), each with
# its standard error from the Makefile's blocks of consecutive frames (kin-blocks; results.md
# compares the blocks with the runs' autocorrelation times), and "agrees" when the two differ by
# less than 3 combined standard errors. Prints a kin table; exit 1 if any disagrees.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: agreement.sh A_OUT B_OUT I..." >&2; exit 2; }
a_out=$1 b_out=$2
shift 2
source "$(dirname "$0")/tables.sh"
# value DIR QUANTITY : "value error" of a run.
value() {
  case $2 in
    friction_coefficient | solid_fraction) echo "$(cell "$1/rheology.tsv" mean quantity "$2") $(cell "$1/rheology.tsv" error quantity "$2")" ;;
    *) echo "$(meta "$1/pdf.tsv" "$2.std") $(block_error "$1" pdf "$2.std")" ;;
  esac
}
echo "# tool=agreement.sh"
echo "# a=$a_out"
echo "# b=$b_out"
echo "# types=real text real real real real real integer"
printf "I\tquantity\ta\ta_error\tb\tb_error\tdifference_in_errors\tagrees\n"
bad=0
for I in "$@"; do
  for q in friction_coefficient solid_fraction dvy eps_s; do
    read -r a ae <<< "$(value "$a_out/I$I" $q)"
    read -r b be <<< "$(value "$b_out/I$I" $q)"
    name=$([ "$q" = dvy ] || [ "$q" = eps_s ] && echo "sigma_$q" || echo "$q")
    z=$(awk -v a="$a" -v b="$b" -v e="$ae" -v f="$be" 'BEGIN { d = a - b; if (d < 0) d = -d; printf "%.3g", d / sqrt(e * e + f * f) }')
    ok=$(awk -v z="$z" 'BEGIN { print (z < 3) ? 1 : 0 }')
    [ "$ok" -eq 1 ] || bad=1
    printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$I" "$name" "$a" "$ae" "$b" "$be" "$z" "$ok"
  done
done
exit "$bad"

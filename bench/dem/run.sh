#!/usr/bin/env bash
# make bench, the DEM part: kin-shear against LAMMPS on the same 10^4-grain sheared packing
# (same contact law, time step and number of steps, in one run), and kin-shear's mu(I) and
# phi(I) for I = 0.01..1. Writes BUILD_DIR/bench-results/dem.tsv and dem_rheology.tsv.
# Usage: run.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
results=$build/bench-results
data=${KIN_BENCH_DATA:-$build/bench-data}
mkdir -p "$results" "$data"
shear=$build/tools/kin-shear
inertial=0.1
state=(-I $inertial -N 10000 -L 100 --preshear 3 --strain 0.5 --every 0.05 --seed 1)

rate_of() { sed -n 's/.*recording ran at \([0-9.e+]*\) grain-steps\/s.*/\1/p' "$1"; }
meta_mean() {  # mean of a metadata key over the frames of an extxyz file
  grep -o "$2=[^ ]*" "$1" | cut -d= -f2 | awk '{ s += $1; n++ } END { printf "%.4f", s / n }'
}

# The machine is shared: each timing is the best of three runs, kin's and LAMMPS's taken in turn.
best() { printf "%s\n" "$@" | sort -g | tail -1; }

# kin-shear on one and two threads: the recording phase (after 3 strains of preshear) times it.
# Every run must give the first one's frames bit for bit, whatever its thread count.
run_kin() {  # threads round
  "$shear" "${state[@]}" --threads "$1" -o "$data/dem_run.xyz" 2> "$data/dem_$1_$2.log"
  cmp -s "$data/dem_state.xyz" "$data/dem_run.xyz" || { echo "kin-shear: runs on 1 and $1 threads differ" >&2; exit 1; }
}
"$shear" "${state[@]}" --threads 1 -o "$data/dem_state.xyz" 2> "$data/dem_1_0.log"
dt=$(grep -o 'time_step=[^ ]*' "$data/dem_state.xyz" | tail -1 | cut -d= -f2)
steps=$(sed -n 's/.*, \([0-9]*\) steps per frame/\1/p' "$data/dem_1_0.log")
steps=$((steps * 10))

{
  echo "# tool=bench/dem/run.sh grains=10000 inertial=$inertial time_step=$dt steps=$steps date=$(date -u +%FT%TZ)"
  printf "what\tthreads\tgrain_steps_per_s\tratio_to_lammps_1\n"
  if command -v lmp > /dev/null; then
    # The same packing in LAMMPS: k_n = 1000, k_t = k_n / 2, mu = 0.5, no tangential damping,
    # gamma_n per unit effective mass for restitution 0.5 between two grains of the mean mass.
    /usr/bin/python3 "$here/kin_to_lammps_data.py" "$data/dem_state.xyz" "$data/dem_state.data" 1 "$inertial"
    gamman=$(awk 'BEGIN { pi = atan2(0, -1); e = 0.5; l = log(e); z = -l / sqrt(pi * pi + l * l);
                          m = pi / 4 * (1 + 0.2 * 0.2 / 3); print 2 * z * sqrt(1000 / (m / 2)) }')
    rates=() kin1s=() kin2s=()
    for round in 1 2 3; do
      OMP_NUM_THREADS=1 lmp -in "$here/lammps_shear.lmp" -log none -var data "$data/dem_state.data" -var dt "$dt" \
        -var gdot "$inertial" -var steps "$steps" -var kn 1000 -var kt 500 -var gamman "$gamman" -var mu 0.5 \
        -var every "$((steps / 10))" > "$data/dem_lammps.log"
      loop=$(sed -n 's/^Loop time of \([0-9.e+-]*\) on 1 procs.*/\1/p' "$data/dem_lammps.log")
      rates+=("$(awk -v t="$loop" -v s="$steps" 'BEGIN { printf "%.4g", s * 10000 / t }')")
      run_kin 1 "$round"
      kin1s+=("$(rate_of "$data/dem_1_$round.log")")
      run_kin 2 "$round"
      kin2s+=("$(rate_of "$data/dem_2_$round.log")")
    done
    lammps=$(best "${rates[@]}") kin1=$(best "${kin1s[@]}") kin2=$(best "${kin2s[@]}")
    printf "LAMMPS gran/hooke/history\t1\t%s\t1\n" "$lammps"
    printf "kin-shear\t1\t%s\t%s\n" "$kin1" "$(awk -v a="$kin1" -v b="$lammps" 'BEGIN { printf "%.2f", a / b }')"
    printf "kin-shear\t2\t%s\t%s\n" "$kin2" "$(awk -v a="$kin2" -v b="$lammps" 'BEGIN { printf "%.2f", a / b }')"
    # LAMMPS's stress over the run (constant volume at kin's final height), for the comparison.
    awk '/^ +[0-9]+ +[-0-9.e+]+ +[-0-9.e+]+ +[-0-9.e+]+ *$/ && $1 > 0 { xx += $2; yy += $3; xy += $4; n++ }
         END { printf "# lammps_mean_sigma_yy=%.4f lammps_mu=%.4f\n", yy / n, -xy / yy }' "$data/dem_lammps.log"
    printf "# kin_mean_sigma_yy=%s kin_mu=%s\n" "$(meta_mean "$data/dem_state.xyz" sigma_yy)" \
      "$(meta_mean "$data/dem_state.xyz" friction_coefficient)"
  else
    echo "# lmp not found: LAMMPS comparison skipped"
    run_kin 2 1
    kin1=$(rate_of "$data/dem_1_0.log") kin2=$(rate_of "$data/dem_2_1.log")
    printf "kin-shear\t1\t%s\t-\nkin-shear\t2\t%s\t-\n" "$kin1" "$kin2"
  fi
  printf "# speedup_1_to_2_threads=%s\n" "$(awk -v a="$kin1" -v b="$kin2" 'BEGIN { printf "%.2f", b / a }')"
} > "$results/dem.tsv"

# mu(I) and phi(I), 2000 grains, 3 strains of preshear, 3 recorded.
{
  echo "# tool=bench/dem/run.sh grains=2000 length=50 preshear=3 strain=3 (means over frames every 0.25 strain)"
  echo "# da Cruz et al. 2005 (2D disks): mu = mu_min + b I and phi = phi_max - a I in the dense regime"
  printf "I\tmu\tphi\tcoordination\tsigma_yy\n"
  for I in 0.01 0.03 0.1 0.3 1; do
    out=$data/dem_rheology_$I.xyz
    "$shear" -q -I "$I" -N 2000 -L 50 --preshear 3 --strain 3 --every 0.25 -o "$out"
    printf "%s\t%s\t%s\t%s\t%s\n" "$I" "$(meta_mean "$out" friction_coefficient)" "$(meta_mean "$out" solid_fraction)" \
      "$(meta_mean "$out" coordination)" "$(meta_mean "$out" sigma_yy)"
  done
} > "$results/dem_rheology.tsv"
cat "$results/dem.tsv" "$results/dem_rheology.tsv"

#!/usr/bin/env bash
# Side-by-side speed of enskog and LAMMPS (Debian package lammps, `scripts/setup --bench`)
# on the paper's system: phi = 0.54, e = 0.9, K = 7e4, dt = 1e-4, T = 1, rescaling every
# step, FCC start; both timed over the steps after an equilibration, on this machine, in
# this run. Prints particle-steps per second of each and the ratio; for N >= 32000 also
# enskog on 2 threads, its speed-up (of the best rates) and the median of the speed-ups
# of each repeat's pair of runs. This machine's speed wanders by 10-30 % from
# minute to minute, so each code runs REPEATS times (default 3), alternating, and the
# best rate of each is reported. SHEAR=G shears both (enskog's shear.rate, LAMMPS's fix
# deform xy erate G remap v with compute temp/deform); G L must stay within 3 thermal
# speeds (0.02 suits N up to 32000 at this phi).
# usage: [REPEATS=3] [SHEAR=0] bench/compare_lammps.sh [N ...]   (N = 4 c^3; default: 500 32000 256000)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
enskog=${ENSKOG:-$root/build/release/enskog}
[[ -x $enskog ]] || { echo "build enskog first: cmake --preset release && cmake --build --preset release" >&2; exit 1; }
command -v lmp >/dev/null || { echo "LAMMPS (lmp) not found: scripts/setup --bench" >&2; exit 1; }
sizes=("$@")
((${#sizes[@]})) || sizes=(500 32000 256000)
phi=0.54 e=0.9 kn=70000
read -r rho gamman < <(awk -v phi=$phi -v e=$e -v kn=$kn 'BEGIN { pi = atan2(0, -1); m = 4 / 3 * pi;
  meff = m / 2; le = log(e); printf "%.12g %.12g\n", phi / m, 2 * sqrt(kn / meff) * (-le) / sqrt(pi * pi + le * le) }')
# shellcheck source=median.sh
source "$here/median.sh"
# shellcheck source=paper_run.sh
source "$here/paper_run.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "%8s %14s %14s %7s %16s %8s %15s\n" N enskog_1core lammps_1core ratio enskog_2threads speedup median_speedup
for n in "${sizes[@]}"; do
  c=$(awk -v n="$n" 'BEGIN { printf "%d", (n / 4) ^ (1 / 3) + 0.5 }')
  paper_run_lengths "$n"
  lammps_rate() {
    (cd "$work" && lmp -in "$here/lammps/in.enskog_bench" -log "lammps_$n.log" -screen none -var c "$c" -var rho "$rho" \
       -var kn "$kn" -var gamman "$gamman" -var seed 4242 -var neq "$neq" -var nprod "$nprod" -var shear "${SHEAR:-0}")
    # The last "Performance" line belongs to the production run.
    awk -v n="$n" '/^Performance:/ { r = $(NF - 1) } END { printf "%.4g", r * n }' "$work/lammps_$n.log"
  }
  enskog_rate() {
    printf "%.4g" "$(paper_run_rate "$work/enskog_${n}_$1" --set system.n_particles="$n" \
      --set run.equilibration_steps="$neq" --set run.steps="$nprod" --set run.threads="$1" \
      --set shear.rate="${SHEAR:-0}")"
  }
  lammps=0 one=0 two=0 pairs=()
  for ((r = 0; r < ${REPEATS:-3}; r++)); do
    lammps=$(larger "$lammps" "$(lammps_rate)")
    this_one=$(enskog_rate 1)
    one=$(larger "$one" "$this_one")
    if ((n >= 32000)); then
      this_two=$(enskog_rate 2)
      two=$(larger "$two" "$this_two")
      pairs+=("$(awk -v a="$this_two" -v b="$this_one" 'BEGIN { print a / b }')")
    fi
  done
  lammps_rate=$lammps
  ratio=$(awk -v a="$one" -v b="$lammps_rate" 'BEGIN { printf "%.3f", a / b }')
  speedup="-" median="-"
  if ((n >= 32000)); then
    speedup=$(awk -v a="$two" -v b="$one" 'BEGIN { printf "%.3f", a / b }')
    # The median of the speed-ups of each repeat's two runs, one after the other: a single
    # lucky one-thread run moves the ratio of the bests.
    median=$(printf "%.3f" "$(median "${pairs[@]}")")
  else
    two="-"
  fi
  printf "%8s %14s %14s %7s %16s %8s %15s\n" "$n" "$one" "$lammps_rate" "$ratio" "$two" "$speedup" "$median"
done

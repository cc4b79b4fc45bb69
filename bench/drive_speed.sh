#!/usr/bin/env bash
# What the random-acceleration driver costs: enskog's soft engine on the paper's system
# (phi = 0.54, e = 0.9, K = 7e4, dt = 1e-4, T = 1, FCC start) driven once by rescaling
# and once by random acceleration (eq 26, amplitude tuned during equilibration), side by
# side on one core, alternating. Prints the best particle-steps/s of each driver over
# REPEATS runs (default 3), their ratio, and the median of the paired ratios; the
# measured mean T of the random-acceleration runs is printed beside, since a cheaper
# driver must still hold the target. THREADS=2 runs both on two threads, unpinned (the
# engine's team needs a core per thread).
# usage: [REPEATS=3] [PIN_CPU=k] [THREADS=1] bench/drive_speed.sh [N ...]   (default: 500 32000)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
enskog=${ENSKOG:-$root/build/release/enskog}
[[ -x $enskog ]] || { echo "build enskog first: cmake --preset release && cmake --build --preset release" >&2; exit 1; }
# shellcheck source=pin_cpu.sh
source "$here/pin_cpu.sh"
threads=${THREADS:-1}
((threads == 1)) || pin=()
# shellcheck source=median.sh
source "$here/median.sh"
# shellcheck source=paper_run.sh
source "$here/paper_run.sh"
sizes=("$@")
((${#sizes[@]})) || sizes=(500 32000)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
field() { python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
printf "%8s %14s %14s %7s %13s %9s\n" N rescale random_accel ratio median_ratio T_random
for n in "${sizes[@]}"; do
  # Equilibration long enough for the amplitude's tuning windows (2000 steps each).
  if ((n <= 4000)); then neq=20000 nprod=100000; else neq=10000 nprod=5000; fi
  rate() {
    paper_run_rate "$work/$1_$n" --set system.n_particles="$n" --set drive.kind="\"$1\"" \
      --set run.equilibration_steps="$neq" --set run.steps="$nprod" --set run.threads="$threads"
  }
  best_r=0 best_a=0 ratios=()
  for ((k = 0; k < ${REPEATS:-3}; k++)); do
    r=$(rate rescale)
    a=$(rate random_acceleration)
    ratios+=("$(awk -v a="$a" -v r="$r" 'BEGIN { print a / r }')")
    best_r=$(larger "$best_r" "$r")
    best_a=$(larger "$best_a" "$a")
  done
  median=$(median "${ratios[@]}")
  t_random=$(field "$work/random_acceleration_$n/summary.json" 'd["T"]["mean"]')
  printf "%8s %14.4g %14.4g %7.3f %13.3f %9.4f\n" "$n" "$best_r" "$best_a" \
    "$(awk -v a="$best_a" -v r="$best_r" 'BEGIN { print a / r }')" "$median" "$t_random"
done

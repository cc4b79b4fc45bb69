#!/usr/bin/env bash
# The soft model's Verlet skin against speed: `enskog run` on the paper's system (e = 0.9,
# K = 7e4, dt = 1e-4, T = 1, rescaling, FCC start) at packing fraction PHI with each skin
# given, the skins alternating within each of REPEATS rounds (default 2). Prints the
# particle-steps/s of every run and the best of each skin; soft_default_skin
# (src/enskog/config/run_config.hpp) follows the fastest skins this found.
# usage: [REPEATS=2] [THREADS=1] [PHI=0.54] bench/skin_scan.sh N SKIN...
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
enskog=${ENSKOG:-$root/build/release/enskog}
[[ -x $enskog ]] || { echo "build enskog first: cmake --preset release && cmake --build --preset release" >&2; exit 1; }
(($# >= 2)) || { echo "usage: [REPEATS=2] [THREADS=1] [PHI=0.54] bench/skin_scan.sh N SKIN..." >&2; exit 2; }
n=$1
shift
skins=("$@")
threads=${THREADS:-1} phi=${PHI:-0.54}
# shellcheck source=median.sh
source "$here/median.sh"
# shellcheck source=paper_run.sh
source "$here/paper_run.sh"
paper_run_lengths "$n"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
declare -A best
echo "N = $n, phi = $phi, $threads thread(s), $neq + $nprod steps; particle-steps/s:"
for ((r = 0; r < ${REPEATS:-2}; r++)); do
  line="round $((r + 1)):"
  for skin in "${skins[@]}"; do
    rate=$(printf "%.4g" "$(paper_run_rate "$work/run" --set system.n_particles="$n" --set system.phi="$phi" \
      --set run.skin="$skin" --set run.equilibration_steps="$neq" --set run.steps="$nprod" \
      --set run.threads="$threads")")
    line="$line  $skin: $rate"
    best[$skin]=$(larger "${best[$skin]:-0}" "$rate")
  done
  echo "$line"
done
line="best:"
for skin in "${skins[@]}"; do line="$line  $skin: ${best[$skin]}"; done
echo "$line"

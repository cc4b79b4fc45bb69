#!/usr/bin/env bash
# The soft-sphere workload of the quick reproductions, point by point: two enskog builds
# (BASE, an older build, and the current one) on the kinds of point that fill the studies'
# time, side by side on one core, alternating. The points: a dilute gas (phi = 0.05,
# rescaled, Fig. 4), a dense random-acceleration gas from a random start (phi = 0.6,
# Fig. 7), a dense cohesive gas (A = 3e-10, Fig. 11) and soft springs (K = 700, Fig. 8),
# each N = 500, dt = 1e-4. Prints the best wall time of each build over REPEATS runs
# (default 3), their ratio, and whether the two builds' time series are byte for byte the
# same (a change that only reorders work keeps them so).
# usage: BASE=/path/to/old/enskog [REPEATS=3] [PIN_CPU=k] bench/study_points.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
enskog=${ENSKOG:-$root/build/release/enskog}
base=${BASE:?set BASE to the enskog binary to compare against (an older build)}
[[ -x $enskog ]] || { echo "build enskog first: cmake --preset release && cmake --build --preset release" >&2; exit 1; }
[[ -x $base ]] || { echo "BASE=$base is not an executable" >&2; exit 1; }
# shellcheck source=pin_cpu.sh
source "$here/pin_cpu.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
field() { python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

declare -A points=(
  [dilute]='system.phi=0.05 system.init="fcc" contact.restitution=0.8 drive.kind="rescale" run.equilibration_steps=200000 run.steps=1000000'
  [dense_random_accel]='system.phi=0.6 system.init="random" contact.restitution=0.9 drive.kind="random_acceleration" run.equilibration_steps=300000 run.steps=300000'
  [cohesive]='system.phi=0.6 system.init="random" contact.restitution=1.0 contact.hamaker=3e-10 drive.kind="rescale" run.equilibration_steps=100000 run.steps=300000'
  [soft_springs]='system.phi=0.54 system.init="random" contact.stiffness=700 contact.restitution=0.9 run.max_overlap=0.25 drive.kind="rescale" run.equilibration_steps=300000 run.steps=300000'
)
order=(dilute dense_random_accel cohesive soft_springs)

run_point() {  # binary, point, output directory: prints the wall seconds
  local sets=()
  for s in ${points[$2]}; do sets+=(--set "$s"); done
  "${pin[@]}" "$1" run "$root/examples/paper_dense_inelastic.toml" --out "$3" --force --quiet "${sets[@]}" \
    --set run.sample_every=500 --set measure.histogram_times=[] >/dev/null
  field "$3/summary.json" 'd["performance"]["wall_seconds"]'
}

printf "%-20s %10s %10s %7s %10s\n" point base_s current_s speedup same_series
for point in "${order[@]}"; do
  best_b=1e30 best_c=1e30
  for ((k = 0; k < ${REPEATS:-3}; k++)); do
    b=$(run_point "$base" "$point" "$work/base_$point")
    c=$(run_point "$enskog" "$point" "$work/current_$point")
    best_b=$(awk -v x="$best_b" -v y="$b" 'BEGIN { print (y < x) ? y : x }')
    best_c=$(awk -v x="$best_c" -v y="$c" 'BEGIN { print (y < x) ? y : x }')
  done
  same=no
  cmp -s "$work/base_$point/timeseries.csv" "$work/current_$point/timeseries.csv" && same=yes
  printf "%-20s %10.3f %10.3f %7.2f %10s\n" "$point" "$best_b" "$best_c" \
    "$(awk -v b="$best_b" -v c="$best_c" 'BEGIN { print b / c }')" "$same"
done
